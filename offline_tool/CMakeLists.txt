# The offline tool: seamless-bake and the VAP solver. OpenCV, tinyobjloader, CLI11 and nlohmann-json
# are used here and nowhere else.
find_package(SeamlessOpenCV REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# The solver and its I/O as a library, so that the tests and the CLI share it.
add_library(seamless_bake_core STATIC
  src/bake/bake.cpp
  src/bake/memory_budget.cpp
  src/cli/exit_codes.cpp
  src/io/atomic_file.cpp
  src/io/image_corners.cpp
  src/io/image_header.cpp
  src/io/obj_mesh.cpp
  src/io/report.cpp
  src/io/seam_writer.cpp
  src/vap/instance.cpp
  src/vap/objective.cpp
  src/vap/evaluator.cpp
  src/vap/gain_table.cpp
  src/vap/thread_pool.cpp
  src/vap/search.cpp
  src/vap/greedy.cpp
  src/vap/local_search.cpp
  src/vap/simulated_annealing.cpp
  src/vap/iterated_local_search.cpp
)
target_include_directories(seamless_bake_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(seamless_bake_core PUBLIC seamless::runtime seamless::platform SeamlessOpenCV::OpenCV
  tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(seamless_bake_core PUBLIC SEAMLESS_VERSION="${PROJECT_VERSION}")

add_executable(seamless-bake src/cli/bake_main.cpp)
target_link_libraries(seamless-bake PRIVATE seamless_bake_core CLI11::CLI11)

# Benchmarks (not run by ctest): scripts/bench runs it and docs/BENCHMARKS.md records its output.
if(SEAMLESS_BUILD_BENCHMARKS)
  add_executable(seamless-vap-bench bench/vap_bench.cpp)
  target_link_libraries(seamless-vap-bench PRIVATE seamless_bake_core)
  target_compile_definitions(seamless-vap-bench PRIVATE SEAMLESS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endif()
