# Corner detection against drawings with known vertices (issue 7): contour, auto, Shi-Tomasi limits.
if(NOT TARGET seamless_bake_core)
  return()
endif()
find_package(CLI11 REQUIRED)

add_executable(corner_tests corner_detector_test.cpp map_case_test.cpp silhouette_target_test.cpp)
target_link_libraries(corner_tests PRIVATE seamless_bake_core seamless_map_case GTest::gtest_main)
gtest_discover_tests(corner_tests DISCOVERY_TIMEOUT 60)

# The detector's speed and accuracy on a generated map (not run by ctest; docs/BENCHMARKS.md).
add_executable(seamless-corner-bench corner_bench.cpp)
target_link_libraries(seamless-corner-bench PRIVATE seamless_bake_core seamless_map_case CLI11::CLI11)

# The detector through seamless-bake and seamless-make-case, as a user runs them.
find_package(nlohmann_json REQUIRED)
add_executable(detector_cli_tests detector_cli_test.cpp)
target_link_libraries(detector_cli_tests PRIVATE seamless_map_case nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(detector_cli_tests PRIVATE
  SEAMLESS_BAKE_EXE="$<TARGET_FILE:seamless-bake>" SEAMLESS_MAKE_CASE_EXE="$<TARGET_FILE:seamless-make-case>")
add_dependencies(detector_cli_tests seamless-bake seamless-make-case)
gtest_discover_tests(detector_cli_tests DISCOVERY_TIMEOUT 60)
