# run_consumer.cmake STEP=install|cmake_package|pkg_config (see CMakeLists.txt). Fails with a message
# naming what went wrong.
set(prefix ${CONSUMER_DIR}/prefix)
file(MAKE_DIRECTORY ${CONSUMER_DIR})

function(run)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "OUTPUT;WORKING_DIRECTORY" "COMMAND")
  if(NOT arg_WORKING_DIRECTORY)
    set(arg_WORKING_DIRECTORY ${CONSUMER_DIR})
  endif()
  execute_process(COMMAND ${arg_COMMAND} WORKING_DIRECTORY ${arg_WORKING_DIRECTORY} RESULT_VARIABLE code
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "$ ${arg_COMMAND}\n${out}${err}")
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${arg_COMMAND}")
  endif()
  if(arg_OUTPUT)
    set(${arg_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

# The project's sources, copied where the seamless source tree is out of reach.
function(copy_project to)
  file(REMOVE_RECURSE ${to})
  file(COPY ${PROJECT_TEMPLATE}/ DESTINATION ${to})
  file(COPY ${EXAMPLES_DIR}/cross/cross.png ${EXAMPLES_DIR}/cross/cross.obj ${EXAMPLES_DIR}/host_loop/host_loop.c
       DESTINATION ${to})
endfunction()

function(read_hex file out)
  file(READ ${file} bytes HEX)
  set(${out} "${bytes}" PARENT_SCOPE)
endfunction()

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE ${prefix})
  run(COMMAND ${CMAKE_COMMAND} --install ${SEAMLESS_BUILD_DIR} --prefix ${prefix})
  file(GLOB_RECURSE installed_headers RELATIVE ${prefix}/include ${prefix}/include/*)
  if(NOT installed_headers STREQUAL "seamless/seam_format.h;seamless/seamless.h;seamless/seamless.hpp")
    message(FATAL_ERROR "installed headers are not exactly the public ones: ${installed_headers}")
  endif()
  foreach(file bin/seamless-bake bin/seamless-play lib/libseamless.a lib/libseamless_gles.a lib/libseamless.so.0
               lib/libseamless_gles.so.0 lib/pkgconfig/seamless.pc lib/pkgconfig/seamless-gles.pc
               lib/cmake/seamless/seamlessConfig.cmake lib/cmake/seamless/SeamlessAddTransition.cmake)
    if(NOT EXISTS ${prefix}/${file})
      message(FATAL_ERROR "cmake --install did not install ${file}")
    endif()
  endforeach()

elseif(STEP STREQUAL "cmake_package")
  set(src ${CONSUMER_DIR}/cmake_src)
  set(bin ${CONSUMER_DIR}/cmake_build)
  copy_project(${src})
  file(REMOVE_RECURSE ${bin})
  run(COMMAND ${CMAKE_COMMAND} -S ${src} -B ${bin} -G Ninja -DCMAKE_PREFIX_PATH=${prefix}
              -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_BUILD_TYPE=Release)
  run(COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT first)
  if(NOT first MATCHES "Baking cross.seam" OR NOT first MATCHES "Baking cross_quantized.seam")
    message(FATAL_ERROR "the first build did not bake both transitions")
  endif()
  run(COMMAND ${bin}/consumer ${bin}/transitions/cross.seam)
  run(COMMAND ${bin}/host_loop ${bin}/transitions/cross_quantized.seam OUTPUT loop)
  if(NOT loop MATCHES "settled")
    message(FATAL_ERROR "host_loop did not play the transition to its end")
  endif()

  # A second build does nothing.
  run(COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT second)
  if(NOT second MATCHES "no work to do")
    message(FATAL_ERROR "the second build was not a no-op")
  endif()

  # A rebake gives the same bytes.
  read_hex(${bin}/transitions/cross.seam before)
  file(REMOVE ${bin}/transitions/cross.seam)
  run(COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT rebake)
  read_hex(${bin}/transitions/cross.seam after)
  if(NOT rebake MATCHES "Baking cross.seam" OR rebake MATCHES "Baking cross_quantized.seam" OR NOT before STREQUAL after)
    message(FATAL_ERROR "deleting cross.seam did not rebake exactly it, byte for byte")
  endif()

  # The image changing (its time stamp) rebakes only the transitions made from it...
  file(TOUCH ${src}/cross.png)
  run(COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT touched)
  if(NOT touched MATCHES "Baking cross.seam" OR NOT touched MATCHES "Baking cross_quantized.seam")
    message(FATAL_ERROR "a changed image did not rebake")
  endif()
  # ...and so does the baker itself changing.
  file(TOUCH ${prefix}/bin/seamless-bake)
  run(COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT rebaked)
  if(NOT rebaked MATCHES "Baking cross.seam")
    message(FATAL_ERROR "a changed baker did not rebake")
  endif()
  # A changed option rebakes that transition alone, with the new option in the file.
  run(COMMAND ${CMAKE_COMMAND} -S ${src} -B ${bin} -DCONSUMER_ALGO=ils)
  run(COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT option)
  if(NOT option MATCHES "Baking cross.seam" OR option MATCHES "Baking cross_quantized.seam")
    message(FATAL_ERROR "a changed option did not rebake exactly its transition")
  endif()
  run(COMMAND ${CMAKE_COMMAND} --build ${bin} OUTPUT again)
  if(NOT again MATCHES "no work to do")
    message(FATAL_ERROR "the build after a changed option was not a no-op the second time")
  endif()
  run(COMMAND ${bin}/consumer ${bin}/transitions/cross.seam)

elseif(STEP STREQUAL "pkg_config")
  # Without CMake: the compiler and pkg-config alone, against the shared libraries.
  find_program(PKG_CONFIG pkg-config REQUIRED)
  set(src ${CONSUMER_DIR}/pkg_src)
  copy_project(${src})
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  # The program calls EGL and GL itself, so it asks for them too.
  run(COMMAND ${PKG_CONFIG} --cflags --libs seamless-gles glesv2 egl OUTPUT flags)
  string(STRIP "${flags}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  run(COMMAND ${C_COMPILER} -std=c99 -Wall -o ${src}/consumer ${src}/consumer.c ${flags}
              -Wl,-rpath,${prefix}/lib)
  run(COMMAND ${prefix}/bin/seamless-bake ${src}/cross.png ${src}/cross.obj -o ${src}/cross.seam --embed-image -q)
  run(COMMAND ${src}/consumer ${src}/cross.seam)
  run(COMMAND ${PKG_CONFIG} --modversion seamless OUTPUT version)
  string(STRIP "${version}" version)
  run(COMMAND readelf -d ${src}/consumer OUTPUT dynamic)
  string(REGEX MATCH "^[0-9]+" major "${version}")
  if(NOT dynamic MATCHES "libseamless_gles\\.so\\.${major}" OR NOT dynamic MATCHES "libseamless\\.so\\.${major}")
    message(FATAL_ERROR "the consumer does not link the shared libraries by their SONAME (major ${major})")
  endif()
else()
  message(FATAL_ERROR "unknown STEP '${STEP}'")
endif()
