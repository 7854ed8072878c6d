// seamless-make-hostile-set DIR: writes the hostile glTF files of scripts/hostile-sweep, made with the
// test suites' own generators (gltf_builder.h, gltf_compressed.h, gltf_hostile.h, the glTF fuzz seeds of
// tests/fuzz/gltf_seeds.h): DIR/gltf/CASE/FILE for the glTF structure (the fuzz seeds, JSON nested too
// deep or holding too many values or objects, integers tinygltf would truncate, broken GLB containers,
// accessors past their views or counts), DIR/compressed/CASE/FILE for EXT_meshopt_compression and
// KHR_draco_mesh_compression payloads that declare more than they hold (and Draco streams with their
// header's varints raised). One folder a case, so that a case's reads can be checked against its folder.
// Exit codes: 0 written, 1 a file could not be written, 2 bad usage.
#include "gltf_builder.h"
#include "gltf_compressed.h"
#include "gltf_hostile.h"
#include "gltf_seeds.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using seamless::testing::GltfBuilder;

fs::path g_root;
size_t g_written = 0;

void write_case(const std::string& kind, const std::string& name, const std::string& file, const void* data, size_t size) {
    const fs::path folder = g_root / kind / name;
    fs::create_directories(folder);
    std::ofstream out(folder / file, std::ios::binary);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) throw std::runtime_error((folder / file).string() + ": cannot write");
    ++g_written;
}
void write_case(const std::string& kind, const std::string& name, const std::string& file, const std::vector<uint8_t>& bytes) {
    write_case(kind, name, file, bytes.data(), bytes.size());
}
void write_case(const std::string& kind, const std::string& name, const std::string& file, const std::string& text) {
    write_case(kind, name, file, text.data(), text.size());
}

GltfBuilder triangle() {
    GltfBuilder b;
    b.scene({b.node(b.mesh(b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0}), -1))});
    return b;
}

const std::vector<float> kTetrahedron = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::vector<uint32_t> kTetrahedronTriangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};

void put_u32(std::vector<uint8_t>* bytes, size_t at, uint32_t v) {
    for (int k = 0; k < 4; ++k) (*bytes)[at + static_cast<size_t>(k)] = static_cast<uint8_t>(v >> (8 * k));
}

// The glTF structure: the fuzz seeds and the hostile shapes of docs/errors.md G1-G16.
void gltf_structure() {
    for (const auto& [name, bytes] : seamless::testing::gltf_seeds()) {
        const std::string stem = fs::path(name).stem().string() + "_" + fs::path(name).extension().string().substr(1);
        write_case("gltf", "seed_" + stem, name, bytes);
    }
    using seamless::testing::nested_arrays;
    write_case("gltf", "nested_64", "m.gltf", seamless::testing::triangle_gltf_with_extras(nested_arrays(61)));
    write_case("gltf", "nested_65", "m.gltf", seamless::testing::triangle_gltf_with_extras(nested_arrays(62)));
    write_case("gltf", "nested_1000000_glb", "m.glb", seamless::testing::triangle_glb_with_extras(nested_arrays(1000000)));
    write_case("gltf", "nested_objects_50000", "m.gltf", [] {
        std::string s;
        for (int k = 0; k < 50000; ++k) s += "{\"a\":";
        s += "0";
        for (int k = 0; k < 50000; ++k) s += "}";
        return seamless::testing::triangle_gltf_with_extras(s);
    }());
    write_case("gltf", "unclosed_arrays", "m.gltf", std::string(100000, '['));
    {
        std::string zeros = "[0";
        for (int k = 0; k < 4194304; ++k) zeros += ",0";
        write_case("gltf", "values_above_the_limit", "m.gltf", seamless::testing::triangle_gltf_with_extras(zeros + "]"));
    }
    {
        GltfBuilder b = triangle();
        for (int k = 0; k < 1048576; ++k) b.doc["nodes"].push_back(nlohmann::json::object());
        write_case("gltf", "objects_above_the_limit", "m.glb", b.glb());
    }
    {
        GltfBuilder b = triangle();
        for (int k = 0; k < 1000000; ++k) b.doc["nodes"].push_back(nlohmann::json::object());
        write_case("gltf", "objects_below_the_limit", "m.glb", b.glb());
    }
    {
        GltfBuilder b = triangle();
        for (int k = 0; k < 200000; ++k)
            b.doc["nodes"].push_back({{"name", "node_" + std::to_string(k)},
                                      {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}});
        write_case("gltf", "named_nodes_200000", "m.gltf", b.gltf_json());
    }
    const auto edited = [](const std::function<void(nlohmann::json&)>& edit) {
        GltfBuilder b = triangle();
        edit(b.doc);
        return b.glb();
    };
    write_case("gltf", "sparse_count_2_40", "m.glb", edited([](nlohmann::json& d) {
                   d["accessors"][0]["sparse"] = {{"count", uint64_t{1} << 40},
                                                  {"indices", {{"bufferView", 0}, {"componentType", 5121}}},
                                                  {"values", {{"bufferView", 0}}}};
               }));
    write_case("gltf", "sparse_count_2_31_minus_1", "m.glb", edited([](nlohmann::json& d) {
                   d["accessors"][0]["sparse"] = {{"count", 2147483647},
                                                  {"indices", {{"bufferView", 0}, {"componentType", 5125}}},
                                                  {"values", {{"bufferView", 0}}}};
               }));
    write_case("gltf", "negative_indices", "m.glb", edited([](nlohmann::json& d) { d["meshes"][0]["primitives"][0]["indices"] = -7; }));
    write_case("gltf", "accessor_count_1e9", "m.glb", edited([](nlohmann::json& d) { d["accessors"][0]["count"] = 1000000000; }));
    write_case("gltf", "accessor_count_2_24_no_view", "m.glb", edited([](nlohmann::json& d) {
                   d["accessors"][0].erase("bufferView");
                   d["accessors"][0]["count"] = 16777215;
               }));
    write_case("gltf", "accessor_offset_past_view", "m.glb", edited([](nlohmann::json& d) { d["accessors"][0]["byteOffset"] = 2147483644; }));
    write_case("gltf", "view_length_past_buffer", "m.glb", edited([](nlohmann::json& d) { d["bufferViews"][0]["byteLength"] = 2147483647; }));
    write_case("gltf", "view_stride_huge", "m.glb", edited([](nlohmann::json& d) { d["bufferViews"][0]["byteStride"] = 2147483647; }));
    write_case("gltf", "buffer_length_huge", "m.glb", edited([](nlohmann::json& d) { d["buffers"][0]["byteLength"] = 2147483647; }));
    write_case("gltf", "node_cycle", "m.glb", edited([](nlohmann::json& d) { d["nodes"][0]["children"] = {0}; }));
    write_case("gltf", "node_missing_mesh", "m.glb", edited([](nlohmann::json& d) { d["nodes"][0]["mesh"] = 99; }));
    write_case("gltf", "scene_node_missing", "m.glb", edited([](nlohmann::json& d) { d["scenes"][0]["nodes"] = {2147483647}; }));
    write_case("gltf", "triangles_not_multiple_of_3", "m.glb", edited([](nlohmann::json& d) { d["accessors"][0]["count"] = 2; }));
    write_case("gltf", "float_not_integer", "m.glb", edited([](nlohmann::json& d) { d["accessors"][0]["count"] = 3.5; }));
    write_case("gltf", "wrong_types", "m.glb", edited([](nlohmann::json& d) {
                   d["accessors"][0]["componentType"] = "float";
                   d["meshes"][0]["primitives"] = nlohmann::json::object();
               }));
    write_case("gltf", "version_1", "m.glb", edited([](nlohmann::json& d) { d["asset"]["version"] = "1.0"; }));
    write_case("gltf", "required_unknown_extension", "m.glb", edited([](nlohmann::json& d) {
                   d["extensionsUsed"] = d["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
               }));
    write_case("gltf", "image_data_uri_huge_header", "m.gltf", [&] {
        GltfBuilder b = triangle();
        // a PNG header of 100000 x 100000 as an embedded image: images are not part of the geometry
        b.doc["images"] = {{{"uri", "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgABhqAAAYagCAYAAAAfFcSJAAAADUlEQVR4nGNgYGD4DwABBAEAfbLI3wAAAABJRU5ErkJggg=="}}};
        return b.gltf_json();
    }());
    const std::vector<uint8_t> glb = triangle().glb();
    for (size_t cut : {size_t{4}, size_t{11}, size_t{12}, size_t{19}, size_t{20}, glb.size() / 2, glb.size() - 1}) {
        std::vector<uint8_t> bytes(glb.begin(), glb.begin() + static_cast<std::ptrdiff_t>(cut));
        write_case("gltf", "glb_cut_at_" + std::to_string(cut), "m.glb", bytes);
    }
    {
        std::vector<uint8_t> bytes = glb;
        put_u32(&bytes, 8, 0xFFFFFFFFu);
        write_case("gltf", "glb_length_huge", "m.glb", bytes);
        bytes = glb;
        put_u32(&bytes, 12, 0xFFFFFFF0u);
        write_case("gltf", "glb_json_chunk_huge", "m.glb", bytes);
        bytes = glb;
        const uint32_t json_length = static_cast<uint32_t>(bytes[12] | bytes[13] << 8 | bytes[14] << 16 | uint32_t(bytes[15]) << 24);
        if (20 + json_length + 8 <= bytes.size()) put_u32(&bytes, 20 + json_length, 0xFFFFFFF0u);  // the BIN chunk's length
        write_case("gltf", "glb_bin_chunk_huge", "m.glb", bytes);
        bytes = glb;
        bytes[4] = 1;
        write_case("gltf", "glb_version_1", "m.glb", bytes);
    }
    write_case("gltf", "empty_file", "m.gltf", std::string());
    write_case("gltf", "not_json", "m.gltf", std::string("this is not json\n"));
    write_case("gltf", "json_array", "m.gltf", std::string("[1, 2, 3]"));
    write_case("gltf", "nul_in_string", "m.gltf", std::string("{\"asset\": {\"version\": \"2.0\u0000\"}}", 31));
}

// EXT_meshopt_compression and KHR_draco_mesh_compression payloads declaring more than they hold.
void compressed_payloads() {
    using seamless::testing::MeshoptView;
    std::vector<uint8_t> stream(600, 0);
    stream[0] = 0xA0;
    write_case("compressed", "meshopt_view_larger_than_its_stream", "m.glb",
               seamless::testing::meshopt_views_glb({{100663296, 20, stream}}));
    const std::vector<uint8_t> zeros = seamless::testing::meshopt_zero_stream(60000000, 20);
    write_case("compressed", "meshopt_views_above_the_data_limit", "m.glb",
               seamless::testing::meshopt_views_glb({{60000000, 20, zeros}, {60000000, 20, zeros}}));
    write_case("compressed", "meshopt_zero_view_of_200_mb", "m.glb",
               seamless::testing::meshopt_views_glb({{10000000, 20, seamless::testing::meshopt_zero_stream(10000000, 20)}}));
    write_case("compressed", "meshopt_count_2_31_minus_1", "m.glb",
               seamless::testing::meshopt_views_glb({{2147483647, 4, stream}}));
    const std::vector<uint8_t> meshopt = seamless::testing::meshopt_glb(kTetrahedron, kTetrahedronTriangles);
    write_case("compressed", "meshopt_valid", "m.glb", meshopt);
    write_case("compressed", "meshopt_truncated", "m.glb",
               seamless::testing::meshopt_glb(kTetrahedron, kTetrahedronTriangles, seamless::testing::Damage::TruncatedStream));
    write_case("compressed", "meshopt_byte_offset_2_32", "m.glb", seamless::testing::edit_glb_json(meshopt, [](nlohmann::json& d) {
                   nlohmann::json& m = d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"];
                   m["byteOffset"] = m["byteOffset"].get<uint64_t>() + (uint64_t{1} << 32);
               }));
    write_case("compressed", "meshopt_count_raised", "m.glb", seamless::testing::edit_glb_json(meshopt, [](nlohmann::json& d) {
                   for (auto& view : d["bufferViews"])
                       if (view.contains("extensions")) view["extensions"]["EXT_meshopt_compression"]["count"] = 100000000;
               }));
    write_case("compressed", "meshopt_unknown_mode", "m.glb", seamless::testing::edit_glb_json(meshopt, [](nlohmann::json& d) {
                   for (auto& view : d["bufferViews"])
                       if (view.contains("extensions")) view["extensions"]["EXT_meshopt_compression"]["mode"] = "BOGUS";
               }));

    const std::vector<uint8_t> draco = seamless::testing::draco_glb(kTetrahedron, kTetrahedronTriangles, 14);
    write_case("compressed", "draco_valid", "m.glb", draco);
    write_case("compressed", "draco_truncated", "m.glb",
               seamless::testing::draco_glb(kTetrahedron, kTetrahedronTriangles, 14, seamless::testing::Damage::TruncatedStream));
    write_case("compressed", "draco_accessor_count_1e9", "m.glb", seamless::testing::edit_glb_json(draco, [](nlohmann::json& d) {
                   d["accessors"][0]["count"] = 1000000000;
               }));
    write_case("compressed", "draco_attribute_id_huge", "m.glb", seamless::testing::edit_glb_json(draco, [](nlohmann::json& d) {
                   d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"] = 2147483647;
               }));
    // The Draco stream's header and the counts after it are varints and small integers: each of its first
    // 48 bytes raised to 0xFF (a varint's continuation, a count near 2^32) and to 0x7F, so that the decoder
    // is handed counts its stream cannot hold.
    const uint32_t json_length = static_cast<uint32_t>(draco[12] | draco[13] << 8 | draco[14] << 16 | uint32_t(draco[15]) << 24);
    const size_t bin = 20 + json_length + 8;  // the BIN chunk's data: the Draco stream is its first view
    for (size_t at = 5; at < 48 && bin + at < draco.size(); ++at)
        for (uint8_t value : {uint8_t{0xFF}, uint8_t{0x7F}}) {
            std::vector<uint8_t> bytes = draco;
            if (bytes[bin + at] == value) continue;
            bytes[bin + at] = value;
            char name[64];
            std::snprintf(name, sizeof name, "draco_byte_%02zu_%02x", at, value);
            write_case("compressed", name, "m.glb", bytes);
        }
    // Four 0xFF bytes at once after the header: a count of more than 2^28.
    for (size_t at = 11; at + 4 < 40 && bin + at + 4 < draco.size(); at += 3) {
        std::vector<uint8_t> bytes = draco;
        for (size_t k = 0; k < 4; ++k) bytes[bin + at + k] = 0xFF;
        bytes[bin + at + 4] = 0x0F;
        write_case("compressed", "draco_varint_2_32_at_" + std::to_string(at), "m.glb", bytes);
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: seamless-make-hostile-set DIR\n");
        return 2;
    }
    g_root = argv[1];
    try {
        gltf_structure();
        compressed_payloads();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "seamless-make-hostile-set: %s\n", e.what());
        return 1;
    }
    std::fprintf(stderr, "%s: %zu files\n", argv[1], g_written);
    return 0;
}
