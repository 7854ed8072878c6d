// seamless_web.cpp: the WebAssembly module's C entry points (web/package/index.mjs is their only caller).
// One transition = one WebGL 2 context on one canvas, one asset, one seam_renderer and one seam_player;
// frames are framed as seamless-play frames them (platform's preview_camera and preview_background), so a
// canvas and seamless-play's PNG of the same file, size and progress show the same pixels.
// Errors: a function that fails returns 0 and leaves the runtime's message in sw_last_error().
#include "seamless/seamless.h"
#include "seamless_platform/preview.h"
#include "render_geometry.h"  // the renderer's image-size rule (runtime/src; the module is built with the runtime)

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#include <GLES3/gl3.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

// The renderer declares its GLES 3 entry points weak (a GLES 2-only libGLESv2 lacks them), and a weak
// reference alone does not make the linker import Emscripten's: named here, they are, and on WebGL 2 the
// renderer takes its GLES 3 path (vertex arrays, 32-bit indices). WebGL 2 cannot map a buffer for reading
// (Emscripten emulates write-only mapping, only with FULL_ES3, which the module is built without): these two
// map nothing, so seam_renderer_capture_positions returns SEAM_ERROR_GL on the web.
extern "C" void* glMapBufferRange(GLenum, GLintptr, GLsizeiptr, GLbitfield) { return nullptr; }
extern "C" GLboolean glUnmapBuffer(GLenum) { return GL_FALSE; }
extern "C" EMSCRIPTEN_KEEPALIVE const void* const sw_gles3_entry_points[] = {
    reinterpret_cast<const void*>(&glBindVertexArray),     reinterpret_cast<const void*>(&glGenVertexArrays),
    reinterpret_cast<const void*>(&glDeleteVertexArrays),  reinterpret_cast<const void*>(&glTransformFeedbackVaryings),
    reinterpret_cast<const void*>(&glBeginTransformFeedback), reinterpret_cast<const void*>(&glEndTransformFeedback),
    reinterpret_cast<const void*>(&glBindBufferBase),      reinterpret_cast<const void*>(&glMapBufferRange),
    reinterpret_cast<const void*>(&glUnmapBuffer)};

namespace {

using seamless::platform::PreviewOptions;

char g_error[512];

void set_error(const char* what, const char* detail) {
    snprintf(g_error, sizeof g_error, "%s%s%s", what, detail && detail[0] ? ": " : "", detail ? detail : "");
}

struct Transition {
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
    seam_asset* asset = nullptr;
    seam_renderer* renderer = nullptr;
    seam_image_fit fit{};
    seamless::platform::TargetBox target{};
    PreviewOptions view;  // size, tilt, easing, stagger, background: what preview_camera reads
    seam_player player{};

    ~Transition() {
        if (context) {
            emscripten_webgl_make_context_current(context);
            seam_renderer_destroy(renderer);
            emscripten_webgl_destroy_context(context);
        }
        seam_asset_free(asset);
    }
};

bool make_current(Transition* t) {
    return t && emscripten_webgl_make_context_current(t->context) == EMSCRIPTEN_RESULT_SUCCESS;
}

}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE const char* sw_last_error(void) { return g_error; }

// Loads `size` bytes of a .seam (the caller's; the asset keeps its own copy); NULL with sw_last_error if they
// do not load. The host then decodes its IMAG image (seam_asset_image), checks it (sw_image_fits) and calls
// sw_create.
EMSCRIPTEN_KEEPALIVE seam_asset* sw_load(const uint8_t* data, uint32_t size) {
    g_error[0] = 0;
    seam_asset* asset = nullptr;
    seam_diagnostic d{};
    seam_load_options load{};
    const seam_result loaded = seam_asset_load_memory(data, size, &load, &asset, &d);
    if (loaded != SEAM_OK) set_error(seam_result_string(loaded), d.message);
    return asset;
}

// 1 when a decoded image of width x height may be the asset's texture: the renderer's rule (META's size, at
// most SEAM_MAX_IMAGE_PIXELS; GL_MAX_TEXTURE_SIZE is checked at sw_create, in the context). Else 0 with
// sw_last_error. The host asks before it copies the browser's decoded pixels anywhere.
EMSCRIPTEN_KEEPALIVE int32_t sw_image_fits(const seam_asset* asset, int32_t width, int32_t height) {
    g_error[0] = 0;
    seam_info info;
    seam_asset_get_info(asset, &info);
    seam_diagnostic d{};
    const seam_result r = seam_runtime::check_image_size(info, width, height, INT32_MAX, &d);
    if (r != SEAM_OK) set_error(seam_result_string(r), d.message);
    return r == SEAM_OK;
}

// Puts `asset` (sw_load's; the transition owns it from here, also when this fails) into a WebGL context on
// the canvas `selector` ("#id"): WebGL 2 (the renderer's GLES 3 path) unless webgl_version is 1 or the
// browser has none, then WebGL 1 (its GLES 2 path). rgba: NULL, or the IMAG image decoded by the browser,
// width * height RGBA8 texels, rows top first (seam_image_pixels; the module has no image decoder).
// flags: SEAM_RENDER_*; stagger_source 0 for none.
EMSCRIPTEN_KEEPALIVE Transition* sw_create(const char* selector, seam_asset* asset, const uint8_t* rgba, uint32_t width,
                                           uint32_t height, uint32_t flags, float crossfade_span, int32_t stagger_source,
                                           float stagger, float tilt, int32_t preserve_drawing_buffer,
                                           int32_t webgl_version) {
    g_error[0] = 0;
    Transition* t = new (std::nothrow) Transition;
    if (!t) {
        seam_asset_free(asset);
        return set_error("out of memory", nullptr), nullptr;
    }
    t->asset = asset;
    seam_diagnostic d{};
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_init_context_attributes(&attributes);
    attributes.majorVersion = webgl_version == 1 ? 1 : 2;
    attributes.minorVersion = 0;
    attributes.alpha = 1;
    attributes.depth = 1;
    attributes.antialias = 0;
    attributes.premultipliedAlpha = 0;
    attributes.preserveDrawingBuffer = preserve_drawing_buffer ? 1 : 0;
    t->context = emscripten_webgl_create_context(selector, &attributes);
    if (t->context <= 0 && attributes.majorVersion == 2) {
        attributes.majorVersion = 1;
        t->context = emscripten_webgl_create_context(selector, &attributes);
    }
    if (t->context <= 0) {
        t->context = 0;
        set_error("no WebGL context on", selector);
        delete t;
        return nullptr;
    }
    emscripten_webgl_make_context_current(t->context);
    std::vector<float> keys;
    if (stagger > 0 && stagger_source != 0) {
        seam_info info;
        seam_asset_get_info(t->asset, &info);
        keys.resize(info.vertex_count);
        seam_stagger_desc desc{};
        desc.source = stagger_source;
        for (int a = 0; a < 3; ++a) desc.point[a] = 0.5f * (info.bounds_min[a] + info.bounds_max[a]);
        const seam_result r = seam_stagger_keys(t->asset, &desc, keys.data(), &d);
        if (r != SEAM_OK) {
            set_error(seam_result_string(r), d.message);
            delete t;
            return nullptr;
        }
    }
    seam_renderer_options ro{};
    ro.flags = flags;
    ro.crossfade_span = crossfade_span;
    ro.stagger_keys = keys.empty() ? nullptr : keys.data();
    const seam_image_pixels pixels = {rgba, width, height};
    const seam_result created = seam_renderer_create_with_pixels(t->asset, &ro, rgba ? &pixels : nullptr, &t->renderer, &d);
    if (created != SEAM_OK) {
        set_error(seam_result_string(created), d.message);
        delete t;
        return nullptr;
    }
    seam_image_fit_compute(t->asset, &t->fit, nullptr);
    t->target = seamless::platform::target_box(t->asset);
    t->view.tilt = tilt;
    t->view.stagger = keys.empty() ? 0.0f : stagger;
    emscripten_get_canvas_element_size(selector, &t->view.width, &t->view.height);
    seam_player_init(&t->player, 1.0f, nullptr);
    seam_player_set_stagger(&t->player, t->view.stagger);
    return t;
}

EMSCRIPTEN_KEEPALIVE void sw_destroy(Transition* t) { delete t; }

// The WebGL version of the transition's context (1 or 2) and, in renderer_gles, the renderer's path (2 or 3).
EMSCRIPTEN_KEEPALIVE int32_t sw_webgl_version(const Transition* t, int32_t* renderer_gles) {
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_get_context_attributes(t->context, &attributes);
    if (renderer_gles) *renderer_gles = seam_renderer_gles_version(t->renderer);
    return attributes.majorVersion;
}

// Counts of the loaded asset: out[0..3] = vertices, triangles, image width, image height.
EMSCRIPTEN_KEEPALIVE void sw_info(const Transition* t, uint32_t* out) {
    seam_info info;
    seam_asset_get_info(t->asset, &info);
    out[0] = info.vertex_count;
    out[1] = info.triangle_count;
    out[2] = t->fit.image_width;
    out[3] = t->fit.image_height;
}

// The drawing buffer's size in pixels (the host sets the canvas' width and height first).
EMSCRIPTEN_KEEPALIVE void sw_resize(Transition* t, int32_t width, int32_t height) {
    t->view.width = width > 0 ? width : 1;
    t->view.height = height > 0 ? height : 1;
}

// kind: seam_easing_kind; the parameters as seam_easing's (clamped by the runtime).
EMSCRIPTEN_KEEPALIVE void sw_set_easing(Transition* t, int32_t kind, float p0, float p1, float p2, float p3) {
    seam_easing e{};
    e.kind = kind;
    e.params[0] = p0, e.params[1] = p1, e.params[2] = p2, e.params[3] = p3;
    t->player.easing = e;
    t->view.easing = e;
}

EMSCRIPTEN_KEEPALIVE void sw_set_background(Transition* t, int32_t r, int32_t g, int32_t b, int32_t a, int32_t contrast) {
    const uint8_t requested[4] = {static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b), static_cast<uint8_t>(a)};
    if (contrast)
        seamless::platform::preview_background(t->renderer, requested, t->view.background);
    else
        memcpy(t->view.background, requested, 4);
}

EMSCRIPTEN_KEEPALIVE void sw_play(Transition* t, int32_t direction, float duration) {
    t->player.duration = duration;
    seam_player_play(&t->player, direction);
}

EMSCRIPTEN_KEEPALIVE void sw_seek(Transition* t, float progress) { seam_player_seek(&t->player, progress); }
EMSCRIPTEN_KEEPALIVE float sw_progress(const Transition* t) { return t->player.progress; }
EMSCRIPTEN_KEEPALIVE int32_t sw_direction(const Transition* t) { return t->player.direction; }

// Moves the player by dt seconds; 1 while it still moves.
EMSCRIPTEN_KEEPALIVE int32_t sw_advance(Transition* t, float dt) { return seam_player_advance(&t->player, dt); }

// Draws the player's current frame into the canvas; 0 (with sw_last_error) if the context is lost.
EMSCRIPTEN_KEEPALIVE int32_t sw_draw(Transition* t) {
    if (!make_current(t)) return set_error("the WebGL context is lost", nullptr), 0;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, t->view.width, t->view.height);
    const uint8_t* bg = t->view.background;
    glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, bg[3] / 255.0f);
    glClearDepthf(1.0f);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const seam_frame frame = seam_player_frame(&t->player);
    const seam_camera camera = seamless::platform::preview_camera(t->fit, t->target, t->view, frame.progress);
    if (seam_renderer_draw(t->renderer, &frame, &camera) != SEAM_OK) return set_error("drawing failed", nullptr), 0;
    return 1;
}

}  // extern "C"
