// interpolate.cpp: the CPU path (seamless.h, seam_interpolate). Plain loops over contiguous float arrays
// with restrict pointers so that the compiler vectorises them; no allocation.
#include "seamless/seamless.h"
#include "easing_internal.h"
#include "frame_rules.h"

extern "C" {

void seam_mix_positions(const float* __restrict flat, const float* __restrict target, size_t float_count, float t,
                        float* __restrict out) {
    if (!flat || !target || !out) return;  // a caller's bug: nothing is written
    const float s = 1.0f - t;
    for (size_t i = 0; i < float_count; ++i) out[i] = flat[i] * s + target[i] * t;
}

void seam_interpolate(const seam_asset* asset, const seam_frame* frame, const float* keys, float* out_xyz) {
    if (!asset || !frame || !out_xyz) return;  // a caller's bug: nothing is written
    seam_info info;
    seam_asset_get_info(asset, &info);
    const float* __restrict flat = seam_asset_flat_positions(asset);
    const float* __restrict target = seam_asset_target_positions(asset);
    const size_t m = info.vertex_count;
    const float p = seam_runtime::clamp_unit(frame->progress), stagger = seam_runtime::clamp_stagger(frame->stagger);
    if (!keys || stagger == 0.0f) {
        seam_mix_positions(flat, target, m * 3, seam_frame_vertex_t(frame, 0.0f), out_xyz);
        return;
    }
    // Staggered: per block of vertices, the per-vertex t into a stack scratch (the easing), spread to one t
    // per coordinate, then the same contiguous mix loop as above. No allocation; 4 KiB of stack.
    const seam_easing easing = seam_runtime::usable_easing(frame->easing);  // once, not per vertex
    const int kind = easing.kind;
    const size_t kBlock = 256;
    float t_vertex[256], t_coord[256 * 3];
    for (size_t first = 0; first < m; first += kBlock) {
        const size_t n = m - first < kBlock ? m - first : kBlock;
        const float* __restrict k = keys + first;
        if (kind == SEAM_EASING_LINEAR || kind == SEAM_EASING_SMOOTHSTEP) {
            // Vectorised; the same values as seam_frame_vertex_t (frame_rules.h).
            for (size_t i = 0; i < n; ++i) t_vertex[i] = seam_runtime::local_progress(p, stagger, k[i]);
            if (kind == SEAM_EASING_SMOOTHSTEP)
                for (size_t i = 0; i < n; ++i) t_vertex[i] = t_vertex[i] * t_vertex[i] * (3.0f - 2.0f * t_vertex[i]);
        } else {
            for (size_t i = 0; i < n; ++i)
                t_vertex[i] = seam_runtime::ease_usable(easing, seam_runtime::local_progress(p, stagger, k[i]));
        }
        for (size_t i = 0; i < n; ++i) t_coord[i * 3] = t_coord[i * 3 + 1] = t_coord[i * 3 + 2] = t_vertex[i];
        const float* __restrict f = flat + first * 3;
        const float* __restrict g = target + first * 3;
        float* __restrict o = out_xyz + first * 3;
        for (size_t j = 0; j < n * 3; ++j) o[j] = f[j] * (1.0f - t_coord[j]) + g[j] * t_coord[j];
    }
}

}  // extern "C"
