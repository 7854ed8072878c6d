// frame_rules.h: the runtime's rules for a frame's numbers, in one place: how progress, stagger and stagger
// keys are clamped, and a vertex's local progress (seamless.h, seam_frame). The player, the easing, the CPU
// path and the renderer (which hands the shader only clamped values) all use these.
#ifndef SEAMLESS_FRAME_RULES_H
#define SEAMLESS_FRAME_RULES_H

namespace seam_runtime {

// The largest stagger amount: vertex starts spread over at most 95 % of the duration.
constexpr float kMaxStagger = 0.95f;

// To [0, 1]: NaN and -inf give 0 (a bad progress never reaches the positions), +inf gives 1. Branch-free
// enough to vectorise.
inline float clamp_unit(float x) { return !(x > 0.0f) ? 0.0f : (x > 1.0f ? 1.0f : x); }

// To [0, kMaxStagger]: NaN and -inf give 0 (no stagger), +inf gives kMaxStagger.
inline float clamp_stagger(float s) { return !(s > 0.0f) ? 0.0f : (s > kMaxStagger ? kMaxStagger : s); }

// A vertex's local progress, clamp((progress - stagger key) / (1 - stagger), 0, 1), for a progress and a
// stagger already clamped by the functions above (any key; a NaN key gives 0).
inline float local_progress(float progress, float stagger, float key) {
    return stagger > 0.0f ? clamp_unit((progress - stagger * key) / (1.0f - stagger)) : progress;
}

}  // namespace seam_runtime

#endif
