// gltf_buffer.cpp: BufferBuilder and the GLB container (gltf_buffer.h), on Debian's meshoptimizer (0.18).
#include "io/gltf_buffer.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace seamless::bake {

namespace {

void append_u32(std::vector<uint8_t>* out, uint32_t v) {
    const uint8_t* p = reinterpret_cast<const uint8_t*>(&v);
    out->insert(out->end(), p, p + 4);  // GLB is little-endian, as is every platform the baker runs on
}

// `count` elements of `stride` bytes as an EXT_meshopt_compression stream of `mode`.
std::vector<uint8_t> meshopt_stream(const void* data, size_t count, size_t stride, MeshoptMode mode) {
    std::vector<uint8_t> stream;
    if (mode == MeshoptMode::Triangles) {
        // EXT_meshopt_compression's TRIANGLES streams are version 1 (header 0xe1).
        meshopt_encodeIndexVersion(1);
        std::vector<uint32_t> indices(count);
        for (size_t k = 0; k < count; ++k) {
            if (stride == 2) {
                uint16_t narrow;
                std::memcpy(&narrow, static_cast<const uint8_t*>(data) + 2 * k, 2);
                indices[k] = narrow;
            } else {
                std::memcpy(&indices[k], static_cast<const uint8_t*>(data) + 4 * k, 4);
            }
        }
        stream.resize(meshopt_encodeIndexBufferBound(count, count ? *std::max_element(indices.begin(), indices.end()) + 1 : 0));
        stream.resize(meshopt_encodeIndexBuffer(stream.data(), stream.size(), indices.data(), count));
    } else {
        meshopt_encodeVertexVersion(0);  // the only version EXT_meshopt_compression has
        stream.resize(meshopt_encodeVertexBufferBound(count, stride));
        stream.resize(meshopt_encodeVertexBuffer(stream.data(), stream.size(), data, count, stride));
    }
    if (stream.empty()) throw std::logic_error("meshoptimizer could not encode a glTF buffer view");
    return stream;
}

}  // namespace

int BufferBuilder::view(const void* data, size_t size, int target) {
    std::vector<unsigned char>& bytes = model_->buffers[0].data;
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bytes.size();
    v.byteLength = size;
    v.target = target;
    const unsigned char* p = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), p, p + size);
    model_->bufferViews.push_back(v);
    return static_cast<int>(model_->bufferViews.size() - 1);
}

int BufferBuilder::meshopt_view(const void* data, size_t count, size_t stride, MeshoptMode mode, int target,
                                MeshoptFilter filter, int exponential_bits, std::vector<float>* decoded) {
    std::vector<uint8_t> filtered;
    if (filter == MeshoptFilter::Exponential) {
        filtered.resize(count * stride);
        meshopt_encodeFilterExp(filtered.data(), count, stride, exponential_bits, static_cast<const float*>(data));
        data = filtered.data();
        if (decoded) {
            std::vector<uint8_t> copy = filtered;
            meshopt_decodeFilterExp(copy.data(), count, stride);
            decoded->resize(count * stride / 4);
            std::memcpy(decoded->data(), copy.data(), copy.size());
        }
    }
    const std::vector<uint8_t> stream = meshopt_stream(data, count, stride, mode);
    const int index = view(stream.data(), stream.size(), 0);
    tinygltf::BufferView& v = model_->bufferViews[static_cast<size_t>(index)];
    nlohmann::json extension = {{"buffer", 0},
                                {"byteOffset", v.byteOffset},
                                {"byteLength", v.byteLength},
                                {"byteStride", stride},
                                {"count", count},
                                {"mode", mode == MeshoptMode::Triangles ? "TRIANGLES" : "ATTRIBUTES"}};
    if (filter == MeshoptFilter::Exponential) extension["filter"] = "EXPONENTIAL";
    // The view as a loader without the extension would see it, in the fallback buffer.
    fallback_bytes_ = (fallback_bytes_ + 3) / 4 * 4;
    v.buffer = 1;
    v.byteOffset = fallback_bytes_;
    v.byteLength = count * stride;
    v.byteStride = mode == MeshoptMode::Attributes ? stride : 0;
    v.target = target;
    fallback_bytes_ += count * stride;
    meshopt_views_.emplace_back(index, std::move(extension));
    return index;
}

int BufferBuilder::accessor(int view, int component_type, bool normalized, size_t count, int components,
                            const std::vector<double>& min, const std::vector<double>& max) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component_type;
    a.normalized = normalized;
    a.count = count;
    a.type = components == 1 ? TINYGLTF_TYPE_SCALAR : components == 2 ? TINYGLTF_TYPE_VEC2 : TINYGLTF_TYPE_VEC3;
    a.minValues = min;
    a.maxValues = max;
    model_->accessors.push_back(a);
    return static_cast<int>(model_->accessors.size() - 1);
}

int BufferBuilder::floats(const std::vector<float>& values, int components, int target, bool bounds) {
    const size_t count = values.size() / static_cast<size_t>(components);
    std::vector<double> min, max;
    if (bounds && count > 0) {
        min.assign(static_cast<size_t>(components), INFINITY);
        max.assign(static_cast<size_t>(components), -INFINITY);
        for (size_t k = 0; k < count; ++k)
            for (int c = 0; c < components; ++c) {
                const double v = values[k * components + c];
                min[c] = std::min(min[c], v);
                max[c] = std::max(max[c], v);
            }
    }
    const int v = view(values.data(), values.size() * sizeof(float), target);
    return accessor(v, TINYGLTF_COMPONENT_TYPE_FLOAT, false, count, components, min, max);
}

int BufferBuilder::indices(const std::vector<uint32_t>& indices, size_t vertex_count, bool meshopt) {
    const bool narrow = vertex_count <= 65535;
    std::vector<uint16_t> shorts;
    if (narrow) shorts.assign(indices.begin(), indices.end());
    const void* data = narrow ? static_cast<const void*>(shorts.data()) : static_cast<const void*>(indices.data());
    const size_t size = narrow ? 2 : 4;
    const int v = meshopt ? meshopt_view(data, indices.size(), size, MeshoptMode::Triangles, kGltfElementArrayBuffer)
                          : view(data, indices.size() * size, kGltfElementArrayBuffer);
    return accessor(v, narrow ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, false,
                    indices.size(), 1);
}

void BufferBuilder::finish_json(nlohmann::json* doc, size_t byte_length, const std::string& uri) const {
    nlohmann::json& buffers = (*doc)["buffers"];
    buffers = nlohmann::json::array();
    buffers.push_back({{"byteLength", byte_length}});
    if (!uri.empty()) buffers[0]["uri"] = uri;
    if (!compressed()) return;
    buffers.push_back({{"byteLength", fallback_bytes_}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    for (const auto& [index, extension] : meshopt_views_)
        (*doc)["bufferViews"][static_cast<size_t>(index)]["extensions"]["EXT_meshopt_compression"] = extension;
}

std::vector<uint8_t> glb_container(std::string json, const std::vector<uint8_t>& bin) {
    while (json.size() % 4 != 0) json.push_back(' ');
    const size_t bin_padded = (bin.size() + 3) / 4 * 4;
    std::vector<uint8_t> out = {'g', 'l', 'T', 'F'};
    append_u32(&out, 2);
    append_u32(&out, static_cast<uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin_padded)));
    append_u32(&out, static_cast<uint32_t>(json.size()));
    append_u32(&out, 0x4E4F534Au);  // JSON
    out.insert(out.end(), json.begin(), json.end());
    if (bin.empty()) return out;
    append_u32(&out, static_cast<uint32_t>(bin_padded));
    append_u32(&out, 0x004E4942u);  // BIN
    out.insert(out.end(), bin.begin(), bin.end());
    out.resize(out.size() + (bin_padded - bin.size()), 0);
    return out;
}

}  // namespace seamless::bake
