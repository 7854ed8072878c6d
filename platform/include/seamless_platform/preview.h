// preview.h: renders an asset's transition to pixels and PNGs: single frames (seamless-play) and a contact
// sheet of frames t = 0..1 (seamless-bake --preview). Uses seamless_runtime_gles and headless_gl.h.
#pragma once

#include "seamless/seamless.h"

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::platform {

struct PreviewOptions {
    int width = 256, height = 256;  // pixels per frame
    float tilt = 0.6f;              // camera tilt (radians) reached at t = 1; t = 0 is always straight on
    float zoom_out = 0.2f;          // the view widens by at least this fraction at t = 1, more when the tilted
                                    // bounds need it (preview_camera)
    bool perspective = false;       // perspective projection (matches the orthographic one on the middle plane)
    seam_easing easing = seam_easing_linear();
    float stagger = 0.0f;           // [0, 0.95]; keys from stagger_source (needs the keys to exist)
    int stagger_source = 0;         // 0 = none, else seam_stagger_source (HEIGHT, DISTANCE from the centre, FILE)
    uint32_t render_flags = SEAM_RENDER_TINT_FROM_IMAGE | SEAM_RENDER_ALPHA_BLEND;  // SEAM_RENDER_*
    float crossfade_span = 0.0f;    // with SEAM_RENDER_CROSSFADE in render_flags; 0: the renderer's default
    uint8_t background[4] = {255, 255, 255, 255};
    // When the mesh's colour (the image's mean inside the shape, with SEAM_RENDER_TINT_FROM_IMAGE) is as
    // light as the background, kContrastBackground instead: a white logo stays visible (PreviewRenderer
    // ::options() has the one chosen).
    bool contrast_background = true;
};
constexpr uint8_t kContrastBackground[4] = {48, 48, 52, 255};

// The box of the mesh as it ends (seam_asset_target_positions), mesh space: what the t = 1 frame fits.
struct TargetBox {
    float min[3], max[3];
};
TargetBox target_box(const seam_asset* asset);

// The camera of a preview frame at progress t (PreviewRenderer::render draws with it; other renderers can
// match its frames with it). With e = the eased t: tilt = options.tilt * e, zoom = 1 + (z1 - 1) * e and a
// pan of e times the one that centres `target` at z1 (seam_camera_pan), where z1 = min(1 - zoom_out, 0.95 *
// seam_camera_fit_centred's zoom of `target` for the t = 1 camera): t = 0 is the image exactly (zoom 1, no
// tilt, no pan), and at t = 1 the mesh's box is centred in the frame and fits it with a margin.
seam_camera preview_camera(const seam_image_fit& fit, const TargetBox& target, const PreviewOptions& options, float t);

// The background a preview frame is drawn on: `requested`, unless the renderer's mesh colour is within 0.15
// of its luminance, then kContrastBackground (a light mesh) or white (a dark one). GL-free.
void preview_background(const seam_renderer* renderer, const uint8_t requested[4], uint8_t out[4]);

// Draws frames of one asset. Needs a current GL context (HeadlessContext) for its whole life.
class PreviewRenderer {
public:
    PreviewRenderer() = default;
    ~PreviewRenderer();
    PreviewRenderer(const PreviewRenderer&) = delete;
    PreviewRenderer& operator=(const PreviewRenderer&) = delete;

    bool init(const seam_asset* asset, const PreviewOptions& options, std::string* error);
    // Renders progress t in [0, 1] and reads it back: width * height * 4 bytes, rows top first.
    bool render(float t, std::vector<uint8_t>* rgba, std::string* error);
    const PreviewOptions& options() const { return options_; }

private:
    PreviewOptions options_;
    seam_renderer* renderer_ = nullptr;
    seam_image_fit fit_{};
    TargetBox target_{};
    unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

struct SheetOptions {
    int frames = 8;      // >= 2, at t = i / (frames - 1)
    int columns = 0;     // 0 = all frames in one row
    int gap = 4;         // pixels between frames
    PreviewOptions frame;  // size and look of each frame
};

// Renders a contact sheet of options.frames frames from t = 0 to 1 of `asset` into the PNG `png_path`.
// Creates its own headless EGL context when none is current on the calling thread (and releases it).
// Returns false with a message in *error (a GL, context or file problem).
bool render_contact_sheet(const seam_asset* asset, const std::string& png_path, const SheetOptions& options,
                          std::string* error);

// The same into PNG bytes in *png instead of a file.
bool render_contact_sheet_png(const seam_asset* asset, const SheetOptions& options, std::vector<uint8_t>* png,
                              std::string* error);

// The same from a .seam file on disk (loaded, rendered, freed). A file that does not load: false, and the
// reader's message (naming the path) in *error.
bool render_contact_sheet(const std::string& seam_path, const std::string& png_path, const SheetOptions& options,
                          std::string* error);

}  // namespace seamless::platform
