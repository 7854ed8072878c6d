# walls.cmake: the folders' walls (README.md, "Layout"), checked: every #include of a project header names a
# folder its own folder may include, and each third-party library is included only where it lives. One
# table for both; the build's targets follow it. Run as
#   cmake -DSOURCE_DIR=<the repository> -P tests/layout/walls.cmake
# (ctest: layout.walls); -DEXTRA_FILE=F -DEXTRA_AS=FOLDER also checks F as if it were in FOLDER, so that
# the test can show a crossing include is refused (layout.walls_refuse_a_crossing). Exits with an error
# naming each file, line and include that crosses a wall.

cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)

# Folder: the project folders its files may include ("seamless" is the runtime's public API,
# "seamless_platform" platform/'s; a quoted include without a folder is the file's own folder's).
set(allowed_runtime                 seamless)
set(allowed_platform                seamless seamless_platform)
set(allowed_offline_tool/src/vap     vap)
set(allowed_offline_tool/src/io      io seamless)
set(allowed_offline_tool/src/corners corners io vap)
set(allowed_offline_tool/src/bake    bake corners io vap seamless seamless_platform)
set(allowed_offline_tool/src/cli     cli bake corners io vap seamless seamless_platform)
set(allowed_examples                seamless seamless_platform)
set(allowed_qt                      seamless seamless_platform)
set(allowed_web                     seamless seamless_platform)
set(folders runtime platform offline_tool/src/vap offline_tool/src/io offline_tool/src/corners offline_tool/src/bake
            offline_tool/src/cli examples qt web)
# Third-party headers (the start of the include's name) and the only folders that may include them.
set(library_opencv2         offline_tool/src/corners)
set(library_CLI             offline_tool/src/cli)
set(library_tiny_gltf.h     offline_tool/src/io)
set(library_tiny_obj_loader.h offline_tool/src/io)
set(library_draco           offline_tool/src/io)
set(library_nlohmann        offline_tool/src/io offline_tool/src/corners offline_tool/src/bake)
set(libraries opencv2 CLI tiny_gltf.h tiny_obj_loader.h draco nlohmann)

set(problems "")
function(check_file file folder)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include")
  file(RELATIVE_PATH name "${SOURCE_DIR}" "${file}")
  foreach(line IN LISTS lines)
    if(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      set(included "${CMAKE_MATCH_1}")
      if(included MATCHES "^([^/]+)/")
        set(prefix "${CMAKE_MATCH_1}")
        if(NOT prefix IN_LIST allowed_${folder})
          string(REPLACE ";" ", " may "${allowed_${folder}}")
          string(APPEND problems "${name}: #include \"${included}\": ${folder}/ may include ${may} only\n")
        endif()
      endif()
    elseif(line MATCHES "#[ \t]*include[ \t]*<([^>/]+)")
      set(library "${CMAKE_MATCH_1}")
      if(library IN_LIST libraries)
        if(NOT folder IN_LIST "library_${library}")
          string(REPLACE ";" ", " users "${library_${library}}")
          string(APPEND problems "${name}: #include <${library}...>: only ${users} use ${library}\n")
        endif()
      endif()
    endif()
  endforeach()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()

foreach(folder IN LISTS folders)
  file(GLOB_RECURSE files "${SOURCE_DIR}/${folder}/*.c" "${SOURCE_DIR}/${folder}/*.cpp" "${SOURCE_DIR}/${folder}/*.h"
                          "${SOURCE_DIR}/${folder}/*.hpp")
  list(FILTER files EXCLUDE REGEX "/node_modules/")
  foreach(file IN LISTS files)
    check_file("${file}" "${folder}")
  endforeach()
endforeach()
if(EXTRA_FILE)
  check_file("${EXTRA_FILE}" "${EXTRA_AS}")
endif()
if(problems)
  message(FATAL_ERROR "includes that cross a wall (tests/layout/walls.cmake):\n${problems}")
endif()
message(STATUS "walls: every include stays inside its folder's walls")
