// seam_test_assets.cpp: see seam_test_assets.h.
#include "seam_test_assets.h"

#include "io/seam_writer.h"
#include "seamless/seamless.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <utility>

namespace seamless::rt_testing {

std::string cross_png() { return std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png"; }
std::string cross_obj() { return std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj"; }

std::vector<uint8_t> read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<uint8_t> ideal_prism_seam(const std::string& image_path, const testing::PrismMesh& mesh, int image_size,
                                      const IdealSeamOptions& options) {
    const size_t m = mesh.vertex_count();
    double z_min = mesh.positions[2], x_min = mesh.positions[0], x_max = mesh.positions[0];
    for (size_t i = 0; i < m; ++i) {
        z_min = std::min(z_min, mesh.positions[i * 3 + 2]);
        x_min = std::min(x_min, mesh.positions[i * 3]);
        x_max = std::max(x_max, mesh.positions[i * 3]);
    }
    bake::SeamContents c;
    std::map<std::pair<long, long>, uint32_t> corner_of;
    const double half = image_size / 2.0;
    for (size_t i = 0; i < m; ++i) {
        const double x = mesh.positions[i * 3], y = mesh.positions[i * 3 + 1], z = mesh.positions[i * 3 + 2];
        c.target.insert(c.target.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
        c.flat.insert(c.flat.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z_min)});
        // The prism images put the outline at x * 64 + half in pixel-edge units; image positions in a .seam are
        // pixel-centre coordinates (pixel i's centre at i, as the baker's corners), half a pixel less.
        const double px = x * 64.0 + half - 0.5, py = half - y * 64.0 - 0.5;
        c.uvs.insert(c.uvs.end(), {static_cast<float>(px / image_size), static_cast<float>(py / image_size)});
        const std::pair<long, long> key{std::lround(px * 1000), std::lround(py * 1000)};
        auto found = corner_of.find(key);
        if (found == corner_of.end()) {
            found = corner_of.emplace(key, static_cast<uint32_t>(c.corners.size() / 2)).first;
            c.corners.insert(c.corners.end(), {static_cast<float>(px), static_cast<float>(py)});
        }
        c.assignment.push_back(found->second);
        if (options.stagger_section)
            c.stagger.push_back(x_max > x_min ? static_cast<float>((x - x_min) / (x_max - x_min)) : 0.0f);
    }
    c.indices = mesh.indices;
    if (options.embed_image) c.image = read_file(image_path);
    c.image_width = c.image_height = static_cast<uint32_t>(image_size);
    c.algorithm = "ideal";
    c.tool_version = "test";
    c.quantize = options.quantize;
    return bake::encode_seam(c);
}

std::vector<uint8_t> viewed_seam(const std::vector<uint8_t>& bytes, const bake::SeamView& view) {
    seam_asset* asset = nullptr;
    if (seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr) != SEAM_OK) return {};
    seam_info info;
    seam_asset_get_info(asset, &info);
    const size_t m = info.vertex_count;
    // R^T times the old file's view coordinates (its legacy R times the old position).
    const double(*old)[3] = info.view;
    bake::SeamContents c;
    const auto turn = [&](const float* p, std::vector<float>* out) {
        double v[3];
        for (int i = 0; i < 3; ++i) v[i] = old[i][0] * p[0] + old[i][1] * p[1] + old[i][2] * p[2];
        for (int j = 0; j < 3; ++j)
            out->push_back(static_cast<float>(view[static_cast<size_t>(j)] * v[0] + view[static_cast<size_t>(3 + j)] * v[1] +
                                              view[static_cast<size_t>(6 + j)] * v[2]));
    };
    for (size_t i = 0; i < m; ++i) {
        turn(seam_asset_flat_positions(asset) + i * 3, &c.flat);
        turn(seam_asset_target_positions(asset) + i * 3, &c.target);
    }
    c.uvs.assign(seam_asset_uvs(asset), seam_asset_uvs(asset) + m * 2);
    c.indices.assign(seam_asset_indices(asset), seam_asset_indices(asset) + static_cast<size_t>(info.triangle_count) * 3);
    c.assignment.assign(seam_asset_assignment(asset), seam_asset_assignment(asset) + m);
    c.corners.assign(seam_asset_corners(asset), seam_asset_corners(asset) + static_cast<size_t>(info.corner_count) * 2);
    if (const float* keys = seam_asset_stagger_keys(asset)) c.stagger.assign(keys, keys + m);
    size_t image_size = 0;
    if (const void* image = seam_asset_image(asset, &image_size))
        c.image.assign(static_cast<const uint8_t*>(image), static_cast<const uint8_t*>(image) + image_size);
    c.objective = info.objective, c.f1 = info.f1, c.f2 = info.f2, c.w1 = info.w1, c.w2 = info.w2;
    c.seed = info.seed;
    c.image_width = info.image_width;
    c.image_height = info.image_height;
    c.flip_y = info.flip_y != 0;
    c.view = view;
    c.algorithm = info.algorithm;
    c.tool_version = info.tool_version;
    c.quantize = info.quantized != 0;
    seam_asset_free(asset);
    return bake::encode_seam(c);
}

}  // namespace seamless::rt_testing
