// compact_samples.h: transitions the compact layout can store (flat positions and UVs that follow from each
// vertex's corner through a flat mapping), and the comparison of a compact transition with the raw one it
// came from against the error bounds of docs/format.md ("The compact layout").
#pragma once

#include "io/seam_writer.h"
#include "seamless/seamless.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace seamless::testing {

// An n x n grid of vertices over [-2, 2]^2 and a k x k lattice of corners over a size^2 image (k = n when 0;
// k <= 256): vertex (x, y) is assigned the lattice corner nearest to it, its flat position is that corner's
// through the flat mapping (the image laid on [-2, 2]^2, y up), the target a height field over the
// vertex's own grid position plus a small wobble; two triangles a cell.
inline bake::SeamContents mappable_grid_contents(int n, float amplitude, uint32_t image_size, int k = 0) {
    bake::SeamContents c;
    if (k <= 0) k = n;
    const double unit = 4.0 / (image_size - 1);
    c.flat_map = bake::FlatMap{-2, 2, 0, unit, 0, 0, 0, -unit, 0};
    const bake::FlatMap& map = *c.flat_map;
    for (int y = 0; y < k; ++y)
        for (int x = 0; x < k; ++x)
            c.corners.insert(c.corners.end(), {static_cast<float>(x * (image_size - 1.0) / (k - 1)),
                                               static_cast<float>(y * (image_size - 1.0) / (k - 1))});
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const int cx = static_cast<int>(std::lround(x * (k - 1.0) / (n - 1))), cy = static_cast<int>(std::lround(y * (k - 1.0) / (n - 1)));
            const uint32_t corner = static_cast<uint32_t>(cy * k + cx);
            const double px = c.corners[2 * corner], py = c.corners[2 * corner + 1];
            for (int a = 0; a < 3; ++a) c.flat.push_back(static_cast<float>(map[a] + px * map[3 + a] + py * map[6 + a]));
            const float u = static_cast<float>(x) / (n - 1) * 4 - 2, v = 2 - static_cast<float>(y) / (n - 1) * 4;
            const float wobble = 0.01f * std::sin(static_cast<float>(x * 7 + y * 13));
            c.target.insert(c.target.end(), {u + wobble, v - wobble, amplitude * std::sin(u * 1.7f) * std::cos(v * 2.3f)});
            c.uvs.push_back(std::clamp(static_cast<float>((px + 0.5) / image_size), 0.0f, 1.0f));
            c.uvs.push_back(std::clamp(static_cast<float>((py + 0.5) / image_size), 0.0f, 1.0f));
            c.assignment.push_back(corner);
        }
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const uint32_t a = y * n + x, b = a + 1, d = a + n, e = d + 1;
            c.indices.insert(c.indices.end(), {a, d, b, b, d, e});
        }
    c.image_width = c.image_height = image_size;
    c.algorithm = "greedy";
    c.tool_version = "test";
    return c;
}

// How far a compact transition's vertices are from the raw one's, each compact vertex matched to the raw
// vertex with its corner whose target is nearest (files carry no vertex numbering of the mesh's; the
// match must be one-to-one for the figures to mean anything).
struct TransitionDistance {
    bool one_to_one = false;
    bool same_triangles = false;  // every compact triangle is a raw one (through the match), as many of each
    double flat_pixels = 0;       // t = 0: the largest flat-position distance, in pixels of the image
    double target_fraction = 0;   // t = 1: the largest target distance / the raw target box's largest side
};

inline TransitionDistance compare_transitions(const seam_asset* raw, const seam_asset* compact, double pixels_per_unit) {
    TransitionDistance out;
    seam_info ri, ci;
    seam_asset_get_info(raw, &ri);
    seam_asset_get_info(compact, &ci);
    if (ri.vertex_count != ci.vertex_count || ri.triangle_count != ci.triangle_count) return out;
    const size_t m = ri.vertex_count;
    const float *rf = seam_asset_flat_positions(raw), *rt = seam_asset_target_positions(raw);
    const float *cf = seam_asset_flat_positions(compact), *ct = seam_asset_target_positions(compact);
    const uint32_t *ra = seam_asset_assignment(raw), *ca = seam_asset_assignment(compact);
    double side = 0;
    for (int a = 0; a < 3; ++a) {
        float lo = rt[a], hi = rt[a];
        for (size_t i = 0; i < m; ++i) lo = std::min(lo, rt[3 * i + a]), hi = std::max(hi, rt[3 * i + a]);
        side = std::max(side, static_cast<double>(hi) - lo);
    }
    std::vector<uint32_t> match(m);
    std::vector<char> taken(m, 0);
    out.one_to_one = true;
    for (size_t i = 0; i < m; ++i) {
        double best = std::numeric_limits<double>::infinity();
        size_t at = m;
        for (size_t j = 0; j < m; ++j) {
            if (ra[j] != ca[i]) continue;
            const double d = std::hypot(rt[3 * j] - ct[3 * i], rt[3 * j + 1] - ct[3 * i + 1], rt[3 * j + 2] - ct[3 * i + 2]);
            if (d < best || (d == best && at < m && taken[at] && !taken[j])) best = d, at = j;
        }
        if (at == m || taken[at]) {
            out.one_to_one = false;
            if (at == m) return out;
        }
        taken[at] = 1;
        match[i] = static_cast<uint32_t>(at);
        out.target_fraction = std::max(out.target_fraction, side > 0 ? best / side : best);
        const double flat = std::hypot(rf[3 * at] - cf[3 * i], rf[3 * at + 1] - cf[3 * i + 1], rf[3 * at + 2] - cf[3 * i + 2]);
        out.flat_pixels = std::max(out.flat_pixels, flat * pixels_per_unit);
    }
    // Triangles as sorted triples of raw vertex numbers (a rotation keeps the winding, so sorting loses
    // nothing the comparison needs).
    const auto key = [](uint32_t a, uint32_t b, uint32_t c) {
        uint32_t v[3] = {a, b, c};
        std::sort(v, v + 3);
        return std::vector<uint32_t>(v, v + 3);
    };
    std::vector<std::vector<uint32_t>> rtri, ctri;
    const uint32_t *ri_ = seam_asset_indices(raw), *ci_ = seam_asset_indices(compact);
    for (size_t k = 0; k < ri.triangle_count; ++k) {
        rtri.push_back(key(ri_[3 * k], ri_[3 * k + 1], ri_[3 * k + 2]));
        ctri.push_back(key(match[ci_[3 * k]], match[ci_[3 * k + 1]], match[ci_[3 * k + 2]]));
    }
    std::sort(rtri.begin(), rtri.end());
    std::sort(ctri.begin(), ctri.end());
    out.same_triangles = rtri == ctri;
    return out;
}

}  // namespace seamless::testing
