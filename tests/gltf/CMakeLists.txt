# glTF in and out (offline_tool/README.md, docs/gltf.md): the loader against files made here and by
# third-party converters, the export against the Khronos glTF-Validator, and the export played by three.js
# in headless Chromium against seamless-play's frames. The node packages are tests/gltf/package.json's,
# installed by scripts/setup (npm ci); the converters and Chromium are Debian's. A missing tool fails the
# test that needs it (with the command that installs it); nothing is skipped. Needs the offline tool.
if(NOT TARGET seamless_bake_core)
  return()
endif()
# Test files made here, compressed ones with the encoders of the libraries the baker decodes with.
find_package(meshoptimizer REQUIRED)
find_package(draco REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(seamless_gltf_test_files STATIC ../support/gltf_builder.cpp ../support/gltf_compressed.cpp
  ../support/gltf_hostile.cpp)
target_include_directories(seamless_gltf_test_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(seamless_gltf_test_files PUBLIC nlohmann_json::nlohmann_json PRIVATE meshoptimizer::meshoptimizer draco::draco)

add_executable(gltf_input_tests gltf_input_test.cpp)
target_link_libraries(gltf_input_tests PRIVATE seamless_bake_core seamless_gltf_test_files meshoptimizer::meshoptimizer
  GTest::gtest_main)
target_compile_definitions(gltf_input_tests PRIVATE
  SEAMLESS_BAKE_EXE="$<TARGET_FILE:seamless-bake>"
  SEAMLESS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(gltf_input_tests seamless-bake)
gtest_discover_tests(gltf_input_tests TEST_PREFIX "gltf." DISCOVERY_TIMEOUT 60)

set(SEAMLESS_GLTF_TOOL_DEFINITIONS
  SEAMLESS_BAKE_EXE="$<TARGET_FILE:seamless-bake>"
  SEAMLESS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  SEAMLESS_GLTF_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The engines against seamless-play's frames: with platform/ only.
if(TARGET seamless-play)
  add_executable(gltf_engine_tests gltf_engine_test.cpp)
  target_link_libraries(gltf_engine_tests PRIVATE seamless_bake_core seamless_test_prism_case seamless::platform GTest::gtest_main)
  target_compile_definitions(gltf_engine_tests PRIVATE ${SEAMLESS_GLTF_TOOL_DEFINITIONS}
    SEAMLESS_PLAY_EXE="$<TARGET_FILE:seamless-play>")
  add_dependencies(gltf_engine_tests seamless-bake seamless-play)
  gtest_discover_tests(gltf_engine_tests TEST_PREFIX "gltf." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

add_executable(gltf_export_tests gltf_export_test.cpp)
target_link_libraries(gltf_export_tests PRIVATE seamless_bake_core seamless_gltf_test_files seamless_test_prism_case
  seamless::easing_names GTest::gtest_main)
target_compile_definitions(gltf_export_tests PRIVATE ${SEAMLESS_GLTF_TOOL_DEFINITIONS})
add_dependencies(gltf_export_tests seamless-bake)
gtest_discover_tests(gltf_export_tests TEST_PREFIX "gltf." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(gltf_converter_tests gltf_converter_test.cpp)
target_link_libraries(gltf_converter_tests PRIVATE seamless_bake_core seamless_test_prism_case GTest::gtest_main)
target_compile_definitions(gltf_converter_tests PRIVATE ${SEAMLESS_GLTF_TOOL_DEFINITIONS})
add_dependencies(gltf_converter_tests seamless-bake)
gtest_discover_tests(gltf_converter_tests TEST_PREFIX "gltf." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
