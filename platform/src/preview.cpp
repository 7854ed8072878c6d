// preview.cpp: PreviewRenderer and render_contact_sheet (preview.h).
#include "seamless_platform/preview.h"
#include "seamless_platform/headless_gl.h"

#include <EGL/egl.h>
#include <GLES3/gl3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

namespace seamless::platform {

PreviewRenderer::~PreviewRenderer() {
    seam_renderer_destroy(renderer_);
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (colour_) glDeleteRenderbuffers(1, &colour_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
}

bool PreviewRenderer::init(const seam_asset* asset, const PreviewOptions& options, std::string* error) {
    options_ = options;
    seam_diagnostic d;
    std::vector<float> keys;
    if (options.stagger > 0 && options.stagger_source != 0) {
        seam_info info;
        seam_asset_get_info(asset, &info);
        keys.resize(info.vertex_count);
        seam_stagger_desc desc{};
        desc.source = options.stagger_source;
        for (int a = 0; a < 3; ++a) desc.point[a] = 0.5f * (info.bounds_min[a] + info.bounds_max[a]);
        if (seam_stagger_keys(asset, &desc, keys.data(), &d) != SEAM_OK) {
            if (error) *error = d.message;
            return false;
        }
    }
    seam_renderer_options ro{};
    ro.flags = options.render_flags;
    ro.crossfade_span = options.crossfade_span;
    ro.stagger_keys = keys.empty() ? nullptr : keys.data();
    if (seam_renderer_create(asset, &ro, &renderer_, &d) != SEAM_OK) {
        if (error) *error = d.message;
        return false;
    }
    seam_image_fit_compute(asset, &fit_, nullptr);
    target_ = target_box(asset);
    if (options.contrast_background) preview_background(renderer_, options.background, options_.background);

    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const bool gles3 = version && strstr(version, "OpenGL ES 3") != nullptr;
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glGenRenderbuffers(1, &colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, gles3 ? GL_RGBA8 : GL_RGBA4, options.width, options.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, gles3 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT16, options.width, options.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (!complete) {
        if (error) *error = "preview: the " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                            " framebuffer is incomplete";
        return false;
    }
    return true;
}

bool PreviewRenderer::render(float t, std::vector<uint8_t>* rgba, std::string* error) {
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, options_.width, options_.height);
    const uint8_t* bg = options_.background;
    glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, bg[3] / 255.0f);
    glClearDepthf(1.0f);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    seam_frame frame{};
    frame.progress = std::clamp(t, 0.0f, 1.0f);
    frame.stagger = options_.stagger;
    frame.easing = options_.easing;
    const seam_camera camera = preview_camera(fit_, target_, options_, t);
    const seam_result result = seam_renderer_draw(renderer_, &frame, &camera);

    const size_t row = static_cast<size_t>(options_.width) * 4;
    std::vector<uint8_t> bottom_up(row * static_cast<size_t>(options_.height));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, options_.width, options_.height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (result != SEAM_OK || glGetError() != GL_NO_ERROR) {
        if (error) *error = "preview: drawing failed (GL error)";
        return false;
    }
    rgba->resize(bottom_up.size());
    for (int y = 0; y < options_.height; ++y)
        memcpy(rgba->data() + static_cast<size_t>(y) * row,
               bottom_up.data() + static_cast<size_t>(options_.height - 1 - y) * row, row);
    return true;
}

namespace {

// Renders the sheet's RGBA pixels (rows top first).
bool render_sheet_pixels(const seam_asset* asset, const SheetOptions& options, std::vector<uint8_t>* sheet, int* width,
                         int* height, std::string* error) {
    if (!asset || options.frames < 2 || options.frame.width < 1 || options.frame.height < 1) {
        if (error) *error = "contact sheet: needs an asset, >= 2 frames and a frame size";
        return false;
    }
    std::unique_ptr<HeadlessContext> own_context;
    if (eglGetCurrentContext() == EGL_NO_CONTEXT) {
        own_context = HeadlessContext::create(error);
        if (!own_context) return false;
    }
    bool ok = true;
    int& sheet_w = *width;
    int& sheet_h = *height;
    {
        PreviewRenderer preview;
        if (!preview.init(asset, options.frame, error)) return false;
        const int columns = options.columns > 0 ? std::min(options.columns, options.frames) : options.frames;
        const int rows = (options.frames + columns - 1) / columns;
        const int fw = options.frame.width, fh = options.frame.height, gap = std::max(0, options.gap);
        sheet_w = columns * fw + (columns + 1) * gap;
        sheet_h = rows * fh + (rows + 1) * gap;
        sheet->resize(static_cast<size_t>(sheet_w) * static_cast<size_t>(sheet_h) * 4);
        for (size_t i = 0; i < sheet->size(); i += 4) memcpy(&(*sheet)[i], preview.options().background, 4);
        std::vector<uint8_t> frame;
        for (int i = 0; i < options.frames && ok; ++i) {
            const float t = static_cast<float>(i) / static_cast<float>(options.frames - 1);
            ok = preview.render(t, &frame, error);
            const int x0 = gap + (i % columns) * (fw + gap), y0 = gap + (i / columns) * (fh + gap);
            for (int y = 0; y < fh && ok; ++y)
                memcpy(&(*sheet)[(static_cast<size_t>(y0 + y) * sheet_w + x0) * 4], &frame[static_cast<size_t>(y) * fw * 4],
                       static_cast<size_t>(fw) * 4);
        }
    }
    return ok;
}

}  // namespace

bool render_contact_sheet(const seam_asset* asset, const std::string& png_path, const SheetOptions& options,
                          std::string* error) {
    std::vector<uint8_t> sheet;
    int width = 0, height = 0;
    return render_sheet_pixels(asset, options, &sheet, &width, &height, error) &&
           write_png(png_path, width, height, sheet.data(), error);
}

bool render_contact_sheet_png(const seam_asset* asset, const SheetOptions& options, std::vector<uint8_t>* png,
                              std::string* error) {
    std::vector<uint8_t> sheet;
    int width = 0, height = 0;
    return render_sheet_pixels(asset, options, &sheet, &width, &height, error) &&
           encode_png(width, height, sheet.data(), png, error);
}

bool render_contact_sheet(const std::string& seam_path, const std::string& png_path, const SheetOptions& options,
                          std::string* error) {
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    if (seam_asset_load_file(seam_path.c_str(), nullptr, &asset, &d) != SEAM_OK) {
        if (error) *error = d.message;
        return false;
    }
    const bool ok = render_contact_sheet(asset, png_path, options, error);
    seam_asset_free(asset);
    return ok;
}

}  // namespace seamless::platform
