# .seam format: writer and reader against docs/format.md.
add_executable(seam_format_tests seam_reader_test.cpp)
target_link_libraries(seam_format_tests PRIVATE seamless_test_support GTest::gtest_main)
gtest_discover_tests(seam_format_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS runtime)
