# Render tests: the GLES path through real Mesa EGL (llvmpipe), headless. A test that cannot create a
# context fails; none is skipped. Also seamless-play end to end. They bake with the real pipeline and draw
# prism cases (OpenCV), so they need the offline tool, and platform/.
if(NOT TARGET seamless_bake_core OR NOT TARGET seamless::platform)
  return()
endif()
add_library(seamless_render_test_assets STATIC baked_seam.cpp)
target_include_directories(seamless_render_test_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seamless_render_test_assets PUBLIC seamless_rt_test_assets seamless_test_prism_case
  seamless::platform PRIVATE seamless_bake_core)

add_executable(render_tests render_test.cpp exact_frames_test.cpp preview_fit_test.cpp view_render_test.cpp)
target_link_libraries(render_tests PRIVATE seamless_render_test_assets seamless_bake_core GTest::gtest_main)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
# The renderer's GL-free creation steps are tested on their own through its private header.
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

add_executable(seamless_play_tests seamless_play_test.cpp)
target_link_libraries(seamless_play_tests PRIVATE seamless_render_test_assets GTest::gtest_main)
target_compile_definitions(seamless_play_tests PRIVATE SEAMLESS_PLAY_EXE="$<TARGET_FILE:seamless-play>")
add_dependencies(seamless_play_tests seamless-play)
gtest_discover_tests(seamless_play_tests DISCOVERY_TIMEOUT 60)

add_executable(contact_sheet_tests contact_sheet_test.cpp)
target_link_libraries(contact_sheet_tests PRIVATE seamless_render_test_assets GTest::gtest_main)
gtest_discover_tests(contact_sheet_tests DISCOVERY_TIMEOUT 60)
