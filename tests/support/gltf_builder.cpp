// gltf_builder.cpp: see gltf_builder.h.
#include "gltf_builder.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace seamless::testing {

namespace {

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = (uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
        out.push_back(kAlphabet[(n >> 18) & 63]);
        out.push_back(kAlphabet[(n >> 12) & 63]);
        out.push_back(i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=');
        out.push_back(i + 2 < bytes.size() ? kAlphabet[n & 63] : '=');
    }
    return out;
}

void put_u32(std::vector<uint8_t>* out, uint32_t v) {
    for (int k = 0; k < 4; ++k) out->push_back(static_cast<uint8_t>(v >> (8 * k)));
}

}  // namespace

GltfBuilder::GltfBuilder() { doc = {{"asset", {{"version", "2.0"}, {"generator", "seamless tests"}}}}; }

int GltfBuilder::view(const void* bytes, size_t size, int byte_stride) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
    if (byte_stride) v["byteStride"] = byte_stride;
    const uint8_t* p = static_cast<const uint8_t*>(bytes);
    bin.insert(bin.end(), p, p + size);
    doc["bufferViews"].push_back(v);
    return static_cast<int>(doc["bufferViews"].size() - 1);
}

int GltfBuilder::add_accessor(int view, int component_type, size_t count, const std::string& type, bool normalized) {
    nlohmann::json a = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view >= 0) a["bufferView"] = view;
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(a);
    return static_cast<int>(doc["accessors"].size() - 1);
}

int GltfBuilder::positions(const std::vector<float>& xyz) {
    const int a = accessor(xyz, kFloat, "VEC3");
    std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
    for (size_t i = 0; i < xyz.size(); ++i) lo[i % 3] = std::min(lo[i % 3], xyz[i]), hi[i % 3] = std::max(hi[i % 3], xyz[i]);
    doc["accessors"][a]["min"] = lo;
    doc["accessors"][a]["max"] = hi;
    return a;
}

int GltfBuilder::indices(const std::vector<uint32_t>& values, int component_type) {
    if (component_type == kUnsignedByte) return accessor(std::vector<uint8_t>(values.begin(), values.end()), kUnsignedByte, "SCALAR");
    if (component_type == kUnsignedShort)
        return accessor(std::vector<uint16_t>(values.begin(), values.end()), kUnsignedShort, "SCALAR");
    return accessor(values, kUnsignedInt, "SCALAR");
}

int GltfBuilder::mesh(int position_accessor, int index_accessor, int mode) {
    nlohmann::json primitive = {{"attributes", {{"POSITION", position_accessor}}}};
    if (index_accessor >= 0) primitive["indices"] = index_accessor;
    if (mode >= 0) primitive["mode"] = mode;
    doc["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
    return static_cast<int>(doc["meshes"].size() - 1);
}

int GltfBuilder::node(int mesh, const nlohmann::json& extra) {
    nlohmann::json n = extra;
    if (mesh >= 0) n["mesh"] = mesh;
    doc["nodes"].push_back(n);
    return static_cast<int>(doc["nodes"].size() - 1);
}

void GltfBuilder::scene(const std::vector<int>& nodes) {
    doc["scenes"].push_back({{"nodes", nodes}});
    doc["scene"] = doc["scenes"].size() - 1;
}

std::vector<uint8_t> GltfBuilder::glb() const {
    nlohmann::json d = doc;
    if (!bin.empty()) d["buffers"][0] = {{"byteLength", bin.size()}};
    std::string json = d.dump();
    while (json.size() % 4 != 0) json.push_back(' ');
    std::vector<uint8_t> body = bin;
    while (body.size() % 4 != 0) body.push_back(0);
    std::vector<uint8_t> out = {'g', 'l', 'T', 'F'};
    put_u32(&out, 2);
    put_u32(&out, static_cast<uint32_t>(12 + 8 + json.size() + (body.empty() ? 0 : 8 + body.size())));
    put_u32(&out, static_cast<uint32_t>(json.size()));
    put_u32(&out, 0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    if (!body.empty()) {
        put_u32(&out, static_cast<uint32_t>(body.size()));
        put_u32(&out, 0x004E4942);
        out.insert(out.end(), body.begin(), body.end());
    }
    return out;
}

std::string GltfBuilder::gltf_json() const {
    nlohmann::json d = doc;
    d["buffers"][0] = {{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}};
    return d.dump(1);
}

void GltfBuilder::write(const std::string& path, GltfStorage storage) const {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + path);
    if (storage == GltfStorage::Glb) {
        const std::vector<uint8_t> bytes = glb();
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        return;
    }
    if (storage == GltfStorage::DataUri) {
        out << gltf_json();
        return;
    }
    nlohmann::json d = doc;
    const std::filesystem::path bin_path = std::filesystem::path(path).replace_extension(".bin");
    d["buffers"][0] = {{"byteLength", bin.size()}, {"uri", bin_path.filename().string()}};
    std::ofstream b(bin_path, std::ios::binary);
    b.write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
    out << d.dump(1);
}

}  // namespace seamless::testing
