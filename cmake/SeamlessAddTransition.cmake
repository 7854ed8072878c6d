# seamless_add_transition: bakes a .seam transition as part of the build.
#
#   seamless_add_transition(<target> OUTPUT <file.seam> IMAGE <png> MESH <obj>
#                           [ALGO <name>...] [TIME_LIMIT <seconds>] [SEED <n>] [QUANTIZE] [EMBED_IMAGE]
#                           [OPTIONS <seamless-bake argument>...] [DEPENDS <file>...])
#
# Adds a custom command that runs seamless::bake (the imported executable of the installed package, or the
# project's own seamless-bake) and makes <target> build <file.seam>. Relative IMAGE, MESH and DEPENDS paths
# are relative to the current source directory, a relative OUTPUT to the current binary directory.
#
# Rebakes when the image, the mesh, a DEPENDS file (e.g. a --corners JSON given in OPTIONS), the options or
# the baker change, and not otherwise. The options are kept in <file.seam>.options, rewritten only when they
# change, so this holds with every generator. Bakes are deterministic (same inputs, same options, same
# baker: the same bytes) unless a TIME_LIMIT stops a search, which depends on the machine's speed.
include_guard(GLOBAL)

function(seamless_add_transition target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "QUANTIZE;EMBED_IMAGE" "OUTPUT;IMAGE;MESH;TIME_LIMIT;SEED" "ALGO;OPTIONS;DEPENDS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "seamless_add_transition: unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  foreach(required OUTPUT IMAGE MESH)
    if(NOT arg_${required})
      message(FATAL_ERROR "seamless_add_transition(${target}): ${required} is required")
    endif()
  endforeach()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "seamless_add_transition: ${target} is not a target")
  endif()
  if(NOT TARGET seamless::bake)
    message(FATAL_ERROR "seamless_add_transition: seamless::bake is not available (the package was built "
                        "without the offline tool)")
  endif()

  cmake_path(ABSOLUTE_PATH arg_OUTPUT BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" NORMALIZE OUTPUT_VARIABLE output)
  cmake_path(ABSOLUTE_PATH arg_IMAGE BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE image)
  cmake_path(ABSOLUTE_PATH arg_MESH BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE mesh)
  set(depends "")
  foreach(file IN LISTS arg_DEPENDS)
    cmake_path(ABSOLUTE_PATH file BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE file)
    list(APPEND depends "${file}")
  endforeach()

  set(options "")
  foreach(algorithm IN LISTS arg_ALGO)
    list(APPEND options --algo ${algorithm})
  endforeach()
  if(DEFINED arg_TIME_LIMIT)
    list(APPEND options --time-limit ${arg_TIME_LIMIT})
  endif()
  if(DEFINED arg_SEED)
    list(APPEND options --seed ${arg_SEED})
  endif()
  if(arg_QUANTIZE)
    list(APPEND options --quantize)
  endif()
  if(arg_EMBED_IMAGE)
    list(APPEND options --embed-image)
  endif()
  list(APPEND options ${arg_OPTIONS})

  # The options as a file dependency: written only when they differ from the last configure.
  string(REPLACE ";" "\n" options_text "${options}")
  file(CONFIGURE OUTPUT "${output}.options" CONTENT "${options_text}\n" @ONLY)

  cmake_path(GET output PARENT_PATH output_dir)
  cmake_path(GET output FILENAME output_name)
  add_custom_command(
    OUTPUT "${output}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${output_dir}"
    COMMAND seamless::bake "${image}" "${mesh}" -o "${output}" --quiet ${options}
    DEPENDS "${image}" "${mesh}" "${output}.options" ${depends} seamless::bake "$<TARGET_FILE:seamless::bake>"
    COMMENT "Baking ${output_name}"
    VERBATIM)
  target_sources(${target} PRIVATE "${output}")
endfunction()
