# Corner detection against drawings with known vertices (issue 7): contour, auto, Shi-Tomasi limits.
add_executable(corner_tests corner_detector_test.cpp)
target_link_libraries(corner_tests PRIVATE seamless_bake_core seamless_map_case GTest::gtest_main)
gtest_discover_tests(corner_tests DISCOVERY_TIMEOUT 60)
