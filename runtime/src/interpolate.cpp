// interpolate.cpp: the CPU path (seamless.h, seam_interpolate). Plain loops over contiguous float arrays
// with restrict pointers so that the compiler vectorises them; no allocation.
#include "seamless/seamless.h"

#include <cassert>

extern "C" {

void seam_mix_positions(const float* __restrict flat, const float* __restrict target, size_t float_count, float t,
                        float* __restrict out) {
    assert((flat && target && out) || float_count == 0);
    const float s = 1.0f - t;
    for (size_t i = 0; i < float_count; ++i) out[i] = flat[i] * s + target[i] * t;
}

void seam_interpolate(const seam_asset* asset, const seam_frame* frame, const float* keys, float* out_xyz) {
    assert(asset && frame && out_xyz);
    seam_info info;
    seam_asset_get_info(asset, &info);
    const float* __restrict flat = seam_asset_flat_positions(asset);
    const float* __restrict target = seam_asset_target_positions(asset);
    const size_t m = info.vertex_count;
    if (!keys || !(frame->stagger > 0.0f)) {
        seam_mix_positions(flat, target, m * 3, seam_frame_vertex_t(frame, 0.0f), out_xyz);
        return;
    }
    float* __restrict out = out_xyz;
    for (size_t i = 0; i < m; ++i) {
        const float t = seam_frame_vertex_t(frame, keys[i]);
        const float s = 1.0f - t;
        out[i * 3 + 0] = flat[i * 3 + 0] * s + target[i * 3 + 0] * t;
        out[i * 3 + 1] = flat[i * 3 + 1] * s + target[i * 3 + 1] * t;
        out[i * 3 + 2] = flat[i * 3 + 2] * s + target[i * 3 + 2] * t;
    }
}

}  // extern "C"
