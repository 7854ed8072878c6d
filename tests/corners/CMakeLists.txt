# Corner detection against drawings with known vertices (issue 7): contour, auto, Shi-Tomasi limits.
find_package(CLI11 REQUIRED)

add_executable(corner_tests corner_detector_test.cpp)
target_link_libraries(corner_tests PRIVATE seamless_bake_core seamless_map_case GTest::gtest_main)
gtest_discover_tests(corner_tests DISCOVERY_TIMEOUT 60)

# The detector's speed and accuracy on a generated map (not run by ctest; docs/BENCHMARKS.md).
add_executable(seamless-corner-bench corner_bench.cpp)
target_link_libraries(seamless-corner-bench PRIVATE seamless_bake_core seamless_map_case CLI11::CLI11)
