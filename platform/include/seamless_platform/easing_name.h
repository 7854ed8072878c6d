// easing_name.h: the easing names the command-line tools take (seamless-play --ease, seamless-bake
// --gltf-ease), in one place.
#pragma once

#include "seamless/seamless.h"

#include <cmath>
#include <cstdio>
#include <string>

// For usage texts: the accepted names, '|'-separated.
#define SEAMLESS_EASING_NAMES "linear|smoothstep|ease|ease-in|ease-out|ease-in-out|spring|bezier:x1,y1,x2,y2"

namespace seamless::platform {

// Sets *out to the easing `name` stands for; false (and *out unchanged) for an unknown name, or a bezier
// with a non-finite control point or x1 or x2 outside [0, 1].
inline bool parse_easing_name(const std::string& name, seam_easing* out) {
    if (name == "linear") *out = seam_easing_linear();
    else if (name == "smoothstep") *out = seam_easing_smoothstep();
    else if (name == "ease") *out = seam_easing_from_preset(SEAM_EASE);
    else if (name == "ease-in") *out = seam_easing_from_preset(SEAM_EASE_IN);
    else if (name == "ease-out") *out = seam_easing_from_preset(SEAM_EASE_OUT);
    else if (name == "ease-in-out") *out = seam_easing_from_preset(SEAM_EASE_IN_OUT);
    else if (name == "spring") *out = seam_easing_spring(0.45f, 18.0f);
    else if (name.rfind("bezier:", 0) == 0) {
        float p[4];
        char tail = 0;
        if (std::sscanf(name.c_str() + 7, "%f,%f,%f,%f%c", &p[0], &p[1], &p[2], &p[3], &tail) != 4) return false;
        for (const float v : p)
            if (!std::isfinite(v)) return false;
        if (p[0] < 0 || p[0] > 1 || p[2] < 0 || p[2] > 1) return false;  // as CSS: x1, x2 in [0, 1]
        *out = seam_easing_cubic_bezier(p[0], p[1], p[2], p[3]);
    } else return false;
    return true;
}

}  // namespace seamless::platform
