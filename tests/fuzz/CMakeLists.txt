# The .seam reader's fuzz target (docs/fuzzing.md).
# - Always (cross builds too): seam_fuzz_replay_tests replays tests/fuzz/corpus and tests/fuzz/bad through
#   the fuzz entry point (seam_reader_fuzz.cpp compiled in), checks bad/MANIFEST.txt, and that the committed
#   files are what the generator seam_fuzz_make_fixtures writes (it needs only the .seam writer).
# - With SEAMLESS_FUZZ=ON and clang: the libFuzzer binary seam_reader_fuzz (scripts/fuzz builds and runs it).
option(SEAMLESS_FUZZ "Build the libFuzzer targets seam_reader_fuzz, bake_inputs_fuzz, image_header_fuzz, gltf_input_fuzz (clang only)" OFF)

add_library(seam_fuzz_fixtures STATIC seam_fixtures.cpp)
target_include_directories(seam_fuzz_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seam_fuzz_fixtures PUBLIC seamless_test_support)
add_executable(seam_fuzz_make_fixtures make_seam_fixtures.cpp)
target_link_libraries(seam_fuzz_make_fixtures PRIVATE seam_fuzz_fixtures)

# Each replay test also replays its target's kept corpus, kept/TARGET/ (what scripts/fuzz merged in), through
# kept_corpus_replay_test.cpp compiled into it.
function(seamless_replay_kept_corpus test_target fuzz_target suite)
  target_sources(${test_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/kept_corpus_replay_test.cpp)
  target_compile_definitions(${test_target} PRIVATE KEPT_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/kept/${fuzz_target}"
                                                    KEPT_CORPUS_SUITE=${suite})
endfunction()

add_executable(seam_fuzz_replay_tests seam_fuzz_replay_test.cpp seam_reader_fuzz.cpp)
target_link_libraries(seam_fuzz_replay_tests PRIVATE seam_fuzz_fixtures GTest::gtest_main)
target_compile_definitions(seam_fuzz_replay_tests PRIVATE SEAM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
seamless_replay_kept_corpus(seam_fuzz_replay_tests seam_reader_fuzz SeamReaderKept)

# PRE_TEST: the fixture list is read when ctest runs, so a new file in bad/ needs no rebuild.
gtest_discover_tests(seam_fuzz_replay_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS runtime)

# The compact layout's decoder: its seeds (compact_corpus/) replayed always, cross builds included; where
# the compact encoder is built, the generator make_compact_seeds and the check that the seeds are its own.
add_executable(seam_compact_replay_tests seam_compact_replay_test.cpp seam_compact_fuzz.cpp)
target_link_libraries(seam_compact_replay_tests PRIVATE seamless::runtime GTest::gtest_main)
target_include_directories(seam_compact_replay_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(seam_compact_replay_tests PRIVATE SEAM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
if(TARGET seamless_seam_compact)
  add_library(seam_compact_seeds STATIC compact_seeds.cpp)
  target_link_libraries(seam_compact_seeds PUBLIC seamless_seam_compact seamless_test_support)
  target_include_directories(seam_compact_seeds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  add_executable(make_compact_seeds make_compact_seeds.cpp)
  target_link_libraries(make_compact_seeds PRIVATE seam_compact_seeds)
  target_link_libraries(seam_compact_replay_tests PRIVATE seam_compact_seeds)
  target_compile_definitions(seam_compact_replay_tests PRIVATE SEAM_COMPACT_SEEDS=1)
endif()
seamless_replay_kept_corpus(seam_compact_replay_tests seam_compact_fuzz SeamCompactKept)
gtest_discover_tests(seam_compact_replay_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 120 PROPERTIES LABELS runtime)

# The baker's own input handling (OBJ checks, corners JSON): replayed always, fuzzed with SEAMLESS_FUZZ.
if(TARGET seamless_bake_core)
  add_executable(bake_inputs_replay_tests bake_inputs_replay_test.cpp bake_inputs_fuzz.cpp)
  target_link_libraries(bake_inputs_replay_tests PRIVATE seamless_bake_core GTest::gtest_main)
  target_compile_definitions(bake_inputs_replay_tests PRIVATE BAKE_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bake_corpus")
  seamless_replay_kept_corpus(bake_inputs_replay_tests bake_inputs_fuzz BakeInputsKept)
  gtest_discover_tests(bake_inputs_replay_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60)
endif()

# The baker's image path (header checks before any decode): replayed always, fuzzed with SEAMLESS_FUZZ.
if(TARGET seamless_bake_core)
  add_executable(image_header_replay_tests image_header_replay_test.cpp image_header_fuzz.cpp)
  target_link_libraries(image_header_replay_tests PRIVATE seamless_bake_core GTest::gtest_main)
  target_compile_definitions(image_header_replay_tests PRIVATE IMAGE_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/image_corpus")
  seamless_replay_kept_corpus(image_header_replay_tests image_header_fuzz ImageHeaderKept)
  gtest_discover_tests(image_header_replay_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60)
  add_executable(image_fuzz_make_seeds make_image_seeds.cpp)
  target_link_libraries(image_fuzz_make_seeds PRIVATE seamless_bake_core)
endif()

# A libFuzzer target of the baker's input code: the given sources compiled in, on the bake core, with
# the caller's SEAM_FUZZ_FLAGS.
function(seamless_baker_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/offline_tool/src)
  target_link_libraries(${name} PRIVATE seamless_bake_core)
  target_compile_options(${name} PRIVATE ${SEAM_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${SEAM_FUZZ_FLAGS})
endfunction()

if(SEAMLESS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "SEAMLESS_FUZZ needs clang (libFuzzer); seam_reader_fuzz is not built with ${CMAKE_CXX_COMPILER_ID}")
  else()
    set(SEAM_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
    # The reader is compiled into the target itself, instrumented for coverage and sanitised (the
    # project's runtime library is built without -fsanitize=fuzzer).
    add_executable(seam_reader_fuzz seam_reader_fuzz.cpp ${PROJECT_SOURCE_DIR}/runtime/src/seam_reader.cpp
                                    ${PROJECT_SOURCE_DIR}/runtime/src/crc32.cpp ${PROJECT_SOURCE_DIR}/runtime/src/meshopt_codecs.cpp)
    target_include_directories(seam_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/runtime/src)
    # meshoptimizer's codecs (cmake/MeshoptimizerSource.cmake), as system headers: upstream's code, not ours.
    target_include_directories(seam_reader_fuzz SYSTEM PRIVATE ${SEAMLESS_MESHOPT_SOURCE_DIR})
    target_compile_options(seam_reader_fuzz PRIVATE ${SEAM_FUZZ_FLAGS} -fno-exceptions -fno-rtti)
    target_link_options(seam_reader_fuzz PRIVATE ${SEAM_FUZZ_FLAGS})
    # The compact decoder the same way, with meshoptimizer's codecs compiled in and instrumented too.
    add_executable(seam_compact_fuzz seam_compact_fuzz.cpp ${PROJECT_SOURCE_DIR}/runtime/src/seam_reader.cpp
                                     ${PROJECT_SOURCE_DIR}/runtime/src/crc32.cpp ${PROJECT_SOURCE_DIR}/runtime/src/meshopt_codecs.cpp)
    target_include_directories(seam_compact_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/runtime/src
                                                         ${CMAKE_CURRENT_SOURCE_DIR})
    target_include_directories(seam_compact_fuzz SYSTEM PRIVATE ${SEAMLESS_MESHOPT_SOURCE_DIR})
    target_compile_options(seam_compact_fuzz PRIVATE ${SEAM_FUZZ_FLAGS} -fno-exceptions -fno-rtti)
    target_link_options(seam_compact_fuzz PRIVATE ${SEAM_FUZZ_FLAGS})
    # The baker's loaders, compiled into the target for coverage (their objects take precedence over the
    # bake core's copies); OpenCV, tinyobjloader and nlohmann-json come from the bake core's interface.
    seamless_baker_fuzz_target(bake_inputs_fuzz bake_inputs_fuzz.cpp ${PROJECT_SOURCE_DIR}/offline_tool/src/io/obj_mesh.cpp
                                                ${PROJECT_SOURCE_DIR}/offline_tool/src/corners/image_corners.cpp)
    seamless_baker_fuzz_target(image_header_fuzz image_header_fuzz.cpp ${PROJECT_SOURCE_DIR}/offline_tool/src/io/image_header.cpp
                                                 ${PROJECT_SOURCE_DIR}/offline_tool/src/corners/image_corners.cpp)
  endif()
endif()

# The baker's glTF input (docs/fuzzing.md): replayed always with the generated seeds of gltf_corpus/,
# fuzzed with SEAMLESS_FUZZ (FUZZ_TARGET=gltf_input_fuzz scripts/fuzz).
if(TARGET seamless_gltf_test_files)
  add_library(gltf_fuzz_seeds STATIC gltf_seeds.cpp)
  target_link_libraries(gltf_fuzz_seeds PUBLIC seamless_gltf_test_files)
  target_include_directories(gltf_fuzz_seeds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  add_executable(gltf_fuzz_make_corpus make_gltf_corpus.cpp)
  target_link_libraries(gltf_fuzz_make_corpus PRIVATE gltf_fuzz_seeds)
  # seamless-make-hostile-set DIR: the glTF and compressed-payload cases of scripts/hostile-sweep.
  add_executable(seamless-make-hostile-set ${CMAKE_CURRENT_SOURCE_DIR}/../support/make_hostile_set_main.cpp)
  target_link_libraries(seamless-make-hostile-set PRIVATE gltf_fuzz_seeds)
  add_executable(gltf_input_replay_tests gltf_input_replay_test.cpp gltf_input_fuzz.cpp)
  target_link_libraries(gltf_input_replay_tests PRIVATE seamless_bake_core gltf_fuzz_seeds GTest::gtest_main)
  target_compile_definitions(gltf_input_replay_tests PRIVATE GLTF_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gltf_corpus")
  seamless_replay_kept_corpus(gltf_input_replay_tests gltf_input_fuzz GltfInputKept)
  gtest_discover_tests(gltf_input_replay_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60)
endif()
if(SEAMLESS_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND TARGET seamless_bake_core)
  find_package(meshoptimizer REQUIRED)
  find_package(draco REQUIRED)
  # The glTF loader and tinygltf compiled into the target for coverage (they take precedence over the
  # bake core's copies); meshoptimizer and Draco are linked as they are.
  seamless_baker_fuzz_target(gltf_input_fuzz gltf_input_fuzz.cpp
    ${PROJECT_SOURCE_DIR}/offline_tool/src/io/gltf_mesh.cpp ${PROJECT_SOURCE_DIR}/offline_tool/src/io/gltf_accessors.cpp
    ${PROJECT_SOURCE_DIR}/offline_tool/src/io/gltf_draco.cpp ${PROJECT_SOURCE_DIR}/offline_tool/src/io/gltf_files.cpp
    ${PROJECT_SOURCE_DIR}/offline_tool/src/io/gltf_json_checks.cpp ${PROJECT_SOURCE_DIR}/offline_tool/src/io/tinygltf_impl.cpp)
  target_link_libraries(gltf_input_fuzz PRIVATE meshoptimizer::meshoptimizer draco::draco)
endif()
