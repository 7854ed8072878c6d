# .seam format: writer and reader against docs/format.md.
add_executable(seam_format_tests seam_reader_test.cpp seam_reader_steps_test.cpp seam_view_test.cpp)
target_link_libraries(seam_format_tests PRIVATE seamless_test_support GTest::gtest_main)
target_include_directories(seam_format_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)  # the reader's validation steps, one by one
gtest_discover_tests(seam_format_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS runtime)

# The compact layout (its encoder needs meshoptimizer: host builds with the baker only).
if(TARGET seamless_seam_compact)
  find_package(meshoptimizer REQUIRED)  # the tests write damaged streams with its encoders
  add_executable(seam_compact_tests seam_compact_test.cpp)
  target_link_libraries(seam_compact_tests PRIVATE seamless_seam_compact seamless_test_support meshoptimizer::meshoptimizer GTest::gtest_main)
  gtest_discover_tests(seam_compact_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS runtime)
endif()
