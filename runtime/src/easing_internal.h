// easing_internal.h: the spring, shared by easing.cpp and the GLES renderer (which hands the shader the
// same end correction). Inline, so that each library has its own hidden copy: a shared libseamless_gles
// must not need a symbol that the shared libseamless does not export.
#ifndef SEAMLESS_EASING_INTERNAL_H
#define SEAMLESS_EASING_INTERNAL_H

#include <cmath>

namespace seam_runtime {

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
