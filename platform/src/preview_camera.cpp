// preview_camera.cpp: target_box, preview_camera and preview_background (preview.h): how every preview frame
// is framed and what it is drawn on.
// GL-free and EGL-free, so that other hosts (the web module, web/) frame a transition as seamless-play does.
#include "seamless_platform/preview.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace seamless::platform {
namespace {

// preview_camera: at t = 1 the mesh's box spans at most this share of the frame's width or height (a few
// pixels of room on every side).
constexpr float kFitMargin = 0.95f;

// preview_background: the least luminance difference (of 1) kept between the mesh's colour and the
// background; the default grey mesh on white differs by 0.2.
constexpr float kLeastLuminanceContrast = 0.15f;
constexpr uint8_t kWhite[4] = {255, 255, 255, 255};

}  // namespace

TargetBox target_box(const seam_asset* asset) {
    seam_info info;
    seam_asset_get_info(asset, &info);
    const float* target = seam_asset_target_positions(asset);
    TargetBox box{};
    for (int a = 0; a < 3; ++a) box.min[a] = box.max[a] = info.vertex_count ? target[a] : 0.0f;
    for (uint32_t i = 0; i < info.vertex_count; ++i)
        for (int a = 0; a < 3; ++a) {
            box.min[a] = std::min(box.min[a], target[3 * static_cast<size_t>(i) + a]);
            box.max[a] = std::max(box.max[a], target[3 * static_cast<size_t>(i) + a]);
        }
    return box;
}

seam_camera preview_camera(const seam_image_fit& fit, const TargetBox& target, const PreviewOptions& options, float t) {
    const float view_t = std::clamp(seam_ease(&options.easing, std::clamp(t, 0.0f, 1.0f)), 0.0f, 1.0f);
    seam_camera_desc desc{};
    desc.aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
    desc.perspective = options.perspective ? 1 : 0;
    desc.tilt = options.tilt;  // the t = 1 camera, whose zoom and pan frame the tilted mesh
    float fit_zoom, fit_pan[2];
    seam_camera_fit_centred(&fit, &desc, target.min, target.max, &fit_zoom, fit_pan);
    const float end_zoom = std::min(1.0f - options.zoom_out, kFitMargin * fit_zoom);
    desc.tilt = options.tilt * view_t;
    desc.zoom = 1.0f + (end_zoom - 1.0f) * view_t;  // exactly 1 at t = 0: the image, straight on
    seam_camera camera;
    seam_camera_make(&fit, &desc, &camera);
    // The pan that centres the box scales with the zoom: at end_zoom it is fit_pan * end_zoom / fit_zoom.
    const float pan_scale = view_t * end_zoom / fit_zoom;
    if (pan_scale != 0) seam_camera_pan(&camera, fit_pan[0] * pan_scale, fit_pan[1] * pan_scale);
    return camera;
}

void preview_background(const seam_renderer* renderer, const uint8_t requested[4], uint8_t out[4]) {
    memcpy(out, requested, 4);
    // Relative luminance (Rec. 709 weights) of the mesh colour and of the background: too close, and the
    // image's flat state and the lit mesh vanish into it.
    float mesh[4];
    seam_renderer_mesh_color(renderer, mesh);
    const auto luminance = [](float r, float g, float b) { return 0.2126f * r + 0.7152f * g + 0.0722f * b; };
    const float mesh_light = luminance(mesh[0], mesh[1], mesh[2]);
    const float bg_light = luminance(requested[0] / 255.0f, requested[1] / 255.0f, requested[2] / 255.0f);
    if (std::fabs(mesh_light - bg_light) < kLeastLuminanceContrast)
        memcpy(out, mesh_light > 0.5f ? kContrastBackground : kWhite, 4);
}

}  // namespace seamless::platform
