// No allocation per frame: malloc, calloc, realloc and free are interposed in this executable (they
// forward to glibc's __libc_* functions) and counted while 10,000 frames of playback and CPU
// interpolation run. Separate from the other suites so that the interposition touches nothing else.
#include "seam_test_assets.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <vector>

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_calls{0};
void note() {
    if (g_counting.load(std::memory_order_relaxed)) g_calls.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
    note();
    return __libc_malloc(n);
}
void* calloc(size_t a, size_t b) {
    note();
    return __libc_calloc(a, b);
}
void* realloc(void* p, size_t n) {
    note();
    return __libc_realloc(p, n);
}
void free(void* p) {
    if (p) note();
    __libc_free(p);
}
}

namespace {

TEST(NoAllocation, TheCounterSeesAllocations) {
    g_calls = 0;
    g_counting = true;
    void* volatile p = malloc(64);
    free(p);
    std::vector<int>* v = new std::vector<int>(100);
    delete v;
    g_counting = false;
    EXPECT_GE(g_calls.load(), 4) << "malloc, free, and operator new/delete (which call malloc) are all seen";
}

TEST(NoAllocation, PlaybackAndCpuInterpolationAllocateNothingPerFrame) {
    using namespace seamless::rt_testing;
    const std::vector<uint8_t> bytes = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
    seam_info info;
    seam_asset_get_info(asset, &info);
    // Set-up: allocates (once).
    std::vector<float> positions(info.vertex_count * 3), keys(info.vertex_count);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(asset, &desc, keys.data(), nullptr), SEAM_OK);
    const seam_easing easings[] = {seam_easing_linear(), seam_easing_from_preset(SEAM_EASE),
                                   seam_easing_spring(0.4f, 18.0f)};
    seam_player players[3];
    for (int k = 0; k < 3; ++k) {
        seam_player_init(&players[k], 0.3f + 0.1f * k, &easings[k]);
        seam_player_set_stagger(&players[k], k == 2 ? 0.5f : 0.0f);
    }
    seam_image_fit fit;
    seam_image_fit_compute(asset, &fit, nullptr);

    g_calls = 0;
    g_counting = true;
    float checksum = 0;
    for (int frame = 0; frame < 10000; ++frame) {
        for (int k = 0; k < 3; ++k) {
            seam_player& p = players[k];
            if (frame % 40 == 0) seam_player_play(&p, SEAM_FORWARD);
            if (frame % 40 == 25) seam_player_play(&p, SEAM_REVERSE);  // interruptions
            seam_player_advance(&p, 1.0f / 60.0f);
            const seam_frame f = seam_player_frame(&p);
            seam_interpolate(asset, &f, k == 2 ? keys.data() : nullptr, positions.data());
            seam_camera_desc cd{};
            cd.tilt = 0.5f * seam_player_value(&p);
            cd.zoom = seam_camera_fit_zoom(&fit, &cd, nullptr, nullptr);
            float centred_zoom, pan[2];
            seam_camera_fit_centred(&fit, &cd, nullptr, nullptr, &centred_zoom, pan);
            seam_camera cam;
            seam_camera_make(&fit, &cd, &cam);
            seam_camera_pan(&cam, pan[0], pan[1]);
            checksum += positions[5] + cam.view_projection[5];
        }
    }
    g_counting = false;
    EXPECT_EQ(g_calls.load(), 0) << "allocations during 30,000 player frames";
    EXPECT_TRUE(checksum == checksum);
    seam_asset_free(asset);
}

}  // namespace
