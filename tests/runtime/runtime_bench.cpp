// runtime_bench: measures the GLES renderer's per-draw costs for docs/BENCHMARKS.md (not a test; no timing
// is asserted anywhere) through headless EGL. A grid mesh of N x N vertices (default 1024 x 1024) is
// encoded with the .seam writer, loaded, and drawn. The CPU costs are runtime_cpu_bench's.
//   build/tests/runtime/runtime_bench [N]
#include "io/seam_writer.h"
#include "seam_samples.h"
#include "seamless/seamless.h"
#include "seamless_platform/headless_gl.h"

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

double seconds_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best of `repeats` runs of `frames` calls of f(frame), in seconds per call.
template <class F>
double best_per_call(int repeats, int frames, F f) {
    double best = 1e30;
    for (int r = 0; r < repeats; ++r) {
        const double start = seconds_now();
        for (int i = 0; i < frames; ++i) f(i);
        best = std::min(best, (seconds_now() - start) / frames);
    }
    return best;
}


// An n x n grid: flat z = 0, target a height field; UVs across the image.
seam_asset* make_grid(int n) {
    const seamless::bake::SeamContents c = seamless::testing::grid_contents(n, 0.5f, 6.28f, 6.28f, 256);
    const std::vector<uint8_t> bytes = seamless::bake::encode_seam(c);
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    if (seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d) != SEAM_OK) {
        fprintf(stderr, "%s\n", d.message);
        return nullptr;
    }
    return asset;
}

}  // namespace

int main(int argc, char** argv) {
    setvbuf(stdout, nullptr, _IOLBF, 0);
    const int n = argc > 1 ? std::max(2, atoi(argv[1])) : 1024;
    seam_asset* asset = make_grid(n);
    if (!asset) return 1;
    const size_t m = static_cast<size_t>(n) * n;
    printf("mesh: %zu vertices\n", m);
    double s = 0;

    std::string error;
    auto context = seamless::platform::HeadlessContext::create(&error);
    if (!context) {
        fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    auto target = seamless::platform::OffscreenTarget::create(512, 512, &error);
    seam_diagnostic d;
    // Per-draw overhead of the renderer itself, on an 8 x 8 grid (so that llvmpipe's software vertex and
    // pixel work, which a GPU does, hardly counts); then a whole frame of the big grid on llvmpipe.
    seam_asset* small = make_grid(8);
    for (int pass = 0; pass < 3; ++pass) {
        seam_asset* which = pass < 2 ? small : asset;
        const uint32_t flags = pass == 1 ? static_cast<uint32_t>(SEAM_RENDER_NO_STATE_RESTORE) : 0u;
        seam_image_fit fit;
        seam_image_fit_compute(which, &fit, nullptr);
        seam_camera cam;
        seam_camera_make(&fit, nullptr, &cam);
        seam_renderer* r = nullptr;
        seam_renderer_options o{};
        o.flags = flags;
        if (seam_renderer_create(which, &o, &r, &d) != SEAM_OK) {
            fprintf(stderr, "%s\n", d.message);
            return 1;
        }
        seam_frame g{};
        g.progress = 0.5f;
        g.easing = seam_easing_from_preset(SEAM_EASE);
        if (pass < 2) {
            s = best_per_call(5, 200, [&](int) { seam_renderer_draw(r, &g, &cam); });
            glFinish();
            printf("seam_renderer_draw call, 8x8 grid (%s): %.2f us\n",
                   flags ? "SEAM_RENDER_NO_STATE_RESTORE" : "with state save/restore", s * 1e6);
        } else {
            s = best_per_call(2, 3, [&](int) {
                seam_renderer_draw(r, &g, &cam);
                glFinish();
            });
            printf("seam_renderer_draw + glFinish, %zu vertices, 512x512, %s: %.2f ms per frame\n", m,
                   context->renderer().c_str(), s * 1e3);
        }
        seam_renderer_destroy(r);
    }
    seam_asset_free(small);
    seam_asset_free(asset);
    return 0;
}
