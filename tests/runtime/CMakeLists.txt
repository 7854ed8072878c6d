# The runtime's playback, stagger, CPU path and camera (runtime/include/seamless/seamless.h), on real
# .seam files made by the offline tool's writer.

# seamless.h as strict C99, linked against the static library (C++ inside, hence the C++ linker).
add_executable(runtime_c99_header_test c99_header_test.c)
set_source_files_properties(c99_header_test.c PROPERTIES COMPILE_OPTIONS "-std=c99;-pedantic-errors")
target_link_libraries(runtime_c99_header_test PRIVATE seamless::runtime)
set_target_properties(runtime_c99_header_test PROPERTIES LINKER_LANGUAGE CXX)
add_test(NAME runtime.c99_header COMMAND runtime_c99_header_test)

# The rest makes its .seam files with the offline tool's writer and baker.
if(NOT TARGET seamless_bake_core)
  return()
endif()

add_library(seamless_rt_test_assets STATIC seam_test_assets.cpp)
target_include_directories(seamless_rt_test_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seamless_rt_test_assets PUBLIC seamless_bake_core seamless::runtime)
target_compile_definitions(seamless_rt_test_assets PUBLIC SEAMLESS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

add_executable(runtime_tests easing_test.cpp player_test.cpp stagger_interpolate_test.cpp nonfinite_frame_test.cpp)
target_link_libraries(runtime_tests PRIVATE seamless_rt_test_assets GTest::gtest_main)
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60)

# malloc is interposed in this executable only (not under the sanitizers, which own malloc themselves).
if(NOT SEAMLESS_SANITIZE)
  add_executable(runtime_no_alloc_tests no_alloc_test.cpp)
  target_link_libraries(runtime_no_alloc_tests PRIVATE seamless_rt_test_assets GTest::gtest_main)
  gtest_discover_tests(runtime_no_alloc_tests DISCOVERY_TIMEOUT 60)
endif()


# Not a test: prints the per-frame costs quoted in docs/runtime.md.
if(SEAMLESS_BUILD_BENCHMARKS)
  add_executable(runtime_bench runtime_bench.cpp)
  target_link_libraries(runtime_bench PRIVATE seamless_bake_core seamless::platform)
  target_include_directories(runtime_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
endif()
