// gltf_hostile.cpp: see gltf_hostile.h.
#include "gltf_hostile.h"

#include "gltf_builder.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace seamless::testing {

namespace {

constexpr const char* kExtrasMark = "\"@extras@\"";

// A builder of one unindexed triangle whose node's extras are a placeholder string.
GltfBuilder triangle_with_extras_mark() {
    GltfBuilder b;
    b.scene({b.node(b.mesh(b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0}), -1), {{"extras", "@extras@"}})});
    return b;
}

// `json` with the placeholder replaced by `extras`.
std::string with_extras(std::string json, const std::string& extras) {
    const size_t at = json.find(kExtrasMark);
    if (at == std::string::npos) throw std::logic_error("no extras placeholder");
    return json.replace(at, std::strlen(kExtrasMark), extras);
}

uint32_t get_u32(const std::vector<uint8_t>& bytes, size_t at) {
    uint32_t v;
    std::memcpy(&v, &bytes[at], 4);
    return v;
}

void put_u32(std::vector<uint8_t>* out, uint32_t v) {
    for (int k = 0; k < 4; ++k) out->push_back(static_cast<uint8_t>(v >> (8 * k)));
}

// A GLB of the JSON text `json` (padded) and the chunks after the JSON chunk of `glb` (a GLB too).
std::vector<uint8_t> with_json(const std::vector<uint8_t>& glb, std::string json) {
    while (json.size() % 4 != 0) json.push_back(' ');
    const size_t rest = 20 + get_u32(glb, 12);
    std::vector<uint8_t> out = {'g', 'l', 'T', 'F'};
    put_u32(&out, 2);
    put_u32(&out, static_cast<uint32_t>(20 + json.size() + (glb.size() - rest)));
    put_u32(&out, static_cast<uint32_t>(json.size()));
    put_u32(&out, 0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    out.insert(out.end(), glb.begin() + static_cast<std::ptrdiff_t>(rest), glb.end());
    return out;
}

}  // namespace

std::string triangle_gltf_with_extras(const std::string& extras) {
    return with_extras(triangle_with_extras_mark().gltf_json(), extras);
}

std::vector<uint8_t> triangle_glb_with_extras(const std::string& extras) {
    const std::vector<uint8_t> glb = triangle_with_extras_mark().glb();
    const std::string json(glb.begin() + 20, glb.begin() + 20 + get_u32(glb, 12));
    return with_json(glb, with_extras(json, extras));
}

std::string nested_arrays(size_t levels) { return std::string(levels, '[') + std::string(levels, ']'); }

std::vector<uint8_t> meshopt_views_glb(const std::vector<MeshoptView>& views) {
    GltfBuilder b;
    nlohmann::json buffer_views = nlohmann::json::array(), primitives = nlohmann::json::array();
    nlohmann::json buffers = {nullptr};  // buffer 0: the BIN chunk (GltfBuilder::glb)
    for (size_t k = 0; k < views.size(); ++k) {
        const MeshoptView& v = views[k];
        const int plain = b.view(v.stream.data(), v.stream.size());
        const size_t offset = b.doc["bufferViews"][plain]["byteOffset"];
        buffer_views.push_back(
            {{"buffer", k + 1}, {"byteLength", v.count * v.stride}, {"byteStride", v.stride},
             {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", v.stream.size()},
                                                          {"byteStride", v.stride}, {"count", v.count}, {"mode", "ATTRIBUTES"}}}}}});
        buffers.push_back({{"byteLength", v.count * v.stride}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
        b.doc["accessors"].push_back({{"bufferView", k}, {"componentType", kFloat}, {"count", 3}, {"type", "VEC3"}});
        primitives.push_back({{"attributes", {{"POSITION", k}}}});
    }
    b.doc["bufferViews"] = buffer_views;
    b.doc["meshes"] = {{{"primitives", primitives}}};
    b.scene({b.node(0)});
    b.doc["extensionsUsed"] = b.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    b.doc["buffers"] = buffers;
    return b.glb();
}

std::vector<uint8_t> meshopt_zero_stream(size_t count, size_t stride) {
    // meshoptimizer's vertex blocks: 8192 bytes' worth of vertices, in whole groups of 16, at most 256.
    size_t block = (8192 / stride) & ~size_t{15};
    if (block > 256) block = 256;
    auto group_header_bytes = [](size_t vertices) { return ((vertices + 15) / 16 + 3) / 4; };
    size_t headers = 0;
    for (size_t done = 0; done < count; done += block) headers += stride * group_header_bytes(std::min(block, count - done));
    std::vector<uint8_t> stream(1 + headers + std::max<size_t>(32, stride), 0);
    stream[0] = 0xA0;  // the vertex codec, version 0
    return stream;
}

std::vector<uint8_t> edit_glb_json(const std::vector<uint8_t>& glb, const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json doc = nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + get_u32(glb, 12));
    edit(doc);
    return with_json(glb, doc.dump());
}

}  // namespace seamless::testing
