// easing.cpp: the easing curves of seamless.h. The cubic-bezier solver and the spring are written so that
// gles_shaders.h can run the very same fixed-iteration algorithm in a vertex shader.
#include "seamless/seamless.h"
#include "easing_internal.h"
#include "frame_rules.h"

#include <cmath>
#include <cstring>

namespace {

using seam_runtime::clamp_unit;

// One coordinate of the cubic Bezier with end points 0 and 1 and control values a, b.
float bezier(float a, float b, float s) {
    const float u = 1.0f - s;
    return 3.0f * u * u * s * a + 3.0f * u * s * s * b + s * s * s;
}
float bezier_slope(float a, float b, float s) {
    const float u = 1.0f - s;
    return 3.0f * u * u * a + 6.0f * u * s * (b - a) + 3.0f * s * s * (1.0f - b);
}

float cubic_bezier(const float p[4], float x) {
    const float x1 = p[0], y1 = p[1], x2 = p[2], y2 = p[3];
    const float eps = 1e-6f;
    // Newton from s = x; the curve is monotone in x because x1, x2 are in [0, 1].
    float s = x;
    for (int i = 0; i < 8; ++i) {
        const float err = bezier(x1, x2, s) - x;
        if (std::fabs(err) < eps) return bezier(y1, y2, s);
        const float d = bezier_slope(x1, x2, s);
        if (std::fabs(d) < eps) break;
        s -= err / d;
        if (s < 0.0f || s > 1.0f) break;
    }
    // Bisection on [0, 1] when Newton stalls (flat slope) or leaves the interval.
    float lo = 0.0f, hi = 1.0f;
    s = x;
    for (int i = 0; i < 24; ++i) {
        const float xs = bezier(x1, x2, s);
        if (std::fabs(xs - x) < eps) break;
        if (x > xs) lo = s;
        else hi = s;
        s = 0.5f * (lo + hi);
    }
    return bezier(y1, y2, s);
}

}  // namespace

float seam_runtime::ease_usable(const seam_easing& e, float x) {
    x = clamp_unit(x);
    if (x == 0.0f) return 0.0f;
    if (x == 1.0f) return 1.0f;
    switch (e.kind) {
        case SEAM_EASING_SMOOTHSTEP: return x * x * (3.0f - 2.0f * x);
        case SEAM_EASING_CUBIC_BEZIER: return cubic_bezier(e.params, x);
        case SEAM_EASING_SPRING: {
            const float zeta = e.params[0], omega = e.params[1];
            return seam_runtime::spring_raw(zeta, omega, x) + seam_runtime::spring_end_correction(zeta, omega) * x;
        }
        default: return x;
    }
}

extern "C" {

seam_easing seam_easing_linear(void) {
    seam_easing e = {SEAM_EASING_LINEAR, {0, 0, 0, 0}};
    return e;
}

seam_easing seam_easing_smoothstep(void) {
    seam_easing e = {SEAM_EASING_SMOOTHSTEP, {0, 0, 0, 0}};
    return e;
}

seam_easing seam_easing_cubic_bezier(float x1, float y1, float x2, float y2) {
    const seam_easing e = {SEAM_EASING_CUBIC_BEZIER, {x1, y1, x2, y2}};
    return seam_runtime::usable_easing(e);
}

seam_easing seam_easing_from_preset(seam_easing_preset preset) {
    // Read as the int a C caller passes: in C++ an unknown value must not be loaded as the enum itself.
    static_assert(sizeof preset == sizeof(int), "seam_easing_preset is an int");
    int value;
    memcpy(&value, &preset, sizeof value);
    switch (value) {
        case SEAM_EASE: return seam_easing_cubic_bezier(0.25f, 0.1f, 0.25f, 1.0f);
        case SEAM_EASE_IN: return seam_easing_cubic_bezier(0.42f, 0.0f, 1.0f, 1.0f);
        case SEAM_EASE_OUT: return seam_easing_cubic_bezier(0.0f, 0.0f, 0.58f, 1.0f);
        case SEAM_EASE_IN_OUT: return seam_easing_cubic_bezier(0.42f, 0.0f, 0.58f, 1.0f);
        default: return seam_easing_linear();  // an unknown preset
    }
}

seam_easing seam_easing_spring(float damping_ratio, float angular_frequency) {
    const seam_easing e = {SEAM_EASING_SPRING, {damping_ratio, angular_frequency, 0, 0}};
    return seam_runtime::usable_easing(e);
}

float seam_ease(const seam_easing* easing, float x) {
    return seam_runtime::ease_usable(easing ? seam_runtime::usable_easing(*easing) : seam_easing_linear(), x);
}

float seam_frame_vertex_t(const seam_frame* frame, float key) {
    if (!frame) return 0.0f;  // as the zero frame: progress 0
    const float local = seam_runtime::local_progress(clamp_unit(frame->progress),
                                                     seam_runtime::clamp_stagger(frame->stagger), key);
    return seam_ease(&frame->easing, local);
}

}  // extern "C"
