// Render tests of the GLES path (seamless.h, seam_renderer_*) through real Mesa EGL (llvmpipe):
// t = 1 against an independent rendering of the OBJ, t = 0 against the image, GPU positions against the
// CPU path, two-sided lighting, determinism, the GLES 2 path, the GL state contract, and bad files.
#include "prism_case.h"
#include "seam_samples.h"
#include "baked_seam.h"
#include "render_fixture.h"
#include "seam_test_assets.h"
#include "test_dir.h"
#include "io/seam_writer.h"
#include "render_geometry.h"
#include "seamless/seamless.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace {

using namespace seamless::render_testing;
using seamless::rt_testing::cross_mesh;
using seamless::rt_testing::cross_obj;
using seamless::rt_testing::cross_png;
using seamless::rt_testing::ideal_prism_seam;
using seamless::rt_testing::IdealSeamOptions;

const float kWhite[4] = {1, 1, 1, 1};
const float kBlack[4] = {0, 0, 0, 0};

struct Asset {
    std::vector<uint8_t> bytes;
    seam_asset* asset = nullptr;
    seam_info info{};
    seamless::testing::PrismMesh mesh;
    Asset(const std::string& png, const seamless::testing::PrismMesh& prism, int size,
          const IdealSeamOptions& o = IdealSeamOptions())
        : mesh(prism) {
        bytes = ideal_prism_seam(png, mesh, size, o);
        load();
    }
    // Baked by the real pipeline (seamless::bake::bake) into `seam_path`.
    Asset(const std::string& png, const std::string& obj, const std::string& seam_path) {
        bytes = seamless::render_testing::baked_seam(png, obj, seam_path);
        load();
    }
    void load() {
        seam_diagnostic d;
        EXPECT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d), SEAM_OK) << d.message;
        seam_asset_get_info(asset, &info);
    }
    ~Asset() { seam_asset_free(asset); }
};

seam_renderer* make_renderer(const seam_asset* asset, uint32_t flags = 0, const float* keys = nullptr) {
    seam_renderer_options o{};
    o.flags = flags;
    o.stagger_keys = keys;
    seam_renderer* r = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_renderer_create(asset, &o, &r, &d), SEAM_OK) << d.message;
    return r;
}

seam_camera camera_for(const seam_asset* asset, float tilt, float zoom, bool perspective = false) {
    seam_image_fit fit;
    seam_image_fit_compute(asset, &fit, nullptr);
    seam_camera_desc desc{};
    desc.tilt = tilt;
    desc.zoom = zoom;
    desc.perspective = perspective;
    seam_camera cam;
    seam_camera_make(&fit, &desc, &cam);
    return cam;
}

seam_frame frame_at(float progress, seam_easing easing = seam_easing_linear(), float stagger = 0) {
    seam_frame f{};
    f.progress = progress;
    f.easing = easing;
    f.stagger = stagger;
    return f;
}

// ---- an independent reference: the OBJ drawn directly with its own program and flat normals ----
const char* kReferenceVs = R"(#version 100
attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_view_projection;
varying vec3 v_normal;
void main() { v_normal = a_normal; gl_Position = u_view_projection * vec4(a_position, 1.0); }
)";
const char* kReferenceFs = R"(#version 100
precision highp float;
uniform vec3 u_light;
uniform vec4 u_color;
uniform float u_ambient;
varying vec3 v_normal;
void main() {
    vec3 n = normalize(v_normal);
    gl_FragColor = vec4(u_color.rgb * (u_ambient + (1.0 - u_ambient) * max(dot(n, u_light), 0.0)), u_color.a);
}
)";

GLuint compile_reference() {
    auto shader = [](GLenum kind, const char* src) {
        GLuint s = glCreateShader(kind);
        glShaderSource(s, 1, &src, nullptr);
        glCompileShader(s);
        return s;
    };
    GLuint p = glCreateProgram();
    glAttachShader(p, shader(GL_VERTEX_SHADER, kReferenceVs));
    glAttachShader(p, shader(GL_FRAGMENT_SHADER, kReferenceFs));
    glBindAttribLocation(p, 0, "a_position");
    glBindAttribLocation(p, 1, "a_normal");
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    EXPECT_TRUE(ok);
    return p;
}

std::vector<uint8_t> draw_reference(const seamless::testing::PrismMesh& mesh, const seam_camera& cam, int w, int h) {
    std::vector<float> data;  // position, normal per triangle corner; normals in double
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const double* a = &mesh.positions[mesh.indices[t * 3] * 3];
        const double* b = &mesh.positions[mesh.indices[t * 3 + 1] * 3];
        const double* c = &mesh.positions[mesh.indices[t * 3 + 2] * 3];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (double& x : n) x = len > 0 ? x / len : 0;
        if (len == 0) n[2] = 1;
        for (int k = 0; k < 3; ++k) {
            const double* p = &mesh.positions[mesh.indices[t * 3 + k] * 3];
            for (int i = 0; i < 3; ++i) data.push_back(static_cast<float>(p[i]));
            for (int i = 0; i < 3; ++i) data.push_back(static_cast<float>(n[i]));
        }
    }
    std::string error;
    auto target = seamless::platform::OffscreenTarget::create(w, h, &error);
    target->clear(1, 1, 1, 1);
    const GLuint program = compile_reference();
    GLuint vbo = 0;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "u_view_projection"), 1, GL_FALSE, cam.view_projection);
    glUniform3fv(glGetUniformLocation(program, "u_light"), 1, cam.light_dir);
    glUniform4f(glGetUniformLocation(program, "u_color"), 0.8f, 0.8f, 0.82f, 1.0f);  // the renderer's defaults
    glUniform1f(glGetUniformLocation(program, "u_ambient"), 0.25f);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<const void*>(12));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(data.size() / 6));
    glDisableVertexAttribArray(0);
    glDisableVertexAttribArray(1);
    glDisable(GL_DEPTH_TEST);
    std::vector<uint8_t> pixels;
    target->read_rgba(&pixels);
    glDeleteBuffers(1, &vbo);
    glDeleteProgram(program);
    glUseProgram(0);
    return pixels;
}

struct Difference {
    int max_channel = 0;
    size_t pixels_over_1 = 0;
};
Difference compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    Difference d;
    for (size_t i = 0; i < a.size(); i += 4) {
        int worst = 0;
        for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(a[i + c] - b[i + c]));
        d.max_channel = std::max(d.max_channel, worst);
        if (worst > 1) ++d.pixels_over_1;
    }
    return d;
}

// ---- t = 1 ----
class TargetFrame : public RenderTest {};

TEST_F(TargetFrame, EqualsTheObjRenderedDirectly) {
    Asset a(cross_png(), cross_mesh(), 256);
    seam_renderer* r = make_renderer(a.asset);
    ASSERT_TRUE(r);
    for (float tilt : {0.0f, 0.6f, -0.9f}) {
        for (bool perspective : {false, true}) {
            const seam_camera cam = camera_for(a.asset, tilt, 0.8f, perspective);
            const std::vector<uint8_t> frame = draw(r, frame_at(1.0f, seam_easing_from_preset(SEAM_EASE)), cam, 256, 256, kWhite);
            const std::vector<uint8_t> reference = draw_reference(a.mesh, cam, 256, 256);
            const Difference d = compare(frame, reference);
            // Tolerance: every channel of every pixel within 2/255 (the normals are computed in float by the
            // renderer and in double here, which moves a shade by at most a rounding step).
            EXPECT_LE(d.max_channel, 2) << "tilt " << tilt << " perspective " << perspective;
            printf("t=1 tilt %.1f perspective %d: largest channel difference %d, pixels over 1: %zu\n", tilt,
                   perspective, d.max_channel, d.pixels_over_1);
            size_t drawn = 0;
            for (size_t i = 0; i < frame.size(); i += 4) drawn += frame[i] != 255 || frame[i + 1] != 255 || frame[i + 2] != 255;
            EXPECT_GT(drawn, 10000u) << "the mesh covers a good part of the frame";
        }
    }
    seam_renderer_destroy(r);
}

// ---- two-sided lighting ----
class TwoSidedLighting : public RenderTest {};

// Six times the signed volume the triangles enclose: > 0 when they are wound outward (counter-clockwise
// seen from outside).
double signed_volume6(const seamless::testing::PrismMesh& mesh) {
    double sum = 0;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const double* a = &mesh.positions[mesh.indices[t * 3] * 3];
        const double* b = &mesh.positions[mesh.indices[t * 3 + 1] * 3];
        const double* c = &mesh.positions[mesh.indices[t * 3 + 2] * 3];
        sum += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    return sum;
}

// A mesh wound inward (every triangle reversed, as in many real exports) is lit as the same mesh wound
// outward, with flat and smooth normals, orthographic and perspective, on both GL paths; and as the OBJ
// drawn directly (one-sided, outward normals). Before the shader turned normals to the viewer, the
// inward mesh showed only the ambient term.
TEST_F(TwoSidedLighting, AMeshWoundInwardIsLitLikeTheSameMeshWoundOutward) {
    const seamless::testing::PrismMesh outward = cross_mesh();
    seamless::testing::PrismMesh inward = outward;
    for (size_t t = 0; t < inward.triangle_count(); ++t) std::swap(inward.indices[t * 3 + 1], inward.indices[t * 3 + 2]);
    ASSERT_GT(signed_volume6(outward), 0) << "the Cross is wound outward";
    ASSERT_LT(signed_volume6(inward), 0);
    Asset out_asset(cross_png(), outward, 256), in_asset(cross_png(), inward, 256);
    const int ambient_only = static_cast<int>(0.8f * 0.25f * 255 + 0.5f);  // the renderer's default colour and ambient
    for (uint32_t flags : {0u, static_cast<uint32_t>(SEAM_RENDER_SMOOTH_NORMALS), static_cast<uint32_t>(SEAM_RENDER_FORCE_GLES2)}) {
        seam_renderer* out_renderer = make_renderer(out_asset.asset, flags);
        seam_renderer* in_renderer = make_renderer(in_asset.asset, flags);
        ASSERT_TRUE(out_renderer && in_renderer);
        for (float tilt : {0.6f, -0.9f})
            for (bool perspective : {false, true}) {
                const seam_camera cam = camera_for(out_asset.asset, tilt, 0.8f, perspective);
                const std::vector<uint8_t> lit_out = draw(out_renderer, frame_at(1.0f), cam, 256, 256, kWhite);
                const std::vector<uint8_t> lit_in = draw(in_renderer, frame_at(1.0f), cam, 256, 256, kWhite);
                const Difference d = compare(lit_out, lit_in);
                EXPECT_LE(d.max_channel, 2) << "flags " << flags << " tilt " << tilt << " perspective " << perspective;
                if (!(flags & SEAM_RENDER_SMOOTH_NORMALS)) {
                    const Difference r = compare(lit_in, draw_reference(outward, cam, 256, 256));
                    EXPECT_LE(r.max_channel, 2) << "the inward mesh against the outward OBJ drawn directly; flags " << flags
                                                << " tilt " << tilt << " perspective " << perspective;
                }
                // Pixels clearly brighter than the ambient term alone (the sweep's inward box was all ambient).
                const auto lit_pixels = [&](const std::vector<uint8_t>& frame) {
                    size_t lit = 0;
                    for (size_t i = 0; i < frame.size(); i += 4)
                        lit += !(frame[i] == 255 && frame[i + 1] == 255 && frame[i + 2] == 255) && frame[i] > ambient_only + 30;
                    return lit;
                };
                const size_t lit_outward = lit_pixels(lit_out), lit_inward = lit_pixels(lit_in);
                printf("flags %u tilt %.1f perspective %d: lit pixels outward %zu, inward %zu; largest channel "
                       "difference %d\n", flags, tilt, perspective, lit_outward, lit_inward, d.max_channel);
                EXPECT_GT(lit_outward, 5000u);
                EXPECT_GE(lit_inward, lit_outward * 99 / 100)
                    << "the inward mesh's faces are lit, not ambient only; flags " << flags << " tilt " << tilt
                    << " perspective " << perspective;
            }
        seam_renderer_destroy(out_renderer);
        seam_renderer_destroy(in_renderer);
    }
}

// The viewer's position the renderer gives its shader (render_geometry.h): eye_dir at infinity for an
// orthographic camera; for a perspective one the point the matrix sends to clip x = y = w = 0, on the
// eye_dir ray through the image's centre.
TEST_F(TwoSidedLighting, TheViewerIsTheCamerasEye) {
    Asset a(cross_png(), cross_mesh(), 256);
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(a.asset, &fit, nullptr), SEAM_OK);
    ASSERT_EQ(fit.axis_h, 2);
    // The image's centre in mesh space: pixel (128, 128) = to_pixels * (x, y, 1), on the flat plane.
    const double (*A)[3] = fit.to_pixels;
    const double px = 128 - A[0][2], py = 128 - A[1][2], det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
    const double centre[3] = {(A[1][1] * px - A[0][1] * py) / det, (-A[1][0] * px + A[0][0] * py) / det, fit.flat_height};
    for (float tilt : {0.0f, 0.6f, -0.9f}) {
        const seam_camera ortho = camera_for(a.asset, tilt, 0.8f, false);
        float viewer[4];
        seam_runtime::viewer_position(ortho, viewer);
        EXPECT_EQ(viewer[3], 0.0f);
        for (int i = 0; i < 3; ++i) EXPECT_EQ(viewer[i], ortho.eye_dir[i]);

        const seam_camera persp = camera_for(a.asset, tilt, 0.8f, true);
        seam_runtime::viewer_position(persp, viewer);
        ASSERT_EQ(viewer[3], 1.0f);
        const float* m = persp.view_projection;
        for (int r : {0, 1, 3}) {
            const double clip = m[r] * viewer[0] + m[4 + r] * viewer[1] + m[8 + r] * viewer[2] + m[12 + r];
            EXPECT_NEAR(clip, 0.0, 1e-4) << "clip row " << r << " at the eye, tilt " << tilt;
        }
        const double ray[3] = {viewer[0] - centre[0], viewer[1] - centre[1], viewer[2] - centre[2]};
        const double len = std::sqrt(ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2]);
        EXPECT_GT(len, 1.0);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(ray[i] / len, persp.eye_dir[i], 1e-5) << "tilt " << tilt;
    }
}

// ---- t = 0 ----
struct ImageMatch {
    double iou, psnr;
};

ImageMatch match_image(const seam_asset* asset, const std::string& png, uint32_t flags) {
    int w = 0, h = 0;
    std::vector<uint8_t> image;
    std::string error;
    EXPECT_TRUE(seamless::platform::read_image_rgba(png, &w, &h, &image, &error)) << error;
    seam_renderer* r = make_renderer(asset, flags);
    const seam_camera cam = camera_for(asset, 0, 1);
    const std::vector<uint8_t> on_black = RenderTest::draw(r, frame_at(0.0f), cam, w, h, kBlack);
    const std::vector<uint8_t> on_white = RenderTest::draw(r, frame_at(0.0f), cam, w, h, kWhite);
    seam_renderer_destroy(r);
    // The image's foreground: darker than halfway between the shape's colour and the background.
    size_t both = 0, either = 0;
    double squared = 0;
    size_t covered = 0;
    for (size_t i = 0; i < image.size(); i += 4) {
        const double lum = 0.299 * image[i] + 0.587 * image[i + 1] + 0.114 * image[i + 2];
        const bool foreground = lum < 181;
        const bool drawn = std::memcmp(&on_black[i], &on_white[i], 4) == 0;  // the background never shows
        both += foreground && drawn;
        either += foreground || drawn;
        if (drawn) {
            ++covered;
            for (int c = 0; c < 3; ++c) squared += std::pow(on_white[i + c] - image[i + c], 2.0);
        }
    }
    const double mse = squared / (3.0 * std::max<size_t>(covered, 1));
    return {either ? static_cast<double>(both) / either : 0.0, mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99.0};
}

class FlatFrame : public RenderTest {};

std::string temp_dir(const char* name) {
    return seamless::testing::fresh_test_dir(name, /*remove_at_exit=*/true).string();
}

// Thresholds, for transitions baked by the real pipeline (detected corners, greedy + ls-best): silhouette
// IoU >= 0.98 on the Cross and >= 0.95 on an unseen star (its slanted anti-aliased edges and sub-pixel corner
// error cost a fraction of a pixel along the outline; measured 0.986 and 0.971), and PSNR of the covered
// pixels against the image >= 35 dB (measured: identical texels, reported as 99 dB).
TEST_F(FlatFrame, TheCrossShowsTheImage) {
    Asset a(cross_png(), cross_obj(), temp_dir("seamless_render_cross") + "/cross.seam");
    const ImageMatch m = match_image(a.asset, cross_png(), 0);
    printf("cross t=0: IoU %.4f PSNR %.2f dB\n", m.iou, m.psnr);
    EXPECT_GE(m.iou, 0.98);
    EXPECT_GE(m.psnr, 35.0);
}

TEST_F(FlatFrame, AnUnseenStarShowsTheImageToo) {
    const std::string dir = temp_dir("seamless_render_star");
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(200, 5, 0.45, 0.3), 200, 0.4,
                                                          dir, "star");
    Asset a(star.image_path, star.mesh_path, dir + "/star.seam");
    const ImageMatch m = match_image(a.asset, star.image_path, SEAM_RENDER_SMOOTH_NORMALS);
    printf("star t=0: IoU %.4f PSNR %.2f dB\n", m.iou, m.psnr);
    EXPECT_GE(m.iou, 0.95);
    EXPECT_GE(m.psnr, 35.0);
}

TEST_F(FlatFrame, WithoutTextureTheFlatStateIsTheBaseColour) {
    Asset a(cross_png(), cross_mesh(), 256);
    seam_renderer* r = make_renderer(a.asset, SEAM_RENDER_NO_TEXTURE);
    const std::vector<uint8_t> px = draw(r, frame_at(0.0f), camera_for(a.asset, 0, 1), 256, 256, kWhite);
    const size_t centre = (128 * 256 + 128) * 4;
    EXPECT_EQ(px[centre], 204);  // 0.8 * 255
    EXPECT_EQ(px[centre + 2], 209);
    seam_renderer_destroy(r);
}

TEST_F(FlatFrame, TransparentEdgesBlendWithAlphaBlend) {
    // A star on a transparent background: with SEAM_RENDER_ALPHA_BLEND the t = 0 frame over blue is the image
    // composited over blue (straight alpha); without it, the anti-aliased edge texels are written opaque.
    const std::string dir = temp_dir("seamless_render_transparent");
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(128, 5, 0.5, 0.4), 128, 0.3,
                                                          dir, "star_alpha", /*transparent=*/true);
    Asset a(star.image_path, star.mesh, 128);
    int w = 0, h = 0;
    std::vector<uint8_t> image;
    std::string error;
    ASSERT_TRUE(seamless::platform::read_image_rgba(star.image_path, &w, &h, &image, &error)) << error;
    const float blue[4] = {0, 0, 1, 1};
    // Which pixels the flat mesh covers: drawn untextured (opaque base colour) over blue.
    seam_renderer* mask_renderer = make_renderer(a.asset, SEAM_RENDER_NO_TEXTURE);
    const std::vector<uint8_t> mask = draw(mask_renderer, frame_at(0.0f), camera_for(a.asset, 0, 1), w, h, blue);
    seam_renderer_destroy(mask_renderer);
    double agreement[2];
    size_t partial = 0;
    for (int blend = 0; blend < 2; ++blend) {
        seam_renderer* r = make_renderer(a.asset, blend ? static_cast<uint32_t>(SEAM_RENDER_ALPHA_BLEND) : 0u);
        const std::vector<uint8_t> px = draw(r, frame_at(0.0f), camera_for(a.asset, 0, 1), w, h, blue);
        seam_renderer_destroy(r);
        size_t close = 0, considered = 0;
        for (size_t i = 0; i < px.size(); i += 4) {
            const int alpha = image[i + 3];
            if (alpha == 0 || alpha == 255) continue;  // the anti-aliased edge is what differs
            if (mask[i] == 0 && mask[i + 1] == 0 && mask[i + 2] == 255) continue;  // outside the mesh
            if (!blend) ++partial;
            ++considered;
            const double bg[3] = {0, 0, 255};
            bool ok = true;
            for (int c = 0; c < 3; ++c) {
                const double expected = image[i + c] * alpha / 255.0 + bg[c] * (1 - alpha / 255.0);
                ok = ok && std::fabs(px[i + c] - expected) <= 3;
            }
            close += ok;
        }
        agreement[blend] = considered ? static_cast<double>(close) / considered : 0;
    }
    printf("covered edge pixels: %zu; composited correctly: %.3f with ALPHA_BLEND, %.3f without\n", partial,
           agreement[1], agreement[0]);
    EXPECT_GT(partial, 50u);
    EXPECT_GE(agreement[1], 0.99) << "every covered edge texel is blended over the background";
    EXPECT_LT(agreement[0], 0.2) << "without the flag they are written opaque";
}

// ---- GPU and CPU agree ----
class GpuCpu : public RenderTest {};

TEST_F(GpuCpu, TransformFeedbackPositionsEqualTheCpuPath) {
    double worst = 0;
    for (bool quantize : {false, true}) {  // FLAT/TRGT, and QPOS (dequantised by the reader)
        IdealSeamOptions options;
        options.quantize = quantize;
        Asset a(cross_png(), cross_mesh(), 256, options);
        ASSERT_EQ(a.info.quantized, quantize ? 1 : 0);
        const uint32_t m = a.info.vertex_count;
        std::vector<float> keys(m);
        seam_stagger_desc desc{};
        desc.source = SEAM_STAGGER_HEIGHT;
        ASSERT_EQ(seam_stagger_keys(a.asset, &desc, keys.data(), nullptr), SEAM_OK);
        const seam_easing easings[] = {seam_easing_linear(), seam_easing_smoothstep(), seam_easing_from_preset(SEAM_EASE),
                                       seam_easing_from_preset(SEAM_EASE_IN_OUT), seam_easing_spring(0.35f, 18.0f)};
        std::string error;
        auto target = seamless::platform::OffscreenTarget::create(16, 16, &error);  // a draw needs a framebuffer
        ASSERT_TRUE(target) << error;
        for (uint32_t flags : {0u, static_cast<uint32_t>(SEAM_RENDER_SMOOTH_NORMALS)}) {
            seam_renderer* r = make_renderer(a.asset, flags, keys.data());
            ASSERT_TRUE(r);
            ASSERT_EQ(seam_renderer_gles_version(r), 3);
            for (const seam_easing& e : easings)
                for (float stagger : {0.0f, 0.5f})
                    for (float progress : {0.0f, 0.25f, 0.5f, 0.8f, 1.0f}) {
                        const seam_frame f = frame_at(progress, e, stagger);
                        std::vector<float> gpu(m * 3, NAN), cpu(m * 3);
                        ASSERT_EQ(seam_renderer_capture_positions(r, &f, gpu.data()), SEAM_OK);
                        seam_interpolate(a.asset, &f, keys.data(), cpu.data());
                        for (uint32_t i = 0; i < m * 3; ++i) {
                            if (progress == 0.0f || progress == 1.0f) {
                                ASSERT_EQ(gpu[i], cpu[i]) << "exact at the ends";
                            }
                            worst = std::fmax(worst, std::fabs(gpu[i] - cpu[i]));
                        }
                    }
            seam_renderer_destroy(r);
        }
    }
    printf("largest GPU-CPU position difference: %g mesh units\n", worst);
    EXPECT_LE(worst, 1e-5) << "positions are within 1e-5 units (the Cross spans 3 units)";
}

TEST_F(GpuCpu, AMeshOver65536VerticesUses32BitIndicesOnBothPaths) {
    // A 300 x 300 grid (90,000 vertices) with smooth normals: one index buffer that 16 bits cannot address.
    const int n = 300;
    const seamless::bake::SeamContents c = seamless::testing::grid_contents(n, 0.4f, 9, 7, 64);
    const std::vector<uint8_t> bytes = seamless::bake::encode_seam(c);
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
    std::string error;
    auto target = seamless::platform::OffscreenTarget::create(96, 96, &error);
    const seam_frame f = frame_at(0.6f, seam_easing_from_preset(SEAM_EASE));
    std::vector<float> gpu(static_cast<size_t>(n) * n * 3, NAN), cpu(gpu.size());
    seam_renderer* r = make_renderer(asset, SEAM_RENDER_SMOOTH_NORMALS);
    ASSERT_TRUE(r);
    ASSERT_EQ(seam_renderer_capture_positions(r, &f, gpu.data()), SEAM_OK);
    seam_interpolate(asset, &f, nullptr, cpu.data());
    EXPECT_TRUE(gpu == cpu);
    const seam_camera cam = camera_for(asset, 0.4f, 0.9f);
    const std::vector<uint8_t> three = draw(r, f, cam, 96, 96, kWhite);
    seam_renderer_destroy(r);
    seam_renderer* r2 = make_renderer(asset, SEAM_RENDER_SMOOTH_NORMALS | SEAM_RENDER_FORCE_GLES2);
    ASSERT_TRUE(r2);
    EXPECT_TRUE(draw(r2, f, cam, 96, 96, kWhite) == three) << "the GLES 2 path draws it too (32-bit indices: core here, GL_OES_element_index_uint on GLES 2)";
    size_t drawn = 0;
    for (size_t i = 0; i < three.size(); i += 4) drawn += three[i] != 255;
    EXPECT_GT(drawn, 96u * 96 / 2);
    seam_renderer_destroy(r2);
    seam_asset_free(asset);
}

// ---- determinism, the GLES 2 path ----
class Determinism : public RenderTest {};

TEST_F(Determinism, SameInputSameBytes) {
    Asset a(cross_png(), cross_mesh(), 256);
    const seam_camera cam = camera_for(a.asset, 0.5f, 0.85f);
    std::vector<uint8_t> first, second;
    for (int run = 0; run < 2; ++run) {
        seam_renderer* r = make_renderer(a.asset);
        (run ? second : first) = draw(r, frame_at(0.5f, seam_easing_from_preset(SEAM_EASE_OUT)), cam, 200, 160, kWhite);
        seam_renderer_destroy(r);
    }
    ASSERT_EQ(first.size(), 200u * 160 * 4);
    EXPECT_TRUE(first == second);
}

TEST_F(Determinism, TheGles2PathDrawsTheSameFrames) {
    Asset a(cross_png(), cross_mesh(), 256);
    const seam_camera cam = camera_for(a.asset, 0.5f, 0.85f);
    seam_renderer* r3 = make_renderer(a.asset);
    seam_renderer* r2 = make_renderer(a.asset, SEAM_RENDER_FORCE_GLES2);
    ASSERT_TRUE(r3 && r2);
    EXPECT_EQ(seam_renderer_gles_version(r2), 2);
    std::vector<float> unused(a.info.vertex_count * 3);
    const seam_frame f0 = frame_at(0.0f);
    EXPECT_EQ(seam_renderer_capture_positions(r2, &f0, unused.data()), SEAM_ERROR_GL) << "transform feedback is GLES 3";
    for (float t : {0.0f, 0.3f, 1.0f}) {
        const seam_frame f = frame_at(t, seam_easing_from_preset(SEAM_EASE));
        const Difference d = compare(draw(r3, f, cam, 128, 128, kWhite), draw(r2, f, cam, 128, 128, kWhite));
        EXPECT_EQ(d.max_channel, 0) << t;
    }
    seam_renderer_destroy(r3);
    seam_renderer_destroy(r2);
}

TEST_F(Determinism, AGles2ContextWorks) {
    seamless::platform::ContextOptions o;
    o.gles_major = 2;
    std::string error;
    auto gles2 = seamless::platform::HeadlessContext::create(o, &error);
    ASSERT_TRUE(gles2) << error;
    Asset a(cross_png(), cross_mesh(), 256);
    seam_renderer* r = make_renderer(a.asset);
    ASSERT_TRUE(r);
    const std::vector<uint8_t> px = draw(r, frame_at(1.0f), camera_for(a.asset, 0.5f, 0.8f), 64, 64, kWhite);
    size_t drawn = 0;
    for (size_t i = 0; i < px.size(); i += 4) drawn += px[i] != 255;
    EXPECT_GT(drawn, 500u) << gles2->version();
    seam_renderer_destroy(r);
}

TEST_F(Determinism, TheCppWrapperDrawsTheSameAsTheCApi) {
    Asset a(cross_png(), cross_mesh(), 256);
    seamless::Asset asset;
    seam_diagnostic d;
    ASSERT_EQ(asset.load_memory(a.bytes.data(), a.bytes.size(), &d), SEAM_OK) << d.message;
    seamless::Renderer renderer;
    ASSERT_EQ(renderer.create(asset), SEAM_OK);
    seamless::Player player(1.0f, seam_easing_from_preset(SEAM_EASE));
    player.play();
    player.advance(0.4f);
    const seam_camera cam = camera_for(a.asset, 0.3f, 0.9f);
    std::string error;
    auto target = seamless::platform::OffscreenTarget::create(64, 64, &error);
    target->clear(1, 1, 1, 1);
    ASSERT_EQ(renderer.draw(player.frame(), cam), SEAM_OK);
    std::vector<uint8_t> cpp;
    target->read_rgba(&cpp);
    seam_renderer* r = make_renderer(a.asset);
    EXPECT_TRUE(draw(r, frame_at(0.4f, seam_easing_from_preset(SEAM_EASE)), cam, 64, 64, kWhite) == cpp);
    seam_renderer_destroy(r);
}

TEST_F(Determinism, ThePbufferFallbackRendersTheSameFrame) {
    Asset a(cross_png(), cross_mesh(), 256);
    const seam_camera cam = camera_for(a.asset, 0.5f, 0.85f);
    const seam_frame f = frame_at(0.7f, seam_easing_from_preset(SEAM_EASE));
    seam_renderer* r = make_renderer(a.asset);
    const std::vector<uint8_t> surfaceless = draw(r, f, cam, 96, 96, kWhite);
    seam_renderer_destroy(r);
    EXPECT_EQ(context_->platform(), "surfaceless");
    seamless::platform::ContextOptions o;
    o.try_surfaceless = false;
    std::string error;
    auto fallback = seamless::platform::HeadlessContext::create(o, &error);
    ASSERT_TRUE(fallback) << error;
    EXPECT_EQ(fallback->platform(), "default display");
    EXPECT_TRUE(fallback->uses_pbuffer());
    r = make_renderer(a.asset);
    ASSERT_TRUE(r);
    EXPECT_TRUE(draw(r, f, cam, 96, 96, kWhite) == surfaceless);
    seam_renderer_destroy(r);
}

// ---- the GL state contract (docs/runtime.md, "GL state") ----
class GlState : public RenderTest {};

TEST_F(GlState, DrawRestoresWhatItChanges) {
    Asset a(cross_png(), cross_mesh(), 256);
    for (uint32_t flags : {0u, static_cast<uint32_t>(SEAM_RENDER_FORCE_GLES2), static_cast<uint32_t>(SEAM_RENDER_ALPHA_BLEND)}) {
        seam_renderer* r = make_renderer(a.asset, flags);
        std::string error;
        auto target = seamless::platform::OffscreenTarget::create(64, 64, &error);
        glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_DST_ALPHA, GL_ZERO);
        glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_FUNC_ADD);
        GLuint host_vao = 0, host_buffer = 0, host_texture = 0;
        glGenVertexArrays(1, &host_vao);
        glBindVertexArray(host_vao);
        glGenBuffers(1, &host_buffer);
        glBindBuffer(GL_ARRAY_BUFFER, host_buffer);
        glGenTextures(1, &host_texture);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, host_texture);
        glActiveTexture(GL_TEXTURE3);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_CULL_FACE);
        glEnable(GL_BLEND);
        glDepthFunc(GL_GEQUAL);
        glDepthMask(GL_FALSE);
        const seam_camera cam = camera_for(a.asset, 0.3f, 0.9f);
        const seam_frame f = frame_at(0.5f);
        ASSERT_EQ(seam_renderer_draw(r, &f, &cam), SEAM_OK);
        GLint v = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &v);
        EXPECT_EQ(static_cast<GLuint>(v), host_vao);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
        EXPECT_EQ(static_cast<GLuint>(v), host_buffer);
        glGetIntegerv(GL_CURRENT_PROGRAM, &v);
        EXPECT_EQ(v, 0);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
        EXPECT_EQ(v, GL_TEXTURE3);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
        EXPECT_EQ(static_cast<GLuint>(v), host_texture);
        glGetIntegerv(GL_DEPTH_FUNC, &v);
        EXPECT_EQ(v, GL_GEQUAL);
        GLboolean mask = GL_TRUE;
        glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
        EXPECT_EQ(mask, GL_FALSE);
        EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
        EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
        EXPECT_TRUE(glIsEnabled(GL_BLEND));
        glGetIntegerv(GL_BLEND_SRC_RGB, &v);
        EXPECT_EQ(v, GL_ONE);
        glGetIntegerv(GL_BLEND_DST_RGB, &v);
        EXPECT_EQ(v, GL_ZERO);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &v);
        EXPECT_EQ(v, GL_DST_ALPHA);
        glGetIntegerv(GL_BLEND_EQUATION_RGB, &v);
        EXPECT_EQ(v, GL_FUNC_SUBTRACT);
        GLint enabled = 1;
        glGetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
        EXPECT_EQ(enabled, 0) << "the host's VAO was not touched";
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        glBindVertexArray(0);
        glDeleteVertexArrays(1, &host_vao);
        glDeleteBuffers(1, &host_buffer);
        glDeleteTextures(1, &host_texture);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ZERO);
        glBlendEquation(GL_FUNC_ADD);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        seam_renderer_destroy(r);
    }
}

TEST_F(GlState, AnErrorTheHostLeftPendingIsNotTheRenderers) {
    // Qt Quick's scene graph, for one, can leave an error pending when it hands its context over.
    Asset a(cross_png(), cross_mesh(), 256);
    glEnable(0xFFFF);  // GL_INVALID_ENUM, left for the renderer to find
    seam_renderer* r = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_renderer_create(a.asset, nullptr, &r, &d), SEAM_OK) << d.message;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    seam_renderer_destroy(r);
}

class OddAssets : public RenderTest {};

TEST_F(OddAssets, DegenerateButValidAssetsDrawWithoutErrors) {
    // Valid files a baker could write for odd inputs: one vertex used three times (a zero-area triangle,
    // no normal), collinear UVs (no image fit), and a huge coordinate range.
    struct Case {
        std::vector<float> flat, target, uvs;
        std::vector<uint32_t> indices;
    };
    const Case cases[] = {
        {{0, 0, 0}, {0, 0, 1}, {0.5f, 0.5f}, {0, 0, 0}},
        {{0, 0, 0, 1, 0, 0, 2, 0, 0}, {0, 0, 0, 1, 0, 1, 2, 0, 0}, {0, 0.5f, 0.5f, 0.5f, 1, 0.5f}, {0, 1, 2}},
        {{-1e18f, 0, 0, 1e18f, 0, 0, 0, 1e18f, 0}, {-1e18f, 0, 0, 1e18f, 0, 0, 0, 1e18f, 1e18f}, {0, 1, 1, 1, 0.5f, 0}, {0, 1, 2}},
    };
    std::string error;
    auto target = seamless::platform::OffscreenTarget::create(32, 32, &error);
    for (const Case& k : cases) {
        seamless::bake::SeamContents c;
        c.flat = k.flat;
        c.target = k.target;
        c.uvs = k.uvs;
        c.indices = k.indices;
        c.assignment.assign(k.flat.size() / 3, 0);
        c.corners = {1, 1};
        c.image_width = c.image_height = 32;
        const std::vector<uint8_t> bytes = seamless::bake::encode_seam(c);
        seam_asset* asset = nullptr;
        ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
        seam_image_fit fit;
        EXPECT_EQ(seam_image_fit_compute(asset, &fit, nullptr), SEAM_OK);
        for (int smooth = 0; smooth < 2; ++smooth) {
            seam_renderer* r = make_renderer(asset, smooth ? static_cast<uint32_t>(SEAM_RENDER_SMOOTH_NORMALS) : 0u);
            ASSERT_TRUE(r);
            seam_camera cam;
            seam_camera_make(&fit, nullptr, &cam);
            const seam_frame f = frame_at(0.5f);
            EXPECT_EQ(seam_renderer_draw(r, &f, &cam), SEAM_OK);
            std::vector<float> gpu(k.flat.size());
            EXPECT_EQ(seam_renderer_capture_positions(r, &f, gpu.data()), SEAM_OK);
            EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
            seam_renderer_destroy(r);
        }
        seam_asset_free(asset);
    }
}

// ---- memory: only at creation ----
struct CountingAllocator {
    long allocations = 0, frees = 0;
    static void* alloc(void* user, size_t n) {
        ++static_cast<CountingAllocator*>(user)->allocations;
        return std::malloc(n);
    }
    static void release(void* user, void* p) {
        ++static_cast<CountingAllocator*>(user)->frees;
        std::free(p);
    }
};

class Memory : public RenderTest {};

TEST_F(Memory, TheRendererAllocatesThroughTheHookAndNothingPerFrame) {
    Asset a(cross_png(), cross_mesh(), 256);
    CountingAllocator counter;
    const seam_allocator hooks = {&CountingAllocator::alloc, &CountingAllocator::release, &counter};
    seam_renderer_options o{};
    o.allocator = &hooks;
    seam_renderer* r = nullptr;
    ASSERT_EQ(seam_renderer_create(a.asset, &o, &r, nullptr), SEAM_OK);
    EXPECT_GT(counter.allocations, 2) << "renderer, vertices and the decoded image (stb_image) use the hook";
    const long after_create = counter.allocations;
    std::string error;
    auto target = seamless::platform::OffscreenTarget::create(64, 64, &error);
    seam_player player;
    seam_player_init(&player, 0.5f, nullptr);
    seam_player_play(&player, SEAM_FORWARD);
    const seam_camera cam = camera_for(a.asset, 0, 1);
    for (int i = 0; i < 100; ++i) {
        seam_player_advance(&player, 1.0f / 60);
        const seam_frame f = seam_player_frame(&player);
        ASSERT_EQ(seam_renderer_draw(r, &f, &cam), SEAM_OK);
    }
    EXPECT_EQ(counter.allocations, after_create) << "no allocation per frame";
    seam_renderer_destroy(r);
    EXPECT_EQ(counter.frees, counter.allocations) << "everything allocated is freed";
}

// ---- bad files ----
class BadFiles : public RenderTest {};

TEST_F(BadFiles, CorruptOrTruncatedFilesFailToLoadAndNoGlCallIsMade) {
    const std::vector<uint8_t> good = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    GLuint before = 0, after = 0;
    glGenBuffers(1, &before);
    size_t rejected = 0;
    auto attempt = [&](const std::vector<uint8_t>& bytes) {
        seam_asset* asset = reinterpret_cast<seam_asset*>(1);
        seam_diagnostic d;
        const uint8_t none = 0;  // a NULL buffer is a caller bug (assert); an empty one is bad data
        const seam_result result =
            seam_asset_load_memory(bytes.empty() ? &none : bytes.data(), bytes.size(), nullptr, &asset, &d);
        EXPECT_NE(result, SEAM_OK);
        EXPECT_EQ(asset, nullptr);
        seam_renderer* r = nullptr;
        if (asset) {
            EXPECT_EQ(seam_renderer_create(asset, nullptr, &r, nullptr), SEAM_OK);  // never reached
        }
        rejected += result != SEAM_OK;
    };
    for (size_t n = 0; n < good.size(); ++n) attempt(std::vector<uint8_t>(good.begin(), good.begin() + static_cast<long>(n)));
    for (size_t i = 0; i < good.size(); i += 7) {
        std::vector<uint8_t> flipped = good;
        flipped[i] ^= 0x5A;
        attempt(flipped);
    }
    glGenBuffers(1, &after);
    EXPECT_EQ(after, before + 1) << "no GL object was created in between";
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_GT(rejected, good.size());
    glDeleteBuffers(1, &before);
    glDeleteBuffers(1, &after);
}

TEST_F(BadFiles, AnUndecodableEmbeddedImageIsAnError) {
    IdealSeamOptions o;
    o.embed_image = false;
    // A valid file whose IMAG bytes are not an image: made through the writer, so the checksum is right.
    std::vector<uint8_t> bytes;
    {
        seamless::bake::SeamContents c;
        const std::vector<uint8_t> plain = ideal_prism_seam(cross_png(), cross_mesh(), 256, o);
        seam_asset* asset = nullptr;
        ASSERT_EQ(seam_asset_load_memory(plain.data(), plain.size(), nullptr, &asset, nullptr), SEAM_OK);
        seam_info info;
        seam_asset_get_info(asset, &info);
        const uint32_t m = info.vertex_count;
        c.flat.assign(seam_asset_flat_positions(asset), seam_asset_flat_positions(asset) + m * 3);
        c.target.assign(seam_asset_target_positions(asset), seam_asset_target_positions(asset) + m * 3);
        c.uvs.assign(seam_asset_uvs(asset), seam_asset_uvs(asset) + m * 2);
        c.indices.assign(seam_asset_indices(asset), seam_asset_indices(asset) + info.triangle_count * 3);
        c.assignment.assign(seam_asset_assignment(asset), seam_asset_assignment(asset) + m);
        c.corners.assign(seam_asset_corners(asset), seam_asset_corners(asset) + info.corner_count * 2);
        c.image = {0x89, 'P', 'N', 'G', 1, 2, 3, 4, 5, 6, 7, 8};
        c.image_width = c.image_height = 256;
        seam_asset_free(asset);
        bytes = seamless::bake::encode_seam(c);
    }
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
    seam_renderer* r = reinterpret_cast<seam_renderer*>(1);
    seam_diagnostic d;
    EXPECT_EQ(seam_renderer_create(asset, nullptr, &r, &d), SEAM_ERROR_IMAGE);
    EXPECT_EQ(r, nullptr);
    EXPECT_NE(std::string(d.message).find("IMAG"), std::string::npos) << d.message;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    seam_asset_free(asset);
}

}  // namespace
