# The runtime's playback, stagger, CPU path and camera (runtime/include/seamless/seamless.h), on real .seam
# files made in memory by the .seam writer (standard library only): these run in every configuration,
# cross builds under qemu included (label `runtime`).

# seamless.h as strict C99, linked against the static library.
add_executable(runtime_c99_header_test c99_header_test.c)
set_source_files_properties(c99_header_test.c PROPERTIES COMPILE_OPTIONS "-std=c99;-pedantic-errors")
target_link_libraries(runtime_c99_header_test PRIVATE seamless::runtime)
add_test(NAME runtime.c99_header COMMAND runtime_c99_header_test)
set_tests_properties(runtime.c99_header PROPERTIES LABELS runtime)

add_library(seamless_rt_test_assets STATIC seam_test_assets.cpp)
target_include_directories(seamless_rt_test_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seamless_rt_test_assets PUBLIC seamless_test_support)
target_compile_definitions(seamless_rt_test_assets PUBLIC SEAMLESS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

add_executable(runtime_tests crc32_test.cpp validate_test.cpp easing_test.cpp player_test.cpp stagger_interpolate_test.cpp
  camera_fit_zoom_test.cpp nonfinite_frame_test.cpp view_camera_test.cpp misuse_test.cpp)
target_link_libraries(runtime_tests PRIVATE seamless_rt_test_assets GTest::gtest_main)
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)  # crc32.h, validate.h
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS runtime)

# malloc is interposed in this executable only (not under the sanitizers, which own malloc themselves).
if(NOT SEAMLESS_SANITIZE)
  add_executable(runtime_no_alloc_tests no_alloc_test.cpp)
  target_link_libraries(runtime_no_alloc_tests PRIVATE seamless_rt_test_assets GTest::gtest_main)
  gtest_discover_tests(runtime_no_alloc_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS runtime)
endif()

# Not tests: the per-frame and load costs quoted in docs/BENCHMARKS.md and docs/runtime.md. runtime_cpu_bench
# needs no GL (it runs under qemu too); runtime_bench adds the GLES renderer through headless EGL.
add_executable(runtime_cpu_bench runtime_cpu_bench.cpp)
target_link_libraries(runtime_cpu_bench PRIVATE seamless_test_support)
target_include_directories(runtime_cpu_bench PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)  # crc32.h
if(TARGET seamless::platform)
  add_executable(runtime_bench runtime_bench.cpp)
  target_link_libraries(runtime_bench PRIVATE seamless_test_support seamless::platform)
endif()

# The shared libraries export the C API and nothing else (in the plain build: the sanitizers add their
# own exported symbols, such as UBSan's type descriptors).
if(NOT SEAMLESS_SANITIZE)
  add_test(NAME runtime.shared_exports COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
           "-DLIBRARIES=$<TARGET_FILE:seamless_runtime_shared>;$<TARGET_FILE:seamless_runtime_gles_shared>"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
  set_tests_properties(runtime.shared_exports PROPERTIES LABELS runtime)
endif()
