// Exact frames through real Mesa EGL: SEAM_RENDER_CROSSFADE makes t = 0 the embedded image pixel for pixel
// whatever the matching, and fades it out over its span; NaN and infinite progress and stagger give the
// promised positions on the GPU (GLES 3 transform feedback) and the promised pixels on the GLES 2 path; the
// embedded image's size is checked against META and SEAM_MAX_IMAGE_PIXELS before it is decoded, and pixels
// the host decoded itself are the texture (seam_renderer_create_with_pixels); easings filled by hand and NULL
// arguments. Also the renderer's GL-free creation steps on their own
// (runtime/src/render_geometry.h).
#include "render_fixture.h"
#include "render_geometry.h"
#include "seam_samples.h"
#include "seam_test_assets.h"
#include "io/seam_writer.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace seamless::render_testing;
using seamless::bake::SeamContents;

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();
const float kGrey[4] = {0.3f, 0.3f, 0.3f, 1.0f};

constexpr int kSide = 64;

// An opaque 64 x 64 RGBA picture with a different colour in every pixel, as PNG bytes and as RGBA rows.
struct Picture {
    std::vector<uint8_t> png, rgba;
    Picture() {
        cv::Mat bgra(kSide, kSide, CV_8UC4);
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x)
                bgra.at<cv::Vec4b>(y, x) = cv::Vec4b(static_cast<uint8_t>((x * 7 + y * 13) % 256), static_cast<uint8_t>(y * 4),
                                                      static_cast<uint8_t>(x * 4), 255);
        EXPECT_TRUE(cv::imencode(".png", bgra, png));
        rgba.resize(static_cast<size_t>(kSide) * kSide * 4);
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) {
                const cv::Vec4b p = bgra.at<cv::Vec4b>(y, x);
                uint8_t* out = &rgba[(static_cast<size_t>(y) * kSide + x) * 4];
                out[0] = p[2], out[1] = p[1], out[2] = p[0], out[3] = p[3];
            }
    }
};

// Transitions whose flat state does not look like the image: (a) a quad covering only its left half,
// (b) a grid whose UVs are shuffled, so that the flat state is a jumble of the image's pieces.
SeamContents half_cover(const Picture& picture) {
    SeamContents c = seamless::testing::quad_contents();
    c.flat = {0, 0, 0, 0.5f, 0, 0, 0.5f, 1, 0, 0, 1, 0};
    c.uvs = {0, 1, 0.5f, 1, 0.5f, 0, 0, 0};
    c.image = picture.png;
    c.image_width = c.image_height = kSide;
    return c;
}

SeamContents shuffled(const Picture& picture) {
    SeamContents c = seamless::testing::grid_contents(6, 0.5f, 3, 2, kSide);
    std::srand(11);
    for (size_t i = c.uvs.size() / 2; i > 1; --i) {
        const size_t j = static_cast<size_t>(std::rand()) % i;
        std::swap(c.uvs[2 * (i - 1)], c.uvs[2 * j]);
        std::swap(c.uvs[2 * (i - 1) + 1], c.uvs[2 * j + 1]);
    }
    c.image = picture.png;
    return c;
}

struct Loaded {
    std::vector<uint8_t> bytes;
    seam_asset* asset = nullptr;
    explicit Loaded(const SeamContents& c) : bytes(seamless::bake::encode_seam(c)) {
        seam_diagnostic d;
        EXPECT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d), SEAM_OK) << d.message;
    }
    ~Loaded() { seam_asset_free(asset); }
};

seam_renderer* renderer(const seam_asset* asset, uint32_t flags, const float* keys = nullptr, float span = 0) {
    seam_renderer_options o{};
    o.flags = flags;
    o.stagger_keys = keys;
    o.crossfade_span = span;
    seam_renderer* r = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_renderer_create(asset, &o, &r, &d), SEAM_OK) << d.message;
    return r;
}

seam_camera straight_camera(const seam_asset* asset) {
    seam_image_fit fit;
    seam_image_fit_compute(asset, &fit, nullptr);
    seam_camera_desc desc{};
    seam_camera cam;
    seam_camera_make(&fit, &desc, &cam);
    return cam;
}

seam_frame frame_at(float progress, float stagger = 0, seam_easing easing = seam_easing_linear()) {
    seam_frame f{};
    f.progress = progress;
    f.stagger = stagger;
    f.easing = easing;
    return f;
}

int largest_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    int worst = 0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return a.size() == b.size() ? worst : 256;
}

class Crossfade : public RenderTest {};

TEST_F(Crossfade, ProgressZeroIsTheImagePixelForPixelWhateverTheMatching) {
    const Picture picture;
    for (const SeamContents& c : {half_cover(picture), shuffled(picture)}) {
        Loaded a(c);
        const seam_camera cam = straight_camera(a.asset);
        for (uint32_t path : {0u, static_cast<uint32_t>(SEAM_RENDER_FORCE_GLES2)}) {
            seam_renderer* plain = renderer(a.asset, path);
            seam_renderer* fading = renderer(a.asset, path | SEAM_RENDER_CROSSFADE);
            const std::vector<uint8_t> without = draw(plain, frame_at(0), cam, kSide, kSide, kGrey);
            const std::vector<uint8_t> with = draw(fading, frame_at(0), cam, kSide, kSide, kGrey);
            // Without the flag the flat state is not the image (the test can fail); with it, it is.
            EXPECT_GT(largest_difference(without, picture.rgba), 40) << "path " << path;
            EXPECT_LE(largest_difference(with, picture.rgba), 1) << "path " << path;
            // NaN progress counts as 0: the image again.
            EXPECT_EQ(draw(fading, frame_at(kNaN), cam, kSide, kSide, kGrey), with) << "path " << path;
            seam_renderer_destroy(plain);
            seam_renderer_destroy(fading);
        }
    }
}

TEST_F(Crossfade, TheImageFadesIntoTheMeshOverTheSpan) {
    const Picture picture;
    Loaded a(half_cover(picture));
    const seam_camera cam = straight_camera(a.asset);
    const float span = 0.3f;
    seam_renderer* plain = renderer(a.asset, 0);
    seam_renderer* fading = renderer(a.asset, SEAM_RENDER_CROSSFADE, nullptr, span);
    // Half-way through the span: half the image over the mesh's frame (8-bit blending rounds by <= 2).
    const std::vector<uint8_t> mesh = draw(plain, frame_at(span / 2), cam, kSide, kSide, kGrey);
    const std::vector<uint8_t> mixed = draw(fading, frame_at(span / 2), cam, kSide, kSide, kGrey);
    int worst = 0;
    for (size_t i = 0; i < mixed.size(); i += 4)
        for (int ch = 0; ch < 3; ++ch)
            worst = std::max(worst, std::abs(mixed[i + ch] - (picture.rgba[i + ch] + mesh[i + ch]) / 2));
    EXPECT_LE(worst, 2);
    // From the span on, exactly the frames without the flag.
    for (float progress : {span, 0.5f, 1.0f, kInf})
        EXPECT_EQ(draw(fading, frame_at(progress), cam, kSide, kSide, kGrey),
                  draw(plain, frame_at(progress), cam, kSide, kSide, kGrey))
            << progress;
    seam_renderer_destroy(plain);
    seam_renderer_destroy(fading);
}

TEST_F(Crossfade, WithoutAnImageTheFlagDoesNothing) {
    const Picture picture;
    SeamContents c = half_cover(picture);
    c.image.clear();
    Loaded a(c);
    const seam_camera cam = straight_camera(a.asset);
    seam_renderer* plain = renderer(a.asset, 0);
    seam_renderer* fading = renderer(a.asset, SEAM_RENDER_CROSSFADE);
    EXPECT_EQ(draw(fading, frame_at(0), cam, kSide, kSide, kGrey), draw(plain, frame_at(0), cam, kSide, kSide, kGrey));
    seam_renderer_destroy(plain);
    seam_renderer_destroy(fading);
}

class NonFiniteGpu : public RenderTest {};

// The GPU path (both the CPU-eased unstaggered uniform and the per-vertex shader easing) puts every vertex
// where the CPU path does, for NaN and infinite progress and stagger.
TEST_F(NonFiniteGpu, CapturedPositionsAreThePromisedOnes) {
    Loaded a(seamless::testing::grid_contents(12, 0.6f, 4, 3, kSide));
    seam_info info;
    seam_asset_get_info(a.asset, &info);
    const uint32_t m = info.vertex_count;
    std::vector<float> keys(m);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
    std::string error;
    auto target = seamless::platform::OffscreenTarget::create(16, 16, &error);
    ASSERT_TRUE(target) << error;
    seam_renderer* r = renderer(a.asset, SEAM_RENDER_SMOOTH_NORMALS, keys.data());
    ASSERT_EQ(seam_renderer_gles_version(r), 3);
    const float* flat = seam_asset_flat_positions(a.asset);
    const float* goal = seam_asset_target_positions(a.asset);
    for (const seam_easing& e : {seam_easing_linear(), seam_easing_smoothstep(), seam_easing_from_preset(SEAM_EASE_IN_OUT),
                                 seam_easing_spring(0.4f, 16.0f)})
        for (float progress : {kNaN, kInf, -kInf, 0.4f})
            for (float stagger : {kNaN, kInf, -kInf, 0.0f, 0.5f}) {
                const seam_frame f = frame_at(progress, stagger, e);
                std::vector<float> gpu(m * 3, kNaN), cpu(m * 3);
                ASSERT_EQ(seam_renderer_capture_positions(r, &f, gpu.data()), SEAM_OK);
                seam_interpolate(a.asset, &f, keys.data(), cpu.data());
                for (uint32_t i = 0; i < m * 3; ++i) {
                    ASSERT_TRUE(std::isfinite(gpu[i])) << progress << " " << stagger;
                    EXPECT_NEAR(gpu[i], cpu[i], 1e-5f) << progress << " " << stagger << " easing " << e.kind;
                    if (!(progress > 0)) {
                        EXPECT_EQ(gpu[i], flat[i]) << "progress " << progress << " is the flat state";
                    }
                    if (progress == kInf) {
                        EXPECT_EQ(gpu[i], goal[i]) << "progress +inf is the mesh";
                    }
                }
            }
    seam_renderer_destroy(r);
}

// The GLES 2 path (no capture): the frames of NaN and infinite values are the frames of their clamps.
TEST_F(NonFiniteGpu, Gles2FramesAreThoseOfTheClampedValues) {
    Loaded a(seamless::testing::grid_contents(12, 0.6f, 4, 3, kSide));
    seam_info info;
    seam_asset_get_info(a.asset, &info);
    std::vector<float> keys(info.vertex_count);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
    seam_renderer* r = renderer(a.asset, SEAM_RENDER_FORCE_GLES2, keys.data());
    ASSERT_EQ(seam_renderer_gles_version(r), 2);
    seam_image_fit fit;
    seam_image_fit_compute(a.asset, &fit, nullptr);
    seam_camera_desc cd{};
    cd.tilt = 0.5f;
    cd.zoom = 0.8f;
    seam_camera cam;
    seam_camera_make(&fit, &cd, &cam);
    const seam_easing e = seam_easing_smoothstep();
    auto frame = [&](float p, float s) { return draw(r, frame_at(p, s, e), cam, kSide, kSide, kGrey); };
    const std::vector<uint8_t> zero = frame(0, 0), one = frame(1, 0), half = frame(0.5f, 0.95f);
    EXPECT_NE(zero, one);
    for (float s : {kNaN, kInf, -kInf, 0.5f}) {
        EXPECT_EQ(frame(kNaN, s), zero) << s;
        EXPECT_EQ(frame(-kInf, s), zero) << s;
        EXPECT_EQ(frame(kInf, s), one) << s;
    }
    EXPECT_EQ(frame(0.5f, kInf), half);
    EXPECT_EQ(frame(0.5f, kNaN), frame(0.5f, 0));
    seam_renderer_destroy(r);
}

// Easings filled by hand (a spring {0, 0}, a bezier of NaN, an unknown kind, infinities): the shader gets
// the parameters seam_ease uses (easing_internal.h), so the GPU puts every vertex where the CPU path does,
// finite, on both the per-vertex (staggered) and the CPU-eased path. Before, the uniforms were the raw bits.
TEST_F(NonFiniteGpu, HandFilledEasingsGiveTheCpusFinitePositions) {
    Loaded a(seamless::testing::grid_contents(12, 0.6f, 4, 3, kSide));
    seam_info info;
    seam_asset_get_info(a.asset, &info);
    const uint32_t m = info.vertex_count;
    std::vector<float> keys(m);
    seam_stagger_desc desc{};
    desc.source = SEAM_STAGGER_HEIGHT;
    ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
    std::string error;
    auto target = seamless::platform::OffscreenTarget::create(16, 16, &error);
    ASSERT_TRUE(target) << error;
    seam_renderer* r = renderer(a.asset, SEAM_RENDER_SMOOTH_NORMALS, keys.data());
    ASSERT_EQ(seam_renderer_gles_version(r), 3);
    const float big = std::numeric_limits<float>::max();
    const seam_easing hostile[] = {
        {SEAM_EASING_SPRING, {0, 0, 0, 0}},          {SEAM_EASING_SPRING, {kNaN, kNaN, kNaN, kNaN}},
        {SEAM_EASING_SPRING, {-kInf, kInf, 0, 0}},   {SEAM_EASING_SPRING, {0.5f, big, 0, 0}},
        {SEAM_EASING_CUBIC_BEZIER, {kNaN, kNaN, kNaN, kNaN}}, {SEAM_EASING_CUBIC_BEZIER, {-1, big, 2, -kInf}},
        {SEAM_EASING_CUBIC_BEZIER, {0.5f, 1e30f, 0.5f, -1e30f}}, {99, {kNaN, kInf, 1, 2}}, {-5, {0, 0, 0, 0}}};
    for (const seam_easing& e : hostile)
        for (float progress : {0.2f, 0.5f, 0.8f})
            for (float stagger : {0.0f, 0.5f}) {
                const seam_frame f = frame_at(progress, stagger, e);
                std::vector<float> gpu(m * 3, kNaN), cpu(m * 3);
                ASSERT_EQ(seam_renderer_capture_positions(r, &f, gpu.data()), SEAM_OK);
                seam_interpolate(a.asset, &f, keys.data(), cpu.data());
                for (uint32_t i = 0; i < m * 3; ++i) {
                    ASSERT_TRUE(std::isfinite(cpu[i])) << "easing " << e.kind << " progress " << progress;
                    ASSERT_TRUE(std::isfinite(gpu[i])) << "easing " << e.kind << " progress " << progress;
                    ASSERT_NEAR(gpu[i], cpu[i], 1e-4f) << "easing " << e.kind << " " << e.params[0] << " " << e.params[1]
                                                       << " progress " << progress << " stagger " << stagger;
                }
            }
    seam_renderer_destroy(r);
}

// A caller's bugs at the renderer: NULL required pointers return SEAM_ERROR_INVALID_ARGUMENT (or the stated
// safe value) in this Release build, where the asserts were compiled out and the calls crashed.
TEST_F(NonFiniteGpu, NullArgumentsAreResults) {
    Loaded a(seamless::testing::quad_contents());
    seam_renderer* r = reinterpret_cast<seam_renderer*>(1);
    seam_diagnostic d;
    EXPECT_EQ(seam_renderer_create(nullptr, nullptr, &r, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(r, nullptr);
    EXPECT_STREQ(d.message, "seam_renderer_create: asset is NULL");
    EXPECT_EQ(seam_renderer_create(a.asset, nullptr, nullptr, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_renderer_create: out is NULL");
    r = renderer(a.asset, 0);
    ASSERT_NE(r, nullptr);
    const seam_frame f = frame_at(0.5f);
    const seam_camera cam = straight_camera(a.asset);
    std::vector<float> xyz(12);
    EXPECT_EQ(seam_renderer_draw(nullptr, &f, &cam), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(seam_renderer_draw(r, nullptr, &cam), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(seam_renderer_draw(r, &f, nullptr), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(seam_renderer_capture_positions(nullptr, &f, xyz.data()), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(seam_renderer_capture_positions(r, nullptr, xyz.data()), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(seam_renderer_capture_positions(r, &f, nullptr), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(seam_renderer_gles_version(nullptr), 0);
    float rgba[4] = {5, 5, 5, 5};
    seam_renderer_mesh_color(nullptr, rgba);
    for (float c : rgba) EXPECT_EQ(c, 0.0f);
    seam_renderer_mesh_color(r, nullptr);
    seam_renderer_destroy(nullptr);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    seam_renderer_destroy(r);
}

class EmbeddedImage : public RenderTest {};

// Counts the largest allocation made through the hook.
struct LargestAllocation {
    size_t largest = 0;
    static void* alloc(void* user, size_t size) {
        auto* self = static_cast<LargestAllocation*>(user);
        self->largest = std::max(self->largest, size);
        return std::malloc(size);
    }
    static void release(void*, void* p) { std::free(p); }
};

// A PNG signature and IHDR chunk of width x height (8-bit RGB), then IEND: what a decoder sizes itself by.
std::vector<uint8_t> png_header(uint32_t width, uint32_t height) {
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    const auto be32 = [&png](uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8) png.push_back(static_cast<uint8_t>(v >> shift));
    };
    const auto chunk = [&](const char* type, const std::vector<uint8_t>& data) {
        be32(static_cast<uint32_t>(data.size()));
        const size_t start = png.size();
        png.insert(png.end(), type, type + 4);
        png.insert(png.end(), data.begin(), data.end());
        be32(seam_crc32(0, png.data() + start, png.size() - start));
    };
    std::vector<uint8_t> ihdr;
    for (uint32_t v : {width, height})
        for (int shift = 24; shift >= 0; shift -= 8) ihdr.push_back(static_cast<uint8_t>(v >> shift));
    ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
    chunk("IHDR", ihdr);
    chunk("IEND", {});
    return png;
}

// A 1 MB-class attack in a few bytes: an IMAG PNG header of 16384 x 16384 pixels (1 GiB decoded) in a file
// whose META says 64 x 64. Refused from the header: nothing near the image's size is ever allocated.
TEST_F(EmbeddedImage, ASizeOtherThanMetasIsRefusedBeforeDecoding) {
    const Picture picture;
    for (const auto& [width, height] : {std::pair<int, int>{16384, 16384}, {64, 65}, {32, 64}}) {
        SeamContents c = half_cover(picture);
        c.image = png_header(static_cast<uint32_t>(width), static_cast<uint32_t>(height));
        Loaded a(c);
        LargestAllocation counter;
        const seam_allocator hooks = {&LargestAllocation::alloc, &LargestAllocation::release, &counter};
        seam_renderer_options o{};
        o.allocator = &hooks;
        seam_renderer* r = reinterpret_cast<seam_renderer*>(1);
        seam_diagnostic d;
        EXPECT_EQ(seam_renderer_create(a.asset, &o, &r, &d), SEAM_ERROR_IMAGE) << width << "x" << height;
        EXPECT_EQ(r, nullptr);
        const std::string expected = "IMAG section: the image is " + std::to_string(width) + "x" + std::to_string(height) +
                                     " but META says 64x64";
        EXPECT_EQ(std::string(d.message), expected);
        EXPECT_LT(counter.largest, static_cast<size_t>(1) << 20) << "no allocation for the pixels";
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
}

// A baseline JPEG of only its frame header (SOF0) declaring width x height, 3 components, then EOI.
std::vector<uint8_t> jpeg_header(uint16_t width, uint16_t height) {
    std::vector<uint8_t> j = {0xFF, 0xD8, 0xFF, 0xC0, 0x00, 0x11, 0x08};
    for (uint16_t v : {height, width}) {
        j.push_back(static_cast<uint8_t>(v >> 8));
        j.push_back(static_cast<uint8_t>(v & 0xFF));
    }
    j.insert(j.end(), {0x03, 0x01, 0x11, 0x00, 0x02, 0x11, 0x01, 0x03, 0x11, 0x01, 0xFF, 0xD9});
    return j;
}

// META agreeing with a 16384 x 16384 JPEG frame header (a file of a few hundred bytes): it fitted llvmpipe's
// GL_MAX_TEXTURE_SIZE of 16384 and stb_image's 16384 a side, so it was decoded (2.1 GB). Now refused from
// the header by SEAM_MAX_IMAGE_PIXELS, with nothing allocated for the pixels; so are 8192 x 8192 and
// 16384 x 1025 PNG headers, while 4096 x 4096 is within the limit (refused later only because its data
// does not decode).
TEST_F(EmbeddedImage, MorePixelsThanTheLimitAreRefusedBeforeDecoding) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    EXPECT_GE(max_size, 16384) << "this is the case where only the pixel limit protects";
    const Picture picture;
    struct Case {
        std::vector<uint8_t> image;
        uint32_t width, height;
    };
    const Case cases[] = {{jpeg_header(16384, 16384), 16384, 16384}, {png_header(8192, 8192), 8192, 8192},
                          {png_header(16384, 1025), 16384, 1025}};
    for (const Case& k : cases) {
        SeamContents c = half_cover(picture);
        c.image = k.image;
        c.image_width = k.width;
        c.image_height = k.height;
        Loaded a(c);
        LargestAllocation counter;
        const seam_allocator hooks = {&LargestAllocation::alloc, &LargestAllocation::release, &counter};
        seam_renderer_options o{};
        o.allocator = &hooks;
        seam_renderer* r = nullptr;
        seam_diagnostic d;
        EXPECT_EQ(seam_renderer_create(a.asset, &o, &r, &d), SEAM_ERROR_IMAGE) << k.width << "x" << k.height;
        EXPECT_EQ(r, nullptr);
        const unsigned long long pixels = static_cast<unsigned long long>(k.width) * k.height;
        EXPECT_EQ(std::string(d.message), "IMAG section: " + std::to_string(k.width) + "x" + std::to_string(k.height) + " is " +
                                              std::to_string(pixels) +
                                              " pixels, above the renderer's limit of 16777216 (SEAM_MAX_IMAGE_PIXELS)");
        EXPECT_LT(counter.largest, static_cast<size_t>(1) << 20) << "no allocation for the pixels";
    }
    seam_info info{};
    info.image_width = info.image_height = 4096;
    EXPECT_EQ(seam_runtime::check_image_size(info, 4096, 4096, 16384, nullptr), SEAM_OK);
    info.image_width = 4097;
    EXPECT_EQ(seam_runtime::check_image_size(info, 4097, 4096, 16384, nullptr), SEAM_ERROR_IMAGE);
}

// seam_renderer_create_with_pixels: the host's decoded pixels are the texture (not IMAG's, which it does
// not decode), checked against META as a header is; NULL pixels are seam_renderer_create.
TEST_F(EmbeddedImage, HostPixelsAreTheTexture) {
    const Picture picture;
    Loaded a(half_cover(picture));
    const seam_camera cam = straight_camera(a.asset);
    seam_renderer_options o{};
    o.flags = SEAM_RENDER_CROSSFADE;
    std::vector<uint8_t> inverted = picture.rgba;
    for (size_t i = 0; i < inverted.size(); ++i)
        if (i % 4 != 3) inverted[i] = static_cast<uint8_t>(255 - inverted[i]);
    seam_diagnostic d;
    for (uint32_t path : {0u, static_cast<uint32_t>(SEAM_RENDER_FORCE_GLES2)}) {
        o.flags = SEAM_RENDER_CROSSFADE | path;
        const seam_image_pixels host = {inverted.data(), kSide, kSide};
        seam_renderer* r = nullptr;
        ASSERT_EQ(seam_renderer_create_with_pixels(a.asset, &o, &host, &r, &d), SEAM_OK) << d.message;
        EXPECT_LE(largest_difference(draw(r, frame_at(0), cam, kSide, kSide, kGrey), inverted), 1) << "path " << path;
        seam_renderer_destroy(r);
        seam_renderer* decoded = renderer(a.asset, o.flags);
        ASSERT_EQ(seam_renderer_create_with_pixels(a.asset, &o, nullptr, &r, &d), SEAM_OK) << d.message;
        for (float t : {0.0f, 0.5f})
            EXPECT_EQ(draw(r, frame_at(t), cam, kSide, kSide, kGrey), draw(decoded, frame_at(t), cam, kSide, kSide, kGrey))
                << "path " << path << " progress " << t;
        seam_renderer_destroy(r);
        seam_renderer_destroy(decoded);
    }
    const seam_image_pixels narrow = {inverted.data(), kSide / 2, kSide};
    seam_renderer* r = reinterpret_cast<seam_renderer*>(1);
    EXPECT_EQ(seam_renderer_create_with_pixels(a.asset, &o, &narrow, &r, &d), SEAM_ERROR_IMAGE);
    EXPECT_EQ(r, nullptr);
    EXPECT_STREQ(d.message, "IMAG section: the image is 32x64 but META says 64x64");
    o.flags = SEAM_RENDER_NO_TEXTURE;
    EXPECT_EQ(seam_renderer_create_with_pixels(a.asset, &o, &narrow, &r, &d), SEAM_OK) << "ignored without a texture";
    seam_renderer_destroy(r);
    const seam_image_pixels missing = {nullptr, kSide, kSide};
    EXPECT_EQ(seam_renderer_create_with_pixels(a.asset, nullptr, &missing, &r, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_renderer_create_with_pixels: pixels->rgba is NULL");
    Loaded plain(seamless::testing::quad_contents());
    const seam_image_pixels host = {inverted.data(), kSide, kSide};
    EXPECT_EQ(seam_renderer_create_with_pixels(plain.asset, nullptr, &host, &r, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_renderer_create_with_pixels: pixels given for an asset without an IMAG section");
    EXPECT_EQ(seam_renderer_create_with_pixels(nullptr, nullptr, &host, &r, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "seam_renderer_create_with_pixels: asset is NULL");
    EXPECT_EQ(seam_renderer_create_with_pixels(a.asset, nullptr, &host, nullptr, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// ---- the GL-free creation steps (render_geometry.h) ----

TEST(RenderSteps, PlanRules) {
    seam_info info{};
    info.vertex_count = 70000;
    info.triangle_count = 0;
    seam_runtime::RenderPlan plan;
    seam_diagnostic d;
    EXPECT_EQ(seam_runtime::plan_render_geometry(info, false, true, &plan, &d), SEAM_ERROR_INVALID_ARGUMENT);
    EXPECT_STREQ(d.message, "renderer: the asset has no triangles (TRIS is empty)");
    info.triangle_count = 1u << 25;  // the format's cap: 3 * 2^25 flat-normal vertices still fit GL
    ASSERT_EQ(seam_runtime::plan_render_geometry(info, false, false, &plan, &d), SEAM_OK);
    EXPECT_EQ(plan.render_vertices, 3u << 25);
    EXPECT_EQ(plan.vertex_bytes, (3ull << 25) * 48);
    EXPECT_EQ(plan.index_count, 0u);
    // Smooth normals over more than 65,536 vertices need 32-bit indices.
    EXPECT_EQ(seam_runtime::plan_render_geometry(info, true, false, &plan, &d), SEAM_ERROR_LIMIT);
    EXPECT_NE(std::string(d.message).find("need 32-bit indices"), std::string::npos);
    ASSERT_EQ(seam_runtime::plan_render_geometry(info, true, true, &plan, &d), SEAM_OK);
    EXPECT_TRUE(plan.wide_indices);
    EXPECT_EQ(plan.index_bytes, (3ull << 25) * 4);
    info.vertex_count = 65536;
    ASSERT_EQ(seam_runtime::plan_render_geometry(info, true, false, &plan, &d), SEAM_OK);
    EXPECT_FALSE(plan.wide_indices);
    EXPECT_EQ(plan.index_bytes, (3ull << 25) * 2);
}

TEST(RenderSteps, VerticesAreBuiltPerTriangleOrPerVertexWithClampedKeys) {
    Loaded a(seamless::testing::quad_contents());
    seam_info info;
    seam_asset_get_info(a.asset, &info);
    const std::vector<float> keys = {kNaN, 2.0f, -1.0f, 0.25f};
    for (bool smooth : {false, true}) {
        seam_runtime::RenderPlan plan;
        ASSERT_EQ(seam_runtime::plan_render_geometry(info, smooth, true, &plan, nullptr), SEAM_OK);
        std::vector<seam_runtime::RenderVertex> vertices(plan.render_vertices);
        std::vector<uint32_t> source(smooth ? 0 : plan.render_vertices);
        std::vector<float> scratch(smooth ? info.vertex_count * 3 : 0);
        seam_runtime::build_render_vertices(a.asset, keys.data(), plan, vertices.data(), smooth ? nullptr : source.data(),
                                            smooth ? scratch.data() : nullptr);
        EXPECT_EQ(vertices.size(), smooth ? 4u : 6u);
        for (size_t j = 0; j < vertices.size(); ++j) {
            const uint32_t i = smooth ? static_cast<uint32_t>(j) : source[j];
            if (!smooth) {
                EXPECT_EQ(i, seam_asset_indices(a.asset)[j]);
            }
            EXPECT_EQ(vertices[j].flat[0], seam_asset_flat_positions(a.asset)[i * 3]);
            EXPECT_EQ(vertices[j].target[2], seam_asset_target_positions(a.asset)[i * 3 + 2]);
            EXPECT_EQ(vertices[j].uv[1], seam_asset_uvs(a.asset)[i * 2 + 1]);
            const float expected_key[4] = {0.0f, 1.0f, 0.0f, 0.25f};
            EXPECT_EQ(vertices[j].key, expected_key[i]) << "keys clamped to [0, 1], NaN to 0";
            const float* n = vertices[j].normal;
            EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-6f);
        }
        if (smooth) {
            std::vector<uint16_t> indices(plan.index_count);
            seam_runtime::build_render_indices(a.asset, plan, indices.data());
            for (uint32_t k = 0; k < plan.index_count; ++k) EXPECT_EQ(indices[k], seam_asset_indices(a.asset)[k]);
        }
    }
}

TEST(RenderSteps, ImageSizeRulesAndTheFade) {
    seam_info info{};
    info.image_width = 64;
    info.image_height = 32;
    seam_diagnostic d;
    EXPECT_EQ(seam_runtime::check_image_size(info, 64, 32, 4096, &d), SEAM_OK);
    EXPECT_EQ(seam_runtime::check_image_size(info, 32, 64, 4096, &d), SEAM_ERROR_IMAGE);
    EXPECT_STREQ(d.message, "IMAG section: the image is 32x64 but META says 64x32");
    info.image_width = info.image_height = 8192;
    EXPECT_EQ(seam_runtime::check_image_size(info, 8192, 8192, 4096, &d), SEAM_ERROR_IMAGE);
    EXPECT_STREQ(d.message, "IMAG section: 8192x8192 exceeds GL_MAX_TEXTURE_SIZE 4096");
    EXPECT_EQ(seam_runtime::crossfade_opacity(0, 0.4f), 1.0f);
    EXPECT_EQ(seam_runtime::crossfade_opacity(0.1f, 0.4f), 0.75f);
    EXPECT_EQ(seam_runtime::crossfade_opacity(0.4f, 0.4f), 0.0f);
    EXPECT_EQ(seam_runtime::crossfade_opacity(kNaN, 0.4f), 1.0f);
    EXPECT_EQ(seam_runtime::crossfade_opacity(kInf, 0.4f), 0.0f);
    EXPECT_EQ(seam_runtime::crossfade_opacity(0.1f, 0), 0.5f) << "span 0: the default 0.2";
    EXPECT_EQ(seam_runtime::crossfade_opacity(0.1f, kNaN), 0.5f);
}

TEST(RenderSteps, TheImageQuadIsTheImagesRectangleInMeshSpace) {
    const Picture picture;
    Loaded a(half_cover(picture));  // flat x in [0, 0.5] over u in [0, 0.5]: the image spans x, y in [0, 1]
    seam_image_fit fit;
    seam_image_fit_compute(a.asset, &fit, nullptr);
    float corners[4][3];
    seam_runtime::image_quad_corners(fit, corners);
    const float expected[4][3] = {{0, 1, 0}, {1, 1, 0}, {1, 0, 0}, {0, 0, 0}};  // UV (0,0) (1,0) (1,1) (0,1)
    for (int k = 0; k < 4; ++k)
        for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(corners[k][axis], expected[k][axis], 1e-6f) << k << " " << axis;
}

}  // namespace
