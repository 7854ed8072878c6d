# seamless-bake end to end: real files in, real files out, exit codes and messages (offline_tool/README.md).
if(NOT TARGET seamless_bake_core)
  return()
endif()
add_executable(bake_tests bake_cli_test.cpp cross_mesh_test.cpp)
target_link_libraries(bake_tests PRIVATE seamless_bake_core seamless_test_prism_case GTest::gtest_main)
target_compile_definitions(bake_tests PRIVATE
  SEAMLESS_BAKE_EXE="$<TARGET_FILE:seamless-bake>"
  SEAMLESS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(bake_tests seamless-bake)
gtest_discover_tests(bake_tests DISCOVERY_TIMEOUT 60)
