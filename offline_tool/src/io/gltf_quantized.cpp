// gltf_quantized.cpp: the compressed export's geometry (gltf_quantized.h).
#include "io/gltf_quantized.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace seamless::bake {

namespace {

// Per-component minimum and maximum of `count` elements of 4 integers (the 4th is padding).
template <typename T>
void bounds4(const std::vector<T>& values, std::vector<double>* min, std::vector<double>* max) {
    min->assign(3, 0.0);
    max->assign(3, 0.0);
    for (size_t k = 0; k < values.size() / 4; ++k)
        for (int a = 0; a < 3; ++a) {
            const double v = values[4 * k + a];
            (*min)[a] = k == 0 ? v : std::min((*min)[a], v);
            (*max)[a] = k == 0 ? v : std::max((*max)[a], v);
        }
}

// Both states' grid coordinates: the flat state's as UNSIGNED_SHORT, target - flat as SHORT, 4 a vertex.
void position_streams(const SeamContents& s, const GltfPositionGrid& grid, int bits, std::vector<uint16_t>* base,
                      std::vector<int16_t>* delta) {
    const size_t m = s.flat.size() / 3;
    const double levels = std::ldexp(1.0, bits) - 1;
    const auto q = [&](float v, int a) { return std::clamp(std::round((double(v) - grid.origin[a]) / grid.step), 0.0, levels); };
    base->assign(m * 4, 0);
    delta->assign(m * 4, 0);
    for (size_t i = 0; i < m; ++i)
        for (int a = 0; a < 3; ++a) {
            const double flat = q(s.flat[3 * i + a], a), target = q(s.target[3 * i + a], a);
            (*base)[4 * i + a] = static_cast<uint16_t>(flat);
            (*delta)[4 * i + a] = static_cast<int16_t>(target - flat);
        }
}

// The attributes of the flat state: POSITION, NORMAL (`stored_normal` receives it as a reader decodes it)
// and TEXCOORD_0.
void add_base_attributes(const SeamContents& s, const GltfNormals& normals, const std::vector<uint16_t>& base,
                         BufferBuilder* buffer, tinygltf::Primitive* p, float stored_normal[3]) {
    const size_t m = s.flat.size() / 3;
    std::vector<double> min, max;
    bounds4(base, &min, &max);
    const int positions = buffer->meshopt_view(base.data(), m, 8, MeshoptMode::Attributes, kGltfArrayBuffer);
    p->attributes["POSITION"] = buffer->accessor(positions, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, false, m, 3, min, max);

    int16_t normal[4] = {0, 0, 0, 0};
    for (int a = 0; a < 3; ++a) {
        normal[a] = static_cast<int16_t>(std::lround(double(normals.flat[a]) * 32767.0));
        stored_normal[a] = static_cast<float>(std::max(normal[a] / 32767.0, -1.0));
    }
    std::vector<int16_t> normal_stream(m * 4);
    for (size_t i = 0; i < m; ++i) std::copy_n(normal, 4, &normal_stream[4 * i]);
    const int normal_view = buffer->meshopt_view(normal_stream.data(), m, 8, MeshoptMode::Attributes, kGltfArrayBuffer);
    p->attributes["NORMAL"] = buffer->accessor(normal_view, TINYGLTF_COMPONENT_TYPE_SHORT, true, m, 3);

    std::vector<uint16_t> uv(m * 2);
    for (size_t k = 0; k < m * 2; ++k)
        uv[k] = static_cast<uint16_t>(std::lround(std::clamp(double(s.uvs[k]), 0.0, 1.0) * 65535.0));
    const int uv_view = buffer->meshopt_view(uv.data(), m, 4, MeshoptMode::Attributes, kGltfArrayBuffer);
    p->attributes["TEXCOORD_0"] = buffer->accessor(uv_view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, true, m, 2);
}

// The morph target: POSITION as grid deltas, NORMAL as float deltas from the stored flat normal.
void add_morph_target(const GltfNormals& normals, const std::vector<int16_t>& delta, const float stored_normal[3],
                      BufferBuilder* buffer, tinygltf::Primitive* p) {
    const size_t m = delta.size() / 4;
    std::vector<double> min, max;
    bounds4(delta, &min, &max);
    std::map<std::string, int> target;
    const int positions = buffer->meshopt_view(delta.data(), m, 8, MeshoptMode::Attributes, kGltfArrayBuffer);
    target["POSITION"] = buffer->accessor(positions, TINYGLTF_COMPONENT_TYPE_SHORT, false, m, 3, min, max);
    std::vector<float> normal_delta(m * 3);
    for (size_t i = 0; i < m; ++i)
        for (int a = 0; a < 3; ++a) normal_delta[3 * i + a] = normals.target[3 * i + a] - stored_normal[a];
    const int normal_view = buffer->meshopt_view(normal_delta.data(), m, 12, MeshoptMode::Attributes, kGltfArrayBuffer,
                                                 MeshoptFilter::Exponential, kGltfNormalDeltaBits);
    target["NORMAL"] = buffer->accessor(normal_view, TINYGLTF_COMPONENT_TYPE_FLOAT, false, m, 3);
    p->targets.push_back(target);
}

}  // namespace

GltfPositionGrid gltf_position_grid(const SeamContents& s, int bits) {
    assert(bits >= kGltfMinPositionBits && bits <= kGltfMaxPositionBits && !s.flat.empty());
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = s.flat[a];
    for (const std::vector<float>* state : {&s.flat, &s.target})
        for (size_t k = 0; k < state->size(); ++k) {
            lo[k % 3] = std::min(lo[k % 3], double((*state)[k]));
            hi[k % 3] = std::max(hi[k % 3], double((*state)[k]));
        }
    GltfPositionGrid grid;
    std::copy_n(lo, 3, grid.origin);
    const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    grid.step = side > 0 ? side / (std::ldexp(1.0, bits) - 1) : 1.0;
    return grid;
}

void add_quantized_geometry(const SeamContents& s, const GltfNormals& normals, int bits, BufferBuilder* buffer,
                            tinygltf::Primitive* primitive, tinygltf::Node* node) {
    const GltfPositionGrid grid = gltf_position_grid(s, bits);
    std::vector<uint16_t> base;
    std::vector<int16_t> delta;
    position_streams(s, grid, bits, &base, &delta);
    float stored_normal[3];
    add_base_attributes(s, normals, base, buffer, primitive, stored_normal);
    add_morph_target(normals, delta, stored_normal, buffer, primitive);
    if (!s.indices.empty()) primitive->indices = buffer->indices(s.indices, s.flat.size() / 3, true);
    node->translation.assign(grid.origin, grid.origin + 3);
    node->scale.assign(3, grid.step);
}

}  // namespace seamless::bake
