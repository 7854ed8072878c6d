/* consumer.c: loads a baked .seam and draws its t = 0 frame headless (EGL pbuffer on Mesa), then checks
 * that the frame shows the image: the Cross's centre is its shape colour, a corner its background.
 *   consumer FILE.seam     exit 0 when the frame is right, 1 otherwise (with a message) */
#define _POSIX_C_SOURCE 200112L /* setenv */
#include "seamless/seamless.h"

#include <EGL/egl.h>
#include <GLES3/gl3.h>

#include <stdio.h>
#include <stdlib.h>

enum { kSize = 128 };

static int fail(const char* what) {
    fprintf(stderr, "consumer: %s (EGL 0x%04x, GL 0x%04x)\n", what, (unsigned)eglGetError(), (unsigned)glGetError());
    return 1;
}

static int near(const unsigned char* px, int r, int g, int b) {
    return abs(px[0] - r) <= 24 && abs(px[1] - g) <= 24 && abs(px[2] - b) <= 24;
}

int main(int argc, char** argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s FILE.seam\n", argv[0]); return 2; }
    printf("seamless %u (header %u), format %d.%d\n", seam_version(), SEAM_VERSION, SEAM_FORMAT_VERSION_MAJOR,
           SEAM_FORMAT_VERSION_MINOR);
    if (seam_version() != SEAM_VERSION) return fail("the linked library is not the header's version");

    seam_asset* asset = NULL;
    seam_diagnostic d;
    if (seam_asset_load_file(argv[1], NULL, &asset, &d) != SEAM_OK) { fprintf(stderr, "%s\n", d.message); return 1; }

    setenv("EGL_PLATFORM", "surfaceless", 0); /* headless Mesa: pbuffers without a window system */
    EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, NULL, NULL)) return fail("eglInitialize");
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT,
                                        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count < 1) return fail("eglChooseConfig");
    const EGLint pbuffer_attributes[] = {EGL_WIDTH, kSize, EGL_HEIGHT, kSize, EGL_NONE};
    EGLSurface surface = eglCreatePbufferSurface(display, config, pbuffer_attributes);
    eglBindAPI(EGL_OPENGL_ES_API);
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
    if (surface == EGL_NO_SURFACE || context == EGL_NO_CONTEXT || !eglMakeCurrent(display, surface, surface, context))
        return fail("EGL context");

    seam_renderer* renderer = NULL;
    if (seam_renderer_create(asset, NULL, &renderer, &d) != SEAM_OK) { fprintf(stderr, "%s\n", d.message); return 1; }
    seam_image_fit fit;
    seam_camera camera;
    if (seam_image_fit_compute(asset, &fit, &d) != SEAM_OK) { fprintf(stderr, "%s\n", d.message); return 1; }
    seam_camera_make(&fit, NULL, &camera); /* t = 0 covers the viewport as the image would */

    glViewport(0, 0, kSize, kSize);
    glClearColor(1, 0, 1, 1); /* magenta: never a colour of the image */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    seam_frame frame = {0};
    frame.progress = 0.0f;
    frame.easing = seam_easing_spring(0.6f, 12.0f);
    if (seam_renderer_draw(renderer, &frame, &camera) != SEAM_OK) return fail("seam_renderer_draw");
    static unsigned char pixels[kSize * kSize * 4];
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    if (glGetError() != GL_NO_ERROR) return fail("glReadPixels");

    const unsigned char* centre = pixels + ((kSize / 2) * kSize + kSize / 2) * 4;
    const unsigned char* corner = pixels + ((kSize / 16) * kSize + kSize / 16) * 4;
    printf("t = 0: centre %d %d %d, corner %d %d %d\n", centre[0], centre[1], centre[2], corner[0], corner[1], corner[2]);
    const int ok = near(centre, 200, 90, 40) && (near(corner, 245, 245, 245) || near(corner, 255, 0, 255));
    seam_renderer_destroy(renderer);
    seam_asset_free(asset);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    eglDestroySurface(display, surface);
    eglTerminate(display);
    if (!ok) return fail("the t = 0 frame does not show the Cross");
    printf("consumer: the t = 0 frame shows the image\n");
    return 0;
}
