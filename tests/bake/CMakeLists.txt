# seamless-bake end to end: real files in, real files out, exit codes and messages (offline_tool/README.md,
# docs/errors.md). Three executables, so that ctest runs them side by side (each spawns many bakes).
if(NOT TARGET seamless_bake_core)
  return()
endif()
function(seamless_bake_test_executable name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_link_libraries(${name} PRIVATE seamless_bake_core seamless_test_prism_case GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SEAMLESS_BAKE_EXE="$<TARGET_FILE:seamless-bake>"
    SEAMLESS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(${name} seamless-bake)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

seamless_bake_test_executable(bake_tests bake_cli_test.cpp cross_mesh_test.cpp image_strips_test.cpp view_bake_test.cpp
                              compact_bake_test.cpp)
target_link_libraries(bake_tests PRIVATE seamless_map_case)  # a map case for ls-best's start
seamless_bake_test_executable(bake_bad_input_tests bad_input_test.cpp limits_test.cpp)  # every bad input, the limits
target_link_libraries(bake_bad_input_tests PRIVATE seamless_gltf_test_files seamless_bake_cli)  # its hostile glTF files; the exit codes
seamless_bake_test_executable(bake_kill_tests kill_test.cpp)                            # nothing left behind
