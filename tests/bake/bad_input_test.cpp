// Every bad input seamless-bake knows, one ctest case each (docs/errors.md names them): the exit code, a
// message naming the file (and line) and the problem, no output written and none clobbered, no temporary
// left behind, and, for the memory limits, a peak memory that shows nothing large was allocated.
#include "bake_process.h"
#include "gltf_builder.h"
#include "gltf_compressed.h"
#include "gltf_hostile.h"
#include "prism_case.h"
#include "test_dir.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";
const std::string kCrossObj = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";

// Where a case writes its inputs.
struct Workspace {
    fs::path dir;
    std::string path(const std::string& name) const { return (dir / name).string(); }
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(path(name), std::ios::binary) << bytes;
        return path(name);
    }
};

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string be32(uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// A PNG signature and an IHDR chunk claiming width x height (8-bit RGBA), and no image data: enough for
// the header check, which must refuse it before any decoder runs.
std::string png_header_only(uint32_t width, uint32_t height) {
    const std::string ihdr = "IHDR" + be32(width) + be32(height) + std::string("\x08\x06\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(seam_crc32(0, ihdr.data(), ihdr.size()));
}

std::string le32(uint32_t v) {
    return {static_cast<char>(v), static_cast<char>(v >> 8), static_cast<char>(v >> 16), static_cast<char>(v >> 24)};
}

// `png` with its IHDR's height replaced (and the chunk's CRC made right).
std::string with_png_height(std::string png, uint32_t height) {
    png.replace(20, 4, be32(height));
    png.replace(29, 4, be32(seam_crc32(0, png.data() + 12, 17)));
    return png;
}

// A JPEG that is only its start and a frame header (SOF0) of width x height.
std::string jpeg_frame_only(uint32_t width, uint32_t height) {
    return std::string("\xFF\xD8\xFF\xC0\x00\x0B\x08", 7) + std::string(1, static_cast<char>(height >> 8)) +
           std::string(1, static_cast<char>(height)) + std::string(1, static_cast<char>(width >> 8)) +
           std::string(1, static_cast<char>(width)) + std::string("\x01\x01\x11\x00", 4);
}

// One face through `n` random points: it crosses itself everywhere.
std::string scribble_obj(int n) {
    std::string obj;
    uint32_t state = 12345;
    const auto next = [&] { return (state = state * 1664525u + 1013904223u) / 4294967296.0; };
    for (int k = 0; k < n; ++k) obj += "v " + std::to_string(next()) + " " + std::to_string(next()) + " 0\n";
    obj += "f";
    for (int k = 1; k <= n; ++k) obj += " " + std::to_string(k);
    return obj + "\n";
}

std::string corners_json(int count) {
    std::string json = "{\"corners\": [";
    for (int k = 0; k < count; ++k)
        json += (k ? ", [" : "[") + std::to_string((k * 37) % 256) + ", " + std::to_string((k * 91) % 256) + "]";
    return json + "]}";
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";

struct BadInput {
    std::string name;
    // Writes the case's files and returns the arguments before "-o OUT --report REPORT -q".
    std::function<std::vector<std::string>(const Workspace&)> arguments;
    int exit_code;
    std::string file;                   // must appear in the message ("" for usage errors)
    std::vector<std::string> messages;  // each must appear in the message
    long max_peak_rss_kib = 0;          // when > 0: the bake's peak memory stays below it (not under ASan)
    std::string output = "out.seam";    // the -o path inside the workspace
};

std::vector<std::string> obj_case(const Workspace& w, const std::string& text) {
    return {kCrossPng, w.write("mesh.obj", text)};
}

// glTF cases: the file `name` of `bytes` as the mesh.
std::vector<std::string> gltf_case(const Workspace& w, const std::string& name, const std::vector<uint8_t>& bytes) {
    return {kCrossPng, w.write(name, std::string(bytes.begin(), bytes.end()))};
}

// One triangle, unindexed, as seamless::testing::GltfBuilder makes it; `edit` changes its JSON.
seamless::testing::GltfBuilder gltf_triangle(const std::function<void(nlohmann::json&)>& edit = {}) {
    seamless::testing::GltfBuilder b;
    b.scene({b.node(b.mesh(b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0}), -1))});
    if (edit) edit(b.doc);
    return b;
}

// A .gltf of one triangle (in buffer 0, `triangle.bin`) and of the buffers `extra` (uri, byteLength)
// whose files are `sizes` bytes of holes (sparse: nothing is written).
std::vector<std::string> gltf_with_sparse_buffers(const Workspace& w, uint64_t byte_length, const std::vector<uint64_t>& sizes) {
    seamless::testing::GltfBuilder b = gltf_triangle();
    b.doc["buffers"][0] = nullptr;
    for (size_t k = 0; k < sizes.size(); ++k) {
        const std::string name = "big" + std::to_string(k) + ".bin";
        std::ofstream(w.path(name)).close();
        fs::resize_file(w.path(name), sizes[k]);
        b.doc["buffers"].push_back({{"uri", name}, {"byteLength", byte_length}});
    }
    b.write(w.path("triangle.gltf"), seamless::testing::GltfStorage::ExternalBin);
    return {kCrossPng, w.path("triangle.gltf")};
}

// A tetrahedron, for the compressed files.
const std::vector<float> kTetrahedron = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::vector<uint32_t> kTetrahedronTriangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};

const std::vector<BadInput>& bad_inputs() {
    static const std::vector<BadInput> cases = {
        // --- the mesh (OBJ) ---
        {"obj_missing", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.path("missing.obj")}; }, 1,
         "missing.obj", {"cannot open the mesh file"}},
        {"obj_no_vertices", [](const Workspace& w) { return obj_case(w, "# nothing\n"); }, 1, "mesh.obj",
         {"no vertices"}},
        {"obj_no_triangles", [](const Workspace& w) { return obj_case(w, kTriangle); }, 1, "mesh.obj",
         {"no triangles", "no 'f' record with 3 or more vertices"}},
        {"obj_face_with_two_vertices", [](const Workspace& w) { return obj_case(w, kTriangle + "f 1 2\n"); }, 1,
         "mesh.obj", {"line 4: face has 2 vertex reference(s)", "at least 3"}},
        {"obj_face_with_one_vertex", [](const Workspace& w) { return obj_case(w, kTriangle + "f 3\nf 1 2 3\n"); }, 1,
         "mesh.obj", {"line 4: face has 1 vertex reference(s)"}},
        {"obj_vertex_with_one_coordinate", [](const Workspace& w) { return obj_case(w, "v 1\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"); },
         1, "mesh.obj", {"line 1: vertex 1 has 1 coordinate(s)", "three (x y z)"}},
        {"obj_vertex_with_two_coordinates",
         [](const Workspace& w) { return obj_case(w, "v 0 0 0\n\nv 1 2\nv 1 1 0\nf 1 2 3\n"); }, 1, "mesh.obj",
         {"line 3: vertex 2 has 2 coordinate(s)"}},
        {"obj_vertex_not_a_number", [](const Workspace& w) { return obj_case(w, "v 0 0 0\nv 1 0x10 0\nv 1 1 0\nf 1 2 3\n"); },
         1, "mesh.obj", {"line 2: vertex 2", "not a decimal number ('0x10')"}},
        // The arguments swapped, or a transition file given as the mesh: named for what they are.
        {"mesh_is_an_image", [](const Workspace&) { return std::vector<std::string>{kCrossObj, kCrossPng}; }, 1, "cross.png",
         {"this is a PNG image, not a mesh: the image comes first (seamless-bake IMAGE MESH -o OUT.seam)"}},
        {"image_is_a_mesh", [](const Workspace&) { return std::vector<std::string>{kCrossObj, kCrossObj}; }, 1, "cross.obj",
         {"not an image the baker reads", "(this looks like a mesh: the image comes first"}},
        {"mesh_is_a_seam_file",
         [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("t.seam", std::string("SEAM") + std::string(60, '\0'))}; },
         1, "t.seam", {"this is a .seam transition file, not a mesh"}},
        // Mesh formats the baker does not read: named, not taken for an OBJ with no vertices.
        {"mesh_is_ply", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.ply", "ply\nformat ascii 1.0\nelement vertex 3\n")}; },
         1, "m.ply", {"PLY meshes are not read", "Wavefront OBJ (.obj) and glTF 2.0 (.gltf, .glb)"}},
        {"mesh_is_ascii_stl_named_obj",
         [](const Workspace& w) { return obj_case(w, "solid part\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"); }, 1,
         "mesh.obj", {"STL meshes are not read"}},
        {"mesh_is_binary_stl", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.stl", std::string(84, '\0'))}; },
         1, "m.stl", {".stl meshes are not read"}},
        {"mesh_is_binary_ply_with_an_obj_line_in_its_data",
         [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.ply", "ply\nformat binary_little_endian 1.0\nv 1\n")}; },
         1, "m.ply", {"PLY meshes are not read"}},
        {"mesh_is_fbx", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.obj", std::string("Kaydara FBX Binary  ") + '\0')}; },
         1, "m.obj", {"FBX meshes are not read"}},
        {"mesh_is_glb_named_obj", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.obj", std::string("glTF\2\0\0\0", 8))}; },
         1, "m.obj", {"this is a binary glTF file; name it .glb"}},
        {"obj_vertex_nan", [](const Workspace& w) { return obj_case(w, "v 0 0 0\nv nan 1 0\nv 1 1 0\nf 1 2 3\n"); }, 1,
         "mesh.obj", {"line 2: vertex 2 has a non-finite coordinate ('nan')"}},
        {"obj_vertex_beyond_float", [](const Workspace& w) { return obj_case(w, "v 0 0 0\nv 1e39 1 0\nv 1 1 0\nf 1 2 3\n"); },
         1, "mesh.obj", {"line 2: vertex 2", "beyond +-1e36", "('1e39')"}},
        // Finite floats, but a 3e38 mesh cannot be drawn (the renderer's matrices would leave the normal floats).
        {"obj_vertex_beyond_drawable", [](const Workspace& w) { return obj_case(w, "v 0 0 0\nv -3e38 1 0\nv 1 1 0\nf 1 2 3\n"); },
         1, "mesh.obj", {"line 2: vertex 2", "beyond +-1e36, the largest coordinate the renderer can draw", "scale the mesh down"}},
        {"obj_index_past_the_end", [](const Workspace& w) { return obj_case(w, kTriangle + "f 1 2 7\n"); }, 1, "mesh.obj",
         {"line 4: face index '7' refers to vertex 7; the file has 3 vertices"}},
        {"obj_relative_index_before_the_first",
         [](const Workspace& w) { return obj_case(w, kTriangle + "v 0 1 0\nf -5 -3 -2\n"); }, 1, "mesh.obj",
         {"line 5: face index '-5' is relative", "4 vertices defined before this line", "resolves to vertex 0",
          "outside the vertex list 1..4"}},
        {"obj_index_above_32_bits", [](const Workspace& w) { return obj_case(w, kTriangle + "f 1 2 99999999999\n"); }, 1,
         "mesh.obj", {"line 4: face index '99999999999' does not fit in 32 bits"}},
        {"obj_index_zero", [](const Workspace& w) { return obj_case(w, kTriangle + "f 0 1 2\n"); }, 1, "mesh.obj",
         {"line 4: face index '0' is 0", "start at 1"}},
        {"obj_index_not_an_integer", [](const Workspace& w) { return obj_case(w, kTriangle + "f 1 2 3x\n"); }, 1,
         "mesh.obj", {"line 4: face index '3x' is not an integer"}},
        // Ear clipping gives up within its work bound (obj_mesh.cpp) instead of running for minutes.
        {"obj_face_that_crosses_itself_everywhere", [](const Workspace& w) { return obj_case(w, scribble_obj(20000)); }, 1,
         "mesh.obj", {"line 20001: face of 20000 vertices: ear clipping found no triangulation within 256 steps a vertex",
                      "triangulate it in the modelling tool"}},
        {"obj_all_vertices_coincide", [](const Workspace& w) { return obj_case(w, "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"); },
         1, "mesh.obj", {"degenerate problem", "all mesh vertices coincide"}},
        // --- the mesh (glTF): what a hostile file does to a loader (docs/errors.md, "glTF input") ---
        // 20,000 nested arrays in a node's extras (41 KB) overflowed the JSON parser's stack (SIGSEGV).
        {"gltf_json_nested_too_deep",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, w.write("deep.gltf", seamless::testing::triangle_gltf_with_extras(
                                                                                 seamless::testing::nested_arrays(20000)))};
         },
         1, "deep.gltf", {"its glTF JSON nests arrays and objects more than 64 levels deep"}},
        {"glb_json_nested_too_deep",
         [](const Workspace& w) {
             return gltf_case(w, "deep.glb", seamless::testing::triangle_glb_with_extras(seamless::testing::nested_arrays(20000)));
         },
         1, "deep.glb", {"its glTF JSON nests arrays and objects more than 64 levels deep"}},
        // 4,194,305 numbers in extras (8 MB): the JSON parsers would hold them all.
        {"gltf_json_values_above_the_limit",
         [](const Workspace& w) {
             std::string zeros = "[0";
             for (int k = 0; k < 4194304; ++k) zeros += ",0";
             return std::vector<std::string>{kCrossPng, w.write("many.gltf", seamless::testing::triangle_gltf_with_extras(zeros + "]"))};
         },
         1, "many.gltf", {"its glTF JSON holds more than 4194304 values"}, 150 * 1024},
        // 1,048,576 empty nodes (3 MB) beside the triangle's: tinygltf makes a 456-byte struct of each (0.7 GB).
        {"gltf_objects_above_the_limit",
         [](const Workspace& w) {
             seamless::testing::GltfBuilder b = gltf_triangle([](nlohmann::json& doc) {
                 for (int k = 0; k < 1048576; ++k) doc["nodes"].push_back(nlohmann::json::object());
             });
             return gltf_case(w, "nodes.glb", b.glb());
         },
         1, "nodes.glb", {"its glTF JSON has 1048583 scenes, nodes, meshes, primitives, accessors, buffer views and buffers",
                          "more than the 1048576 seamless-bake reads"}, 300 * 1024},
        // 1,244 bytes whose meshopt view declares 100,663,296 x 20 bytes: the 2 GB output was allocated first.
        {"gltf_meshopt_view_larger_than_its_stream",
         [](const Workspace& w) {
             std::vector<uint8_t> stream(600, 0);
             stream[0] = 0xA0;
             return gltf_case(w, "meshopt.glb", seamless::testing::meshopt_views_glb({{100663296, 20, stream}}));
         },
         1, "meshopt.glb", {"its 600 compressed bytes cannot hold 100663296 elements of 20 bytes",
                            "a meshoptimizer stream of them has at least 31457313"}, 150 * 1024},
        // Two valid views of zeros (19 MB each) that decode to 1.2 GB each.
        {"gltf_meshopt_views_above_the_data_limit",
         [](const Workspace& w) {
             const std::vector<uint8_t> zeros = seamless::testing::meshopt_zero_stream(60000000, 20);
             return gltf_case(w, "zeros.glb", seamless::testing::meshopt_views_glb({{60000000, 20, zeros}, {60000000, 20, zeros}}));
         },
         1, "zeros.glb", {"decoded EXT_meshopt_compression views (2400000000 bytes)",
                          "more than the 2147483648 bytes (2 GiB) of glTF data seamless-bake reads"}, 150 * 1024},
        // Three buffers of 1 GiB sparse files beside the triangle's 36 bytes: 3.2 GB read before.
        {"gltf_external_buffers_above_the_data_limit",
         [](const Workspace& w) { return gltf_with_sparse_buffers(w, 1u << 30, {1u << 30, 1u << 30, 1u << 30}); }, 1,
         "triangle.gltf", {"its external buffers (3221225508 bytes)", "more than the 2147483648 bytes (2 GiB) of glTF data"},
         150 * 1024},
        // A buffer that says 36 bytes, its file 1 GiB: sized before it is read, not read.
        {"gltf_external_buffer_larger_than_its_byte_length",
         [](const Workspace& w) { return gltf_with_sparse_buffers(w, 36, {1u << 30}); }, 1, "triangle.gltf",
         {"buffers[1] (", "big0.bin) has 1073741824 bytes; its byteLength says 36"}, 150 * 1024},
        // Integers tinygltf keeps in an int: 2^32 read as 0, 2^40 as 0, a negative index as "none".
        {"gltf_meshopt_byte_offset_above_32_bits",
         [](const Workspace& w) {
             return gltf_case(w, "offset.glb",
                              seamless::testing::edit_glb_json(
                                  seamless::testing::meshopt_glb(kTetrahedron, kTetrahedronTriangles), [](nlohmann::json& doc) {
                                      nlohmann::json& meshopt = doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"];
                                      meshopt["byteOffset"] = meshopt["byteOffset"].get<uint64_t>() + (uint64_t{1} << 32);
                                  }));
         },
         1, "offset.glb",
         {"bufferViews[0].extensions.EXT_meshopt_compression.byteOffset is 4294967296; it must be an integer from 0 to 2147483647"}},
        {"gltf_sparse_count_above_32_bits",
         [](const Workspace& w) {
             return gltf_case(w, "sparse.glb", gltf_triangle([](nlohmann::json& doc) {
                                                   doc["accessors"][0]["sparse"] = {
                                                       {"count", uint64_t{1} << 40},
                                                       {"indices", {{"bufferView", 0}, {"componentType", 5121}}},
                                                       {"values", {{"bufferView", 0}}}};
                                               }).glb());
         },
         1, "sparse.glb", {"accessors[0].sparse.count is 1099511627776; it must be an integer from 0 to 2147483647"}},
        {"gltf_negative_index",
         [](const Workspace& w) {
             return gltf_case(w, "negative.glb",
                              gltf_triangle([](nlohmann::json& doc) { doc["meshes"][0]["primitives"][0]["indices"] = -7; }).glb());
         },
         1, "negative.glb", {"meshes[0].primitives[0].indices is -7; it must be an integer from 0 to 2147483647"}},
        {"glb_bin_chunk_past_the_glb",  // tinygltf bounds it without its 8-byte header: read past the file
         [](const Workspace& w) {
             std::vector<uint8_t> glb = gltf_triangle().glb();
             const size_t bin = 20 + (glb[12] | glb[13] << 8 | glb[14] << 16 | size_t(glb[15]) << 24);
             glb[bin] += 8;  // the BIN chunk's length, 8 bytes more than the file holds after its header
             return gltf_case(w, "bin.glb", glb);
         },
         1, "bin.glb", {"its second chunk of", "bytes runs past the"}},
        {"glb_bin_chunk_header_cut",
         [](const Workspace& w) {
             std::vector<uint8_t> glb = gltf_triangle().glb();
             const size_t bin = 20 + (glb[12] | glb[13] << 8 | glb[14] << 16 | size_t(glb[15]) << 24);
             glb.resize(bin + 4);
             glb[8] = static_cast<uint8_t>(glb.size()), glb[9] = static_cast<uint8_t>(glb.size() >> 8);
             glb[10] = glb[11] = 0;
             return gltf_case(w, "cut.glb", glb);
         },
         1, "cut.glb", {"4 bytes are left, too few for a chunk's 8-byte header"}},
        {"glb_header_version_1",
         [](const Workspace& w) {
             std::vector<uint8_t> glb = gltf_triangle().glb();
             glb[4] = 1;
             return gltf_case(w, "v1.glb", glb);
         },
         1, "v1.glb", {"its GLB header says version 1; seamless-bake reads glTF 2.0 binaries (GLB version 2)"}},
        // A FIFO with no writer: refused, not waited on.
        {"gltf_mesh_is_a_fifo",
         [](const Workspace& w) {
             mkfifo(w.path("pipe.gltf").c_str(), 0600);
             return std::vector<std::string>{kCrossPng, w.path("pipe.gltf")};
         },
         1, "pipe.gltf", {"cannot read the mesh file: it is not a regular file"}},
        // --- the image ---
        {"image_is_a_directory", [](const Workspace& w) { fs::create_directory(w.path("dir.png")); return std::vector<std::string>{w.path("dir.png"), kCrossObj}; }, 1,
         "dir.png", {"is a directory, not an image file"}},
        {"mesh_is_a_directory", [](const Workspace& w) { fs::create_directory(w.path("dir.obj")); return std::vector<std::string>{kCrossPng, w.path("dir.obj")}; }, 1,
         "dir.obj", {"is a directory, not a mesh file"}},
        {"corners_is_a_directory", [](const Workspace& w) { fs::create_directory(w.path("dir.json")); return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.path("dir.json")}; }, 1,
         "dir.json", {"is a directory, not a corners file"}},
        // 2 x 2 pixels: too small for the sub-pixel window, refined with a smaller one (no OpenCV assertion)
        {"image_two_pixels_wide", [](const Workspace& w) {
             cv::Mat tiny(2, 2, CV_8UC1, cv::Scalar(0));
             tiny.at<uint8_t>(0, 0) = 255;
             cv::imwrite(w.path("tiny.png"), tiny);
             return std::vector<std::string>{w.path("tiny.png"), kCrossObj, "--detector", "shi-tomasi"};
         }, 1, "tiny.png", {"corner(s); at least 2 distinct corners are needed"}},
        {"image_missing", [](const Workspace& w) { return std::vector<std::string>{w.path("missing.png"), kCrossObj}; }, 1,
         "missing.png", {"cannot open the image file"}},
        {"image_empty", [](const Workspace& w) { return std::vector<std::string>{w.write("empty.png", ""), kCrossObj}; }, 1,
         "empty.png", {"the image file is empty"}},
        {"image_unknown_format",
         [](const Workspace& w) { return std::vector<std::string>{w.write("text.png", "this is text, not a PNG"), kCrossObj}; },
         1, "text.png", {"not an image the baker reads", "PNG, JPEG, BMP, WebP or PNM"}},
        {"image_tiff",
         [](const Workspace& w) { return std::vector<std::string>{w.write("scan.tif", std::string("II*\0\x08\0\0\0", 8)), kCrossObj}; },
         1, "scan.tif", {"TIFF is not accepted", "convert it to PNG"}},
        {"image_gif",
         [](const Workspace& w) { return std::vector<std::string>{w.write("icon.gif", std::string("GIF89a\x10\0\x10\0\0\0\0;", 14)), kCrossObj}; },
         1, "icon.gif", {"GIF is not read", "convert it to PNG"}},
        {"image_svg",
         [](const Workspace& w) {
             return std::vector<std::string>{
                 w.write("icon.svg", "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"8\" height=\"8\"/>\n"), kCrossObj};
         },
         1, "icon.svg", {"this is an SVG, a vector drawing: render it to a PNG first"}},
        // A WebP header libwebp does not take, with DICOM's signature at byte 128: OpenCV would hand it to GDCM.
        {"image_webp_with_dicom_signature",
         [](const Workspace& w) {
             std::string bytes = std::string("RIFF\xb2\0\0\0WEBPVP8L\xa5\0\0\0\x2f\x03\0\x01\x10", 25);
             bytes.resize(128, '\0');
             return std::vector<std::string>{w.write("dicom.webp", bytes + "DICM\x01\x02"), kCrossObj};
         },
         1, "dicom.webp", {"the file carries a DICOM signature (\"DICM\" at byte 128)", "re-save it as a PNG"}},
        {"image_png_without_ihdr",
         [](const Workspace& w) {
             return std::vector<std::string>{w.write("cut.png", std::string("\x89PNG\r\n\x1a\n", 8) + be32(4) + "gAMA"), kCrossObj};
         },
         1, "cut.png", {"PNG header: no IHDR chunk"}},
        {"image_png_zero_width",
         [](const Workspace& w) { return std::vector<std::string>{w.write("zero.png", png_header_only(0, 64)), kCrossObj}; }, 1,
         "zero.png", {"PNG header: the image is 0x64 pixels"}},
        {"image_jpeg_without_frame_header",
         [](const Workspace& w) { return std::vector<std::string>{w.write("nosof.jpg", "\xFF\xD8\xFF\xD9"), kCrossObj}; }, 1,
         "nosof.jpg", {"JPEG header: no frame header (SOF)"}},
        // 20,000 x 20,000 pixels in a few bytes: refused from the header, so the bake stays small.
        {"image_pixels_above_the_limit",
         [](const Workspace& w) { return std::vector<std::string>{w.write("huge.png", png_header_only(20000, 20000)), kCrossObj}; },
         1, "huge.png", {"20000x20000 = 400000000 pixels", "above the limit of 67108864", "--max-image-pixels"}, 150 * 1024},
        {"image_pixels_above_a_lowered_limit",
         [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--max-image-pixels", "65535"}; }, 1,
         "cross.png", {"256x256 = 65536 pixels", "above the limit of 65535"}},
        {"image_file_above_the_limit",
         [](const Workspace& w) {
             return std::vector<std::string>{w.write("big.png", png_header_only(1, 1) + std::string(17 << 20, '\0')), kCrossObj,
                                             "--max-image-pixels", "1"};
         },
         1, "big.png", {"above the 16777224 read for --max-image-pixels 1"}},
        {"image_data_missing",
         [](const Workspace& w) { return std::vector<std::string>{w.write("nodata.png", png_header_only(64, 64)), kCrossObj}; },
         1, "nodata.png", {"PNG: the file ends after 33 bytes, before its IEND chunk: truncated?"}},
        // A PNG cut short, or with a damaged critical chunk, is refused by the chunk walk before libpng prints
        // its own "libpng error: ..." line.
        {"image_png_truncated",
         [](const Workspace& w) {
             return std::vector<std::string>{w.write("cut.png", read_file(kCrossPng).substr(0, 1000)), kCrossObj};
         },
         1, "cut.png", {"PNG: the file ends inside chunk", "(IDAT)", "truncated?"}},
        {"image_png_damaged",
         [](const Workspace& w) {
             std::string png = read_file(kCrossPng);
             png[png.find("IDAT") + 40] ^= 0x5A;
             return std::vector<std::string>{w.write("damaged.png", png), kCrossObj};
         },
         1, "damaged.png", {"(IDAT)", "fails its CRC check: the file is damaged"}},
        // The decoder's own lines (libpng prints "libpng error: Not enough image data" itself: the header says
        // twice the rows the data holds) go into the one line, not before it.
        {"image_png_short_of_image_data",
         [](const Workspace& w) { return std::vector<std::string>{w.write("short.png", with_png_height(read_file(kCrossPng), 512)), kCrossObj}; },
         1, "short.png",
         {"not an image OpenCV can decode (the header says PNG, 256x512; the decoder said: libpng error: Not enough image data)"}},
        // OpenCV's own readers print their errors too ("imdecode_(''): can't read ..."): a BMP whose pixels
        // are cut short, a WebP shorter than its header needs.
        {"image_bmp_cut_short",
         [](const Workspace& w) {
             const std::string info = le32(40) + le32(64) + le32(64) + std::string("\x01\x00\x18\x00", 4) + std::string(24, '\0');
             return std::vector<std::string>{w.write("cut.bmp", "BM" + le32(54 + 64 * 64 * 3) + le32(0) + le32(54) + info + std::string(100, '\0')),
                                             kCrossObj};
         },
         1, "cut.bmp", {"not an image OpenCV can decode (the header says BMP, 64x64; the decoder said: imdecode_(''): can't read data"}},
        {"image_webp_cut_short",
         [](const Workspace& w) {
             return std::vector<std::string>{
                 w.write("cut.webp", "RIFF" + le32(100) + "WEBPVP8L" + le32(10) + "\x2f" + le32(63 | 63 << 14) + std::string(5, '\0')), kCrossObj};
         },
         1, "cut.webp", {"not an image OpenCV can decode (the header says WebP, 64x64; the decoder said: imdecode_(''): can't read header"}},
        // Within --max-image-pixels, beyond what the decoders take: named from the header.
        {"image_png_taller_than_libpng_reads",
         [](const Workspace& w) { return std::vector<std::string>{w.write("tall.png", png_header_only(1, 67108864)), kCrossObj}; },
         1, "tall.png", {"PNG header: the image is 1x67108864 pixels; libpng decodes at most 1000000 columns and 1000000 rows"}},
        {"image_jpeg_wider_than_libjpeg_reads",
         [](const Workspace& w) { return std::vector<std::string>{w.write("wide.jpg", jpeg_frame_only(65535, 1)), kCrossObj}; },
         1, "wide.jpg", {"JPEG header: the image is 65535x1 pixels; libjpeg decodes at most 65500 a side"}},
        {"image_embedded_not_png_or_jpeg",
         [](const Workspace& w) {
             const cv::Mat cross = cv::imread(kCrossPng, cv::IMREAD_COLOR);
             cv::imwrite(w.path("cross.bmp"), cross);
             return std::vector<std::string>{w.path("cross.bmp"), kCrossObj, "--embed-image"};
         },
         1, "cross.bmp", {"--embed-image stores PNG or JPEG images only", "this one is BMP"}},
        {"image_without_corners",
         [](const Workspace& w) {
             cv::imwrite(w.path("flat.png"), cv::Mat(64, 64, CV_8UC3, cv::Scalar(90, 90, 90)));
             return std::vector<std::string>{w.path("flat.png"), kCrossObj};
         },
         1, "flat.png", {"found 0 corner(s)", "at least 2 distinct corners"}},
        // 8000 x 8000 zeros (a 60 KB PNG) took 15 s of CPU and 1.7 GB to find no corner: one flat colour is
        // told as such, right after decoding.
        {"image_one_flat_colour",
         [](const Workspace& w) {
             cv::imwrite(w.path("flat.png"), cv::Mat(2000, 3000, CV_8UC4, cv::Scalar(0, 0, 0, 0)));
             return std::vector<std::string>{w.path("flat.png"), kCrossObj};
         },
         1, "flat.png", {"found 0 corner(s)", "the image is one flat colour, every pixel (0, 0, 0, 0)", "give --corners FILE.json"}},
        // --- the corners file ---
        {"corners_missing", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.path("none.json")}; },
         1, "none.json", {"cannot open the corners file"}},
        {"corners_not_json",
         [](const Workspace& w) { return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{[")}; }, 1,
         "c.json", {"not valid JSON"}},
        {"corners_no_list",
         [](const Workspace& w) { return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"points\": []}")}; },
         1, "c.json", {"expected {\"corners\": [[x, y], ...]}"}},
        {"corners_entry_not_a_pair",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"corners\": [[1, 2], [3]]}")};
         },
         1, "c.json", {"corner 1 is not a pair of numbers"}},
        {"corners_outside_the_image",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"corners\": [[1, 2], [300, 4]]}")};
         },
         1, "c.json", {"corner 1 lies outside the 256x256 image"}},
        {"corners_fewer_than_two",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"corners\": [[5, 5]]}")};
         },
         1, "c.json", {"found 1 corner(s); at least 2"}},
        {"corners_all_coincide",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"corners\": [[5, 5], [5, 5]]}")};
         },
         1, "c.json", {"degenerate problem", "fewer than 2 distinct corners"}},
        {"corners_more_than_the_format_holds",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", corners_json(65537))};
         },
         1, "c.json", {"65537 corners, more than the 65536 a .seam file holds"}},
        // 2,000 corners: a 31 MiB corner-distance table twice, above a 16 MiB limit: refused before it is made.
        // One thread, so that the fan buffers in the message (one set a thread) do not follow the machine.
        {"corners_tables_above_the_limit",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", corners_json(2000)),
                                             "--max-table-memory", "16", "--threads", "1"};
         },
         1, "c.json",
         {"2000 corners for 24 vertices", "the 2000 x 2000 corner-distance table x2 (61.1 MiB)", "the gain tables (303.1 KiB)",
          "(x2: --up auto tries two view axes at a time)", "need 67.1 MiB", "above the limit of 16.0 MiB", "--max-table-memory",
          "fewer corners (--max-corners) lowers the largest part"},
         100 * 1024},
        // Small parts in KiB, not rounded up to a MiB each; the advice follows the largest part.
        {"coverage_grid_above_the_limit",
         [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--max-table-memory", "1", "--threads", "1"}; },
         1, "cross.png",
         {"the 12 x 12 corner-distance table x2 (2.3 KiB)", "the gain tables (29.0 KiB)", "the coverage grid (5.8 MiB)",
          "need 5.8 MiB", "above the limit of 1.0 MiB", "a smaller --coverage-size lowers the largest part"}},
        // --- the command line ---
        {"usage_max_image_pixels_zero", [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--max-image-pixels", "0"}; },
         2, "", {"--max-image-pixels"}},
        {"usage_max_table_memory_zero", [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--max-table-memory", "0"}; },
         2, "", {"--max-table-memory"}},
        {"usage_unknown_option", [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--no-such-option"}; }, 2, "",
         {"no-such-option"}},
        {"usage_missing_mesh", [](const Workspace&) { return std::vector<std::string>{kCrossPng}; }, 2, "", {"mesh"}},
        // --- the outputs ---
        {"output_folder_missing", [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj}; }, 3,
         "no/such/dir/out.seam", {"cannot create a file next to it"}, 0, "no/such/dir/out.seam"},
    };
    return cases;
}

// gtest prints the case by its name.
void PrintTo(const BadInput& c, std::ostream* out) { *out << c.name; }

class BakeBadInput : public ::testing::TestWithParam<BadInput> {
protected:
    void SetUp() override {
        work_.dir = seamless::testing::fresh_test_dir("bad_input_" + GetParam().name);
    }
    void TearDown() override { fs::remove_all(work_.dir); }
    Workspace work_;
};

TEST_P(BakeBadInput, ExitCodeMessageAndNoOutput) {
    const BadInput& c = GetParam();
    const std::vector<std::string> inputs = c.arguments(work_);
    const std::string out = work_.path(c.output), report = work_.path("out.json");
    const bool folder_exists = fs::is_directory(fs::path(out).parent_path());
    for (bool existing : {false, true}) {
        if (existing && !folder_exists) continue;
        fs::remove(out);
        if (existing) work_.write("out.seam", "keep me");
        std::vector<std::string> args = inputs;
        for (const char* a : {"-o", out.c_str(), "--report", report.c_str(), "-q"}) args.push_back(a);
        const auto run = seamless::testing::run_child(SEAMLESS_BAKE_EXE, args, work_.path("stderr.txt"));
        EXPECT_EQ(run.exit_code, c.exit_code) << run.err;
        EXPECT_EQ(run.err.rfind("seamless-bake: ", 0), 0u) << "the baker speaks first (no decoder's line): " << run.err;
        EXPECT_NE(run.err.find(c.file), std::string::npos) << "the message names the file: " << run.err;
        for (const std::string& m : c.messages) EXPECT_NE(run.err.find(m), std::string::npos) << m << "\n" << run.err;
        if (c.max_peak_rss_kib > 0 && !seamless::testing::kUnderAddressSanitizer) {
            EXPECT_LT(run.peak_rss_kib, c.max_peak_rss_kib) << "peak memory, KiB";
        }
        EXPECT_FALSE(fs::exists(report));
        if (existing) {
            std::ifstream in(out);
            EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me");
        } else {
            EXPECT_FALSE(fs::exists(out));
        }
        for (const auto& entry : fs::directory_iterator(work_.dir))
            EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
    }
}

INSTANTIATE_TEST_SUITE_P(Bake, BakeBadInput, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

}  // namespace
