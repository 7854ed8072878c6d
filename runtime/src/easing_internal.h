// easing_internal.h: the easing rules shared by easing.cpp and the GLES renderer: what any seam_easing counts
// as (usable_easing, the one place of that rule: seam_ease, the constructors and the renderer's uniforms all
// go through it) and the spring, whose end correction the renderer hands the shader. Inline, so that each
// library has its own hidden copy: a shared libseamless_gles must not need a symbol that the shared
// libseamless does not export.
#ifndef SEAMLESS_EASING_INTERNAL_H
#define SEAMLESS_EASING_INTERNAL_H

#include "seamless/seamless.h"

#include <cmath>

namespace seam_runtime {

// The bounds of seamless.h's easing parameters (seam_easing_kind). With them every kind stays finite and
// within [-kMaxEase, kMaxEase]: a bezier within the hull of 0, y1, y2, 1; the spring within (-1, 3).
constexpr float kMaxBezierY = 8.0f;
constexpr float kMinSpringDamping = 0.05f;
constexpr float kMaxSpringFrequency = 1000.0f;
constexpr float kMaxEase = kMaxBezierY;

// v clamped to [lo, hi]; NaN gives `if_nan`.
inline float clamp_or(float v, float lo, float hi, float if_nan) {
    if (std::isnan(v)) return if_nan;
    return v < lo ? lo : (v > hi ? hi : v);
}

// What `e` counts as, however it was filled (a constructor, or by hand with any bits): an unknown kind is
// linear; cubic-bezier x1, x2 in [0, 1] (NaN 0), y1, y2 in [-kMaxBezierY, kMaxBezierY] (NaN 0); spring
// damping in [kMinSpringDamping, 1] (NaN 1), angular frequency in [1, kMaxSpringFrequency] (NaN 1). The
// parameters a kind does not use are 0.
inline seam_easing usable_easing(const seam_easing& e) {
    seam_easing u = {SEAM_EASING_LINEAR, {0, 0, 0, 0}};
    switch (e.kind) {
        case SEAM_EASING_SMOOTHSTEP: u.kind = SEAM_EASING_SMOOTHSTEP; break;
        case SEAM_EASING_CUBIC_BEZIER:
            u.kind = SEAM_EASING_CUBIC_BEZIER;
            u.params[0] = clamp_or(e.params[0], 0.0f, 1.0f, 0.0f);
            u.params[1] = clamp_or(e.params[1], -kMaxBezierY, kMaxBezierY, 0.0f);
            u.params[2] = clamp_or(e.params[2], 0.0f, 1.0f, 0.0f);
            u.params[3] = clamp_or(e.params[3], -kMaxBezierY, kMaxBezierY, 0.0f);
            break;
        case SEAM_EASING_SPRING:
            u.kind = SEAM_EASING_SPRING;
            u.params[0] = clamp_or(e.params[0], kMinSpringDamping, 1.0f, 1.0f);
            u.params[1] = clamp_or(e.params[1], 1.0f, kMaxSpringFrequency, 1.0f);
            break;
        default: break;  // linear, or a kind this runtime does not know
    }
    return u;
}

// seam_ease for an easing usable_easing already made (easing.cpp): seam_interpolate checks the frame's easing
// once, not once per vertex.
float ease_usable(const seam_easing& usable, float x);

// Step response of a damped harmonic oscillator (damping ratio zeta, angular frequency omega) at x.
inline float spring_raw(float zeta, float omega, float x) {
    if (zeta >= 1.0f) return 1.0f - std::exp(-omega * x) * (1.0f + omega * x);
    const float wd = omega * std::sqrt(1.0f - zeta * zeta);
    return 1.0f - std::exp(-zeta * omega * x) * (std::cos(wd * x) + (zeta * omega / wd) * std::sin(wd * x));
}

// The spring's linear end correction c: seam_ease(x) = raw(x) + c x for the spring, c = 1 - raw(1), so
// that it ends at exactly 1.
inline float spring_end_correction(float zeta, float omega) { return 1.0f - spring_raw(zeta, omega, 1.0f); }

}  // namespace seam_runtime

#endif
