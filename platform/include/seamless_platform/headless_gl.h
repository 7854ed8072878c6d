// headless_gl.h: headless GLES through EGL (Mesa's surfaceless platform, falling back to a pbuffer on the
// default display), an offscreen framebuffer, RGBA readback and PNG I/O. What the render tests, the preview
// and the examples draw with. C++ (not part of the shipped runtime); no exceptions thrown: failures return
// false / nullptr and a message in *error.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace seamless::platform {

struct ContextOptions {
    int gles_major = 3;             // 3 (falls back to 2 when 3 is refused) or 2
    bool try_surfaceless = true;    // false: go straight to the pbuffer fallback (tests of that path)
};

// An EGL display + GLES context, current on the creating thread from create() until destruction.
// Order: eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA) with no surface; else the default display
// (with EGL_PLATFORM=surfaceless put in the environment when it is unset, since Mesa's default display
// needs a window system otherwise) and a 1x1 pbuffer.
class HeadlessContext {
public:
    static std::unique_ptr<HeadlessContext> create(const ContextOptions& options, std::string* error);
    static std::unique_ptr<HeadlessContext> create(std::string* error) { return create(ContextOptions(), error); }
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    // Makes the context current on the calling thread again.
    bool make_current();
    // "surfaceless" or "default display".
    const std::string& platform() const { return platform_; }
    // True when a 1x1 pbuffer is current (no surfaceless context).
    bool uses_pbuffer() const { return surface_ != nullptr; }
    // The GL_VERSION / GL_RENDERER strings.
    const std::string& version() const { return version_; }
    const std::string& renderer() const { return renderer_; }
    int gles_major() const { return gles_major_; }

private:
    HeadlessContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    void* surface_ = nullptr;  // pbuffer, or null when surfaceless
    std::string platform_, version_, renderer_;
    int gles_major_ = 0;
};

// A framebuffer object of width x height: RGBA8 colour and a depth buffer. Needs a current context for its
// whole life.
class OffscreenTarget {
public:
    static std::unique_ptr<OffscreenTarget> create(int width, int height, std::string* error);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // Binds the framebuffer and sets the viewport to the whole target.
    void bind() const;
    // Clears colour (0..1 components) and depth.
    void clear(float r, float g, float b, float a) const;
    // Reads the colour buffer as width * height * 4 bytes, rows top first (image convention).
    void read_rgba(std::vector<uint8_t>* out) const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    OffscreenTarget() = default;
    unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
};

// RGBA8 rows top first. false and a message naming the path on failure.
bool write_png(const std::string& path, int width, int height, const uint8_t* rgba, std::string* error);
// Whether `path` ends in another image format's extension (.jpg, .jpeg, .bmp, .gif, .tga, .tif, .tiff,
// .webp, any case): the tools write PNG bytes only, and refuse such a name rather than mislabel the file.
bool names_another_image_format(const std::string& path);
// The same PNG into *png (replaced), for writers that put bytes in place themselves.
bool encode_png(int width, int height, const uint8_t* rgba, std::vector<uint8_t>* png, std::string* error);
// Decodes any PNG/JPEG file to RGBA8 rows top first.
bool read_image_rgba(const std::string& path, int* width, int* height, std::vector<uint8_t>* rgba, std::string* error);

}  // namespace seamless::platform
