# The offline tool, one library per folder of src/ (the walls below):
#   seamless_seam_writer   the .seam encoder (io/): standard library and the runtime's format header only
#   seamless_vap           the VAP solver (vap/, docs/vap.md): standard library and threads only, no I/O
#   seamless_seam_compact  the compact layout's encoder (io/), on the writer (meshoptimizer)
#   seamless_io            the files (io/): OBJ and glTF in, the glTF export; tinyobjloader, tinygltf,
#                          meshoptimizer, Draco, nlohmann-json
#   seamless_corners       all OpenCV code (corners/): image loading, corner detection, the foreground
#   seamless_bake          the pipeline and its report (bake/), on the others
#   seamless_bake_core     all of the above as one, for the tests and tools
#   seamless_bake_cli      the command line's exit codes and help format (cli/, CLI11), linked only by
#                          seamless-bake
# The writer is built in every configuration (the tests use it), the solver too except in cross builds
# without the tool; the rest only with SEAMLESS_BUILD_OFFLINE_TOOL.
find_package(Threads REQUIRED)

# The walls (tests/layout/walls.cmake): each folder's library has its own include root,
# include-roots/FOLDER/, which holds only a link to that source folder, so a file sees the folders of the
# libraries it links and no others: an include across a wall does not compile. The roots are in the
# source tree, so every build folder compiles the same paths (and ccache reuses another's objects).
function(seamless_folder_root target folder)
  target_include_directories(${target} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include-roots/${folder}")
endfunction()

add_library(seamless_seam_writer STATIC src/io/seam_writer.cpp)
seamless_folder_root(seamless_seam_writer io)
target_link_libraries(seamless_seam_writer PUBLIC seamless::runtime)

# Cross builds are for devices: they leave the solver (and its tests) out unless the baker is built too.
if(CMAKE_CROSSCOMPILING AND NOT SEAMLESS_BUILD_OFFLINE_TOOL)
  return()
endif()

add_library(seamless_vap STATIC
  src/vap/algorithm_table.cpp
  src/vap/instance.cpp
  src/vap/view.cpp
  src/vap/view_search.cpp
  src/vap/objective.cpp
  src/vap/coverage.cpp
  src/vap/evaluator.cpp
  src/vap/gain_table.cpp
  src/vap/pair_bins.cpp
  src/vap/row_kernels.cpp
  src/vap/thread_pool.cpp
  src/vap/search.cpp
  src/vap/greedy.cpp
  src/vap/local_search.cpp
  src/vap/multilevel.cpp
  src/vap/simulated_annealing.cpp
  src/vap/iterated_local_search.cpp
)
# Without trapping math the compiler may compute both sides of a select, so the row loops vectorise; no
# result changes (row_kernels.h).
set_source_files_properties(src/vap/row_kernels.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
seamless_folder_root(seamless_vap vap)
target_link_libraries(seamless_vap PUBLIC Threads::Threads)

if(NOT SEAMLESS_BUILD_OFFLINE_TOOL)
  return()
endif()

find_package(SeamlessOpenCV REQUIRED)
find_package(tinyobjloader REQUIRED)
# tinygltf: only the header of Debian's libtinygltf-dev; src/io/tinygltf_impl.cpp compiles it.
find_path(SEAMLESS_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_package(meshoptimizer REQUIRED)  # EXT_meshopt_compression decoding, the compact .seam layout
find_package(draco REQUIRED)          # KHR_draco_mesh_compression decoding
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# The compact .seam layout's encoder (reordering, quantisation, meshoptimizer's codecs): the writer and
# meshoptimizer only, so the runtime's tests of compact files link it without the rest of the baker.
add_library(seamless_seam_compact STATIC src/io/seam_compact.cpp)
target_link_libraries(seamless_seam_compact PUBLIC seamless_seam_writer PRIVATE meshoptimizer::meshoptimizer)

# io/: the files (meshes into io/mesh.h, image headers, the glTF writer, atomic outputs).
add_library(seamless_io STATIC
  src/io/atomic_file.cpp
  src/io/gltf_accessors.cpp
  src/io/gltf_buffer.cpp
  src/io/gltf_draco.cpp
  src/io/gltf_files.cpp
  src/io/gltf_json_checks.cpp
  src/io/gltf_mesh.cpp
  src/io/gltf_quantized.cpp
  src/io/gltf_writer.cpp
  src/io/image_header.cpp
  src/io/input_error.cpp
  src/io/mesh_input.cpp
  src/io/obj_mesh.cpp
  src/io/tinygltf_impl.cpp
)
target_include_directories(seamless_io SYSTEM PUBLIC ${SEAMLESS_TINYGLTF_INCLUDE_DIR})
target_link_libraries(seamless_io PUBLIC seamless_seam_writer seamless_seam_compact seamless::runtime
  tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json PRIVATE meshoptimizer::meshoptimizer draco::draco)
target_compile_definitions(seamless_io PUBLIC SEAMLESS_VERSION="${PROJECT_VERSION}")

# corners/: everything OpenCV does (image loading, corner detection, the foreground).
add_library(seamless_corners STATIC
  src/corners/contour_corners.cpp
  src/corners/foreground.cpp
  src/corners/image_corners.cpp
  src/corners/image_tools.cpp
)
seamless_folder_root(seamless_corners corners)
target_link_libraries(seamless_corners PUBLIC seamless_io seamless_vap SeamlessOpenCV::OpenCV nlohmann_json::nlohmann_json)

# bake/: the pipeline and its report.
add_library(seamless_bake STATIC
  src/bake/bake.cpp
  src/bake/fidelity.cpp
  src/bake/memory_budget.cpp
  src/bake/report.cpp
)
seamless_folder_root(seamless_bake bake)
target_link_libraries(seamless_bake PUBLIC seamless_corners seamless_io seamless_vap seamless::runtime
  seamless::easing_names nlohmann_json::nlohmann_json PRIVATE meshoptimizer::meshoptimizer)
# --preview renders through platform/ (headless EGL); without it (SEAMLESS_BUILD_PLATFORM=OFF) the baker
# refuses --preview.
if(TARGET seamless::platform)
  target_link_libraries(seamless_bake PUBLIC seamless::platform)
  target_compile_definitions(seamless_bake PUBLIC SEAMLESS_HAVE_PREVIEW=1)
else()
  target_compile_definitions(seamless_bake PUBLIC SEAMLESS_HAVE_PREVIEW=0)
endif()
# The tests and tools take the baker's libraries as one.
add_library(seamless_bake_core INTERFACE)
target_link_libraries(seamless_bake_core INTERFACE seamless_bake)

# cli/: the command line, only in the executable (and the tests of its exit codes).
add_library(seamless_bake_cli STATIC src/cli/exit_codes.cpp src/cli/help_formatter.cpp)
seamless_folder_root(seamless_bake_cli cli)
target_link_libraries(seamless_bake_cli PUBLIC seamless_bake CLI11::CLI11)
add_executable(seamless-bake src/cli/bake_main.cpp)
target_link_libraries(seamless-bake PRIVATE seamless_bake_cli)
add_executable(seamless::bake ALIAS seamless-bake)

# Benchmarks (not run by ctest): scripts/bench runs it and docs/BENCHMARKS.md records its output.
if(SEAMLESS_BUILD_BENCHMARKS)
  add_executable(seamless-vap-bench bench/vap_bench.cpp)
  target_link_libraries(seamless-vap-bench PRIVATE seamless_bake_core)
  target_compile_definitions(seamless-vap-bench PRIVATE SEAMLESS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endif()

# Test-case maker: a mesh's silhouette as a flat icon (docs/BENCHMARKS.md, tests).
add_executable(seamless-silhouette tools/silhouette.cpp)
target_link_libraries(seamless-silhouette PRIVATE seamless_bake_core CLI11::CLI11)

# The end-frame score and a reference view search (scripts/measure-views, docs/BENCHMARKS.md).
add_executable(seamless-view-score tools/view_score.cpp)
target_link_libraries(seamless-view-score PRIVATE seamless_bake_core CLI11::CLI11)
set_source_files_properties(src/io/seam_compact.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)  # the reader's float rules
