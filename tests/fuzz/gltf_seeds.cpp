// gltf_seeds.cpp: see gltf_seeds.h.
#include "gltf_seeds.h"

#include "gltf_builder.h"
#include "gltf_compressed.h"
#include "gltf_hostile.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace seamless::testing {

namespace {

// The plus sign of examples/cross: 12 outline points at z = 0 and z = 0.5, capped; 24 vertices.
void cross_mesh(std::vector<float>* xyz, std::vector<uint32_t>* triangles) {
    const float outline[12][2] = {{-0.5f, 0.5f}, {-1.5f, 0.5f}, {-1.5f, -0.5f}, {-0.5f, -0.5f}, {-0.5f, -1.5f}, {0.5f, -1.5f},
                                  {0.5f, -0.5f}, {1.5f, -0.5f},  {1.5f, 0.5f},   {0.5f, 0.5f},   {0.5f, 1.5f},   {-0.5f, 1.5f}};
    for (float z : {0.0f, 0.5f})
        for (const auto& p : outline) xyz->insert(xyz->end(), {p[0], p[1], z});
    for (uint32_t k = 0; k < 12; ++k) {
        const uint32_t n = (k + 1) % 12;
        triangles->insert(triangles->end(), {k, n, 12 + n, k, 12 + n, 12 + k});
    }
    for (uint32_t cap : {0u, 12u})  // a fan over the centre square's corners is enough for a seed
        for (uint32_t k = 1; k + 1 < 12; ++k) triangles->insert(triangles->end(), {cap, cap + k, cap + k + 1});
}

// The in-memory text of a builder written as a .gltf with a data-URI buffer.
std::vector<uint8_t> gltf_text(const GltfBuilder& b) {
    char dir[] = "/tmp/seamless_gltf_seed_XXXXXX";
    if (!mkdtemp(dir)) return {};
    const std::string file = std::string(dir) + "/seed.gltf";
    b.write(file, GltfStorage::DataUri);
    std::ifstream in(file, std::ios::binary);
    std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    std::filesystem::remove_all(dir);
    return bytes;
}

std::vector<uint32_t> iota(uint32_t n) {
    std::vector<uint32_t> v(n);
    for (uint32_t k = 0; k < n; ++k) v[k] = k;
    return v;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<uint8_t>>> gltf_seeds() {
    std::vector<std::pair<std::string, std::vector<uint8_t>>> seeds;
    std::vector<float> cross;
    std::vector<uint32_t> cross_triangles;
    cross_mesh(&cross, &cross_triangles);
    const std::vector<float> triangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

    {  // one triangle, no indices
        GltfBuilder b;
        b.scene({b.node(b.mesh(b.positions(triangle), -1))});
        seeds.emplace_back("triangle.glb", b.glb());
    }
    {  // the cross split at every corner (as converters write it), UNSIGNED_BYTE indices, data URI
        std::vector<float> split;
        for (uint32_t i : cross_triangles) split.insert(split.end(), {cross[3 * i], cross[3 * i + 1], cross[3 * i + 2]});
        GltfBuilder b;
        // One statement each: the order of a call's arguments is unspecified, and it decides the accessors' order.
        const int indices = b.indices(iota(static_cast<uint32_t>(split.size() / 3)), kUnsignedByte);
        const int positions = b.positions(split);
        b.scene({b.node(b.mesh(positions, indices))});
        seeds.emplace_back("cross_split.gltf", gltf_text(b));
    }
    {  // a strip (UNSIGNED_SHORT) and a fan (UNSIGNED_INT) in one mesh
        std::vector<float> strip, fan = {0, 0, 0};
        for (int i = 0; i < 4; ++i) strip.insert(strip.end(), {float(i), 0, 0, float(i), 1, 0});
        for (int k = 0; k < 6; ++k) fan.insert(fan.end(), {float(k % 3), float(k / 3), 1});
        GltfBuilder b;
        const int s = b.positions(strip), si = b.indices(iota(8), kUnsignedShort);
        const int f = b.positions(fan), fi = b.indices(iota(7), kUnsignedInt);
        b.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", s}}}, {"indices", si}, {"mode", 5}},
                                                   {{"attributes", {{"POSITION", f}}}, {"indices", fi}, {"mode", 6}}}}});
        b.scene({b.node(0)});
        seeds.emplace_back("strip_fan.glb", b.glb());
    }
    {  // two scenes; the default one places the mesh through TRS, a matrix and a child
        GltfBuilder b;
        const int m = b.mesh(b.positions(triangle), -1);
        const int child = b.node(m, {{"rotation", {0, 0, 0.6, 0.8}}, {"scale", {2, 1, 1}}});
        const int parent = b.node(-1, {{"translation", {1, 2, 3}}, {"children", {child}}});
        const int matrix = b.node(m, {{"matrix", {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 5, 0, 0, 1}}});
        b.scene({matrix});
        b.scene({parent, matrix});
        seeds.emplace_back("nodes.gltf", gltf_text(b));
    }
    {  // sparse substitutions, one over a buffer view and one over zeros
        GltfBuilder b;
        const int base = b.positions(triangle);
        const std::vector<uint8_t> where = {1, 2};
        const std::vector<float> values = {5, 5, 5, 0, 3, 0};
        const int w = b.view(where.data(), 2), v = b.view(values.data(), 24);
        b.doc["accessors"][base]["sparse"] = {{"count", 2}, {"indices", {{"bufferView", w}, {"componentType", kUnsignedByte}}},
                                              {"values", {{"bufferView", v}}}};
        b.scene({b.node(b.mesh(base, -1))});
        seeds.emplace_back("sparse.glb", b.glb());
    }
    {  // KHR_mesh_quantization: normalised SHORT positions
        GltfBuilder b;
        const std::vector<int16_t> q = {32767, 0, 0, 0, -32768, 0, 0, 0, 16384};
        const int a = b.accessor(q, kShort, "VEC3", true);
        b.doc["accessors"][a]["min"] = {0, -32768, 0};
        b.doc["accessors"][a]["max"] = {32767, 0, 16384};
        b.doc["extensionsUsed"] = b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
        b.scene({b.node(b.mesh(a, -1))});
        seeds.emplace_back("quantised.glb", b.glb());
    }
    seeds.emplace_back("meshopt.glb", meshopt_glb(cross, cross_triangles));
    seeds.emplace_back("draco.glb", draco_glb(cross, cross_triangles, 14));
    {  // points and lines only
        GltfBuilder b;
        const int p = b.positions(triangle);
        b.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", p}}}, {"mode", 0}},
                                                   {{"attributes", {{"POSITION", p}}}, {"mode", 1}}}}});
        b.scene({b.node(0)});
        seeds.emplace_back("points_lines.glb", b.glb());
    }
    {  // an index outside the vertices
        GltfBuilder b;
        const int indices = b.indices({0, 1, 7}, kUnsignedShort);
        const int positions = b.positions(triangle);
        b.scene({b.node(b.mesh(positions, indices))});
        seeds.emplace_back("bad_index.glb", b.glb());
    }
    {  // a NaN position
        GltfBuilder b;
        b.scene({b.node(b.mesh(b.accessor(std::vector<float>{0, 0, 0, NAN, 0, 0, 0, 1, 0}, kFloat, "VEC3"), -1))});
        seeds.emplace_back("nan.glb", b.glb());
    }
    {  // an unsupported required extension
        GltfBuilder b;
        b.scene({b.node(b.mesh(b.positions(triangle), -1))});
        b.doc["extensionsUsed"] = b.doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
        seeds.emplace_back("required_extension.glb", b.glb());
    }
    {  // no scene: every root node
        GltfBuilder b;
        const int m = b.mesh(b.positions(triangle), -1);
        b.node(m);
        b.node(m, {{"translation", {0, 0, 1}}});
        seeds.emplace_back("no_scene.gltf", gltf_text(b));
    }
    // Regressions of the hostile-file review (issue 28), each refused before tinygltf parses it:
    // 20,000 nested arrays in extras (41 KB; overflowed the JSON parser's stack), as .gltf and .glb ...
    seeds.emplace_back("deep_nesting.gltf", [] {
        const std::string text = triangle_gltf_with_extras(nested_arrays(20000));
        return std::vector<uint8_t>(text.begin(), text.end());
    }());
    seeds.emplace_back("deep_nesting.glb", triangle_glb_with_extras(nested_arrays(20000)));
    {  // ... integers tinygltf would truncate or drop (2^40, -7), a GLB of version 1, a buffer outside the folder
        GltfBuilder b;
        b.scene({b.node(b.mesh(b.positions(triangle), -1))});
        GltfBuilder sparse = b, negative = b, outside = b;
        sparse.doc["accessors"][0]["sparse"] = {{"count", uint64_t{1} << 40},
                                                {"indices", {{"bufferView", 0}, {"componentType", kUnsignedByte}}},
                                                {"values", {{"bufferView", 0}}}};
        seeds.emplace_back("sparse_count_2_40.glb", sparse.glb());
        negative.doc["meshes"][0]["primitives"][0]["indices"] = -7;
        seeds.emplace_back("negative_indices.glb", negative.glb());
        std::vector<uint8_t> v1 = b.glb();
        v1[4] = 1;
        seeds.emplace_back("glb_version_1.glb", v1);
        // The BIN chunk's length 8 bytes more than the GLB holds after its header (tinygltf's bound misses the
        // header: the fuzz finding of errors.md row G3b).
        std::vector<uint8_t> bin_past = b.glb();
        const size_t bin = 20 + (bin_past[12] | bin_past[13] << 8 | bin_past[14] << 16 | size_t(bin_past[15]) << 24);
        bin_past[bin] = static_cast<uint8_t>(bin_past[bin] + 8);
        seeds.emplace_back("glb_bin_chunk_past_the_glb.glb", bin_past);
        outside.doc["buffers"] = {{{"uri", "../secret/cross.bin"}, {"byteLength", outside.bin.size()}}};
        const std::string text = outside.doc.dump();
        seeds.emplace_back("buffer_outside_the_folder.gltf", std::vector<uint8_t>(text.begin(), text.end()));
    }
    return seeds;
}

}  // namespace seamless::testing
