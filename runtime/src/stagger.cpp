// stagger.cpp: per-vertex stagger keys (seamless.h, seam_stagger_keys).
#include "seamless/seamless.h"
#include "diagnostic.h"
#include "view_axes.h"

#include <cmath>
#include <cstdio>
#include <cstring>

extern "C" seam_result seam_stagger_keys(const seam_asset* asset, const seam_stagger_desc* desc, float* out_keys,
                                         seam_diagnostic* diagnostic) {
    if (!asset) return seam_runtime::null_argument(diagnostic, "seam_stagger_keys", "asset");
    if (!desc) return seam_runtime::null_argument(diagnostic, "seam_stagger_keys", "desc");
    if (!out_keys) return seam_runtime::null_argument(diagnostic, "seam_stagger_keys", "out_keys");
    seam_info info;
    seam_asset_get_info(asset, &info);
    const uint32_t m = info.vertex_count;
    const float* target = seam_asset_target_positions(asset);
    switch (desc->source) {
        case SEAM_STAGGER_FILE: {
            const float* keys = seam_asset_stagger_keys(asset);
            if (!keys) {
                if (diagnostic)
                    snprintf(diagnostic->message, sizeof diagnostic->message,
                             "stagger: the file has no STAG section (per-vertex keys)");
                return SEAM_ERROR_MISSING_SECTION;
            }
            memcpy(out_keys, keys, sizeof(float) * m);
            break;
        }
        case SEAM_STAGGER_HEIGHT: {
            for (uint32_t i = 0; i < m; ++i)
                out_keys[i] = static_cast<float>(seam_runtime::axis_dot(info.view[2], target + static_cast<size_t>(i) * 3));
            break;
        }
        case SEAM_STAGGER_DISTANCE: {
            for (uint32_t i = 0; i < m; ++i) {
                const float dx = target[i * 3] - desc->point[0], dy = target[i * 3 + 1] - desc->point[1],
                            dz = target[i * 3 + 2] - desc->point[2];
                out_keys[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
            }
            break;
        }
        default:
            if (diagnostic)
                snprintf(diagnostic->message, sizeof diagnostic->message, "stagger: unknown source %d", desc->source);
            return SEAM_ERROR_INVALID_ARGUMENT;
    }
    if (desc->source != SEAM_STAGGER_FILE) {
        float lo = out_keys[0], hi = out_keys[0];
        for (uint32_t i = 1; i < m; ++i) {
            lo = fminf(lo, out_keys[i]);
            hi = fmaxf(hi, out_keys[i]);
        }
        const float range = hi - lo;
        for (uint32_t i = 0; i < m; ++i) out_keys[i] = range > 0.0f ? (out_keys[i] - lo) / range : 0.0f;
    }
    if (desc->invert)
        for (uint32_t i = 0; i < m; ++i) out_keys[i] = 1.0f - out_keys[i];
    return SEAM_OK;
}
