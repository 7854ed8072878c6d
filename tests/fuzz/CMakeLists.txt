# The .seam reader's fuzz target (docs/fuzzing.md).
# - Always (cross builds too): seam_fuzz_replay_tests replays tests/fuzz/corpus and tests/fuzz/bad through
#   the fuzz entry point (seam_reader_fuzz.cpp compiled in), checks bad/MANIFEST.txt, and that the committed
#   files are what the generator seam_fuzz_make_fixtures writes (it needs only the .seam writer).
# - With SEAMLESS_FUZZ=ON and clang: the libFuzzer binary seam_reader_fuzz (scripts/fuzz builds and runs it).
option(SEAMLESS_FUZZ "Build the libFuzzer target seam_reader_fuzz (clang only)" OFF)

add_library(seam_fuzz_fixtures STATIC seam_fixtures.cpp)
target_include_directories(seam_fuzz_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seam_fuzz_fixtures PUBLIC seamless_test_support)
add_executable(seam_fuzz_make_fixtures make_seam_fixtures.cpp)
target_link_libraries(seam_fuzz_make_fixtures PRIVATE seam_fuzz_fixtures)

add_executable(seam_fuzz_replay_tests seam_fuzz_replay_test.cpp seam_reader_fuzz.cpp)
target_link_libraries(seam_fuzz_replay_tests PRIVATE seam_fuzz_fixtures GTest::gtest_main)
target_compile_definitions(seam_fuzz_replay_tests PRIVATE SEAM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# PRE_TEST: the fixture list is read when ctest runs, so a new file in bad/ needs no rebuild.
gtest_discover_tests(seam_fuzz_replay_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS runtime)

# The baker's own input handling (OBJ checks, corners JSON): replayed always, fuzzed with SEAMLESS_FUZZ.
if(TARGET seamless_bake_core)
  add_executable(bake_inputs_replay_tests bake_inputs_replay_test.cpp bake_inputs_fuzz.cpp)
  target_link_libraries(bake_inputs_replay_tests PRIVATE seamless_bake_core GTest::gtest_main)
  target_compile_definitions(bake_inputs_replay_tests PRIVATE BAKE_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bake_corpus")
  gtest_discover_tests(bake_inputs_replay_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60)
endif()

if(SEAMLESS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "SEAMLESS_FUZZ needs clang (libFuzzer); seam_reader_fuzz is not built with ${CMAKE_CXX_COMPILER_ID}")
  else()
    set(SEAM_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
    # The reader is compiled into the target itself, instrumented for coverage and sanitised (the
    # project's runtime library is built without -fsanitize=fuzzer).
    add_executable(seam_reader_fuzz seam_reader_fuzz.cpp ${PROJECT_SOURCE_DIR}/runtime/src/seam_reader.cpp)
    target_include_directories(seam_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/runtime/src)
    target_compile_options(seam_reader_fuzz PRIVATE ${SEAM_FUZZ_FLAGS} -fno-exceptions -fno-rtti)
    target_link_options(seam_reader_fuzz PRIVATE ${SEAM_FUZZ_FLAGS})
    # The baker's loaders, compiled into the target for coverage (their objects take precedence over the
    # bake core's copies); OpenCV, tinyobjloader and nlohmann-json come from the bake core's interface.
    add_executable(bake_inputs_fuzz bake_inputs_fuzz.cpp ${PROJECT_SOURCE_DIR}/offline_tool/src/io/obj_mesh.cpp
                                    ${PROJECT_SOURCE_DIR}/offline_tool/src/io/image_corners.cpp)
    target_include_directories(bake_inputs_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/offline_tool/src)
    target_link_libraries(bake_inputs_fuzz PRIVATE seamless_bake_core)
    target_compile_options(bake_inputs_fuzz PRIVATE ${SEAM_FUZZ_FLAGS})
    target_link_options(bake_inputs_fuzz PRIVATE ${SEAM_FUZZ_FLAGS})
  endif()
endif()
