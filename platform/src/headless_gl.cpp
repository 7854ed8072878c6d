// headless_gl.cpp: HeadlessContext and OffscreenTarget (headless_gl.h).
#include "seamless_platform/headless_gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <cstdlib>
#include <cstring>

namespace seamless::platform {
namespace {

bool has_token(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = strlen(name);
    for (const char* p = strstr(list, name); p; p = strstr(p + n, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

std::string egl_error(const char* what) {
    char buffer[96];
    snprintf(buffer, sizeof buffer, "%s failed (EGL error 0x%04x)", what, static_cast<unsigned>(eglGetError()));
    return buffer;
}

void set_error(std::string* error, const std::string& message) {
    if (error) *error = message;
}

// An initialised EGL display: Mesa's surfaceless platform when asked for and offered, else the default
// display; EGL_NO_DISPLAY when neither initialises. *platform names the one used, *attempts what failed.
EGLDisplay open_display(const ContextOptions& options, std::string* platform, std::string* attempts) {
    EGLDisplay display = EGL_NO_DISPLAY;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!options.try_surfaceless) {
        *attempts += "surfaceless platform not tried; ";
    } else if (has_token(client, "EGL_MESA_platform_surfaceless")) {
        auto get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (get_platform_display) display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display != EGL_NO_DISPLAY && !eglInitialize(display, nullptr, nullptr)) {
            *attempts += egl_error("surfaceless eglInitialize") + "; ";
            display = EGL_NO_DISPLAY;
        }
        if (display != EGL_NO_DISPLAY) *platform = "surfaceless";
    } else {
        *attempts += "no EGL_MESA_platform_surfaceless; ";
    }
    if (display != EGL_NO_DISPLAY) return display;
    // Headless machines have no X11/Wayland display for Mesa to default to; its surfaceless platform still
    // offers pbuffers. A caller's own EGL_PLATFORM is kept.
    setenv("EGL_PLATFORM", "surfaceless", 0);
    display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) {
        *attempts += egl_error("default display eglInitialize");
        return EGL_NO_DISPLAY;
    }
    *platform = "default display";
    return display;
}

// A GLES `major` context made current, with a 1 x 1 pbuffer unless the display takes a surfaceless one;
// false, with what failed added to *attempts, and nothing left behind, if it cannot be had.
bool make_current_context(EGLDisplay display, int major, bool surfaceless_ok, const char* display_extensions,
                          EGLContext* out_context, EGLSurface* out_surface, std::string* attempts) {
    const EGLint renderable = major >= 3 ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_ES2_BIT;
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, renderable,
                                        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count < 1) {
        config = nullptr;
        if (!(surfaceless_ok && has_token(display_extensions, "EGL_KHR_no_config_context"))) {
            *attempts += "no pbuffer config for GLES " + std::to_string(major) + "; ";
            return false;
        }
    }
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, major, EGL_NONE};
    EGLContext context = eglCreateContext(display, config ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attributes);
    if (context == EGL_NO_CONTEXT) {
        *attempts += egl_error(("eglCreateContext(GLES " + std::to_string(major) + ")").c_str()) + "; ";
        return false;
    }
    EGLSurface surface = EGL_NO_SURFACE;
    if (!surfaceless_ok) {
        if (!config) {
            eglDestroyContext(display, context);
            return false;
        }
        const EGLint pbuffer_attributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        surface = eglCreatePbufferSurface(display, config, pbuffer_attributes);
        if (surface == EGL_NO_SURFACE) {
            *attempts += egl_error("eglCreatePbufferSurface") + "; ";
            eglDestroyContext(display, context);
            return false;
        }
    }
    if (!eglMakeCurrent(display, surface, surface, context)) {
        *attempts += egl_error("eglMakeCurrent") + "; ";
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        eglDestroyContext(display, context);
        return false;
    }
    *out_context = context;
    *out_surface = surface;
    return true;
}

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create(const ContextOptions& options, std::string* error) {
    std::unique_ptr<HeadlessContext> c(new HeadlessContext());
    std::string attempts;
    const EGLDisplay display = open_display(options, &c->platform_, &attempts);
    if (display == EGL_NO_DISPLAY) {
        set_error(error, "headless EGL: " + attempts);
        return nullptr;
    }
    c->display_ = display;
    if (!eglBindAPI(EGL_OPENGL_ES_API)) {
        set_error(error, "headless EGL: " + egl_error("eglBindAPI(GLES)"));
        return nullptr;
    }
    const char* display_extensions = eglQueryString(display, EGL_EXTENSIONS);
    const bool surfaceless_ok = c->platform_ == "surfaceless" && has_token(display_extensions, "EGL_KHR_surfaceless_context");
    for (int major = options.gles_major >= 3 ? 3 : 2; major >= 2 && !c->context_; --major) {
        EGLContext context = EGL_NO_CONTEXT;
        EGLSurface surface = EGL_NO_SURFACE;
        if (!make_current_context(display, major, surfaceless_ok, display_extensions, &context, &surface, &attempts)) continue;
        c->context_ = context;
        c->surface_ = surface;
        c->gles_major_ = major;
    }
    if (!c->context_) {
        set_error(error, "headless EGL (" + c->platform_ + "): no GLES context: " + attempts);
        return nullptr;
    }
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    c->version_ = version ? version : "";
    c->renderer_ = renderer ? renderer : "";
    return c;
}

HeadlessContext::~HeadlessContext() {
    // The display is not terminated: EGL displays are per process, and another context may still use it.
    if (!display_) return;
    if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_) eglDestroySurface(display_, surface_);
    if (context_) eglDestroyContext(display_, context_);
}

bool HeadlessContext::make_current() {
    return eglMakeCurrent(display_, surface_ ? surface_ : EGL_NO_SURFACE, surface_ ? surface_ : EGL_NO_SURFACE, context_) ==
           EGL_TRUE;
}

std::unique_ptr<OffscreenTarget> OffscreenTarget::create(int width, int height, std::string* error) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width < 1 || height < 1 || width > max_size || height > max_size) {
        set_error(error, "offscreen target: " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(max_size));
        return nullptr;
    }
    std::unique_ptr<OffscreenTarget> t(new OffscreenTarget());
    t->width_ = width;
    t->height_ = height;
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const bool gles3 = version && strstr(version, "OpenGL ES 3") != nullptr;
    glGenFramebuffers(1, &t->framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, t->framebuffer_);
    glGenRenderbuffers(1, &t->colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, t->colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, gles3 ? GL_RGBA8 : GL_RGBA4, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t->colour_);
    glGenRenderbuffers(1, &t->depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, t->depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, gles3 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT16, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t->depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char buffer[64];
        snprintf(buffer, sizeof buffer, "offscreen target: framebuffer incomplete (0x%04x)", status);
        set_error(error, buffer);
        return nullptr;
    }
    t->bind();
    return t;
}

OffscreenTarget::~OffscreenTarget() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (colour_) glDeleteRenderbuffers(1, &colour_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width_, height_);
}

void OffscreenTarget::clear(float r, float g, float b, float a) const {
    bind();
    glClearColor(r, g, b, a);
    glClearDepthf(1.0f);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void OffscreenTarget::read_rgba(std::vector<uint8_t>* out) const {
    bind();
    const size_t row = static_cast<size_t>(width_) * 4;
    std::vector<uint8_t> bottom_up(row * static_cast<size_t>(height_));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    out->resize(bottom_up.size());
    for (int y = 0; y < height_; ++y)
        memcpy(out->data() + static_cast<size_t>(y) * row, bottom_up.data() + static_cast<size_t>(height_ - 1 - y) * row, row);
}

}  // namespace seamless::platform
