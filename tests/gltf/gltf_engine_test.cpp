// A real engine plays the export: three.js (GLTFLoader) in Debian's headless Chromium renders the baked
// .glb/.gltf, float and meshopt-compressed, at morph weights 0, 0.5 and 1 with seamless-play's cameras
// (platform/preview.h, preview_camera); the silhouettes must match seamless-play's frames of the same .seam
// (IoU >= 0.97) and a meshopt export's three.js frames its float twin's (IoU >= 0.99), weight 0 must show
// the image, and the file's animation, played by three.js's AnimationMixer, must follow the chosen easing.
#include "gltf_tools.h"
#include "prism_case.h"
#include "seamless/seamless.h"
#include "seamless_platform/easing_name.h"
#include "seamless_platform/headless_gl.h"
#include "seamless_platform/preview.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <sstream>
#include <vector>

namespace {

using namespace seamless::gltf_testing;
using nlohmann::json;

struct Rgba {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;
};

Rgba read_png(const std::string& file) {
    Rgba image;
    std::string error;
    EXPECT_TRUE(seamless::platform::read_image_rgba(file, &image.width, &image.height, &image.pixels, &error)) << error;
    return image;
}

// Pixels that are not the (white) background.
std::vector<bool> silhouette(const Rgba& image) {
    std::vector<bool> mask(image.pixels.size() / 4);
    for (size_t i = 0; i < mask.size(); ++i) {
        const uint8_t* p = &image.pixels[4 * i];
        mask[i] = p[0] < 232 || p[1] < 232 || p[2] < 232;
    }
    return mask;
}

double iou(const std::vector<bool>& a, const std::vector<bool>& b) {
    size_t both = 0, either = 0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
    }
    return either ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

// A star prism whose image is a colour gradient with stripes on grey, so that a misplaced texture shows.
struct TexturedCase {
    std::string image, mesh, corners;
};

TexturedCase textured_star(const std::string& dir) {
    const int size = 256;
    const std::vector<seamless::testing::Point2> outline = seamless::testing::star_outline(size, 5, 0.5, 0.3);
    const seamless::testing::PrismCase prism = seamless::testing::write_prism_case(outline, size, 0.6, dir, "star");
    cv::Mat image(size, size, CV_8UC3, cv::Scalar(200, 200, 200));
    cv::Mat fill(size, size, CV_8UC3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            fill.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uint8_t>(40 + x * 0.6), static_cast<uint8_t>(30 + y * 0.7),
                                                 static_cast<uint8_t>((x / 16 + y / 16) % 2 ? 150 : 60));
    std::vector<cv::Point> polygon;
    for (const auto& p : outline) polygon.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    cv::Mat mask = cv::Mat::zeros(size, size, CV_8UC1);
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255), cv::LINE_8);
    fill.copyTo(image, mask);
    EXPECT_TRUE(cv::imwrite(prism.image_path, image));
    json corners = {{"corners", json::array()}};
    for (const auto& p : outline) corners["corners"].push_back({p.x, p.y});
    const std::string corners_path = dir + "/star_corners.json";
    std::ofstream(corners_path) << corners.dump();
    return {prism.image_path, prism.mesh_path, corners_path};
}

std::vector<float> camera_at(const std::string& seam_path, float t) {
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_file(seam_path.c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
    if (!asset) return std::vector<float>(16, 0.0f);
    seam_image_fit fit;
    seam_image_fit_compute(asset, &fit, nullptr);
    const seam_camera camera =
        seamless::platform::preview_camera(fit, seamless::platform::target_box(asset), seamless::platform::PreviewOptions{}, t);
    seam_asset_free(asset);
    return std::vector<float>(camera.view_projection, camera.view_projection + 16);
}

class GltfEngine : public ScratchTest {};

TEST_F(GltfEngine, ThreeJsInChromiumMatchesSeamlessPlay) {
    const std::string node = tool("node"), chromium = tool("chromium");
    ASSERT_FALSE(node.empty() || chromium.empty());
    ASSERT_TRUE(node_module("three") && node_module("playwright-core"));

    struct Case {
        std::string name, image, bake_args, gltf, ease;
    };
    const TexturedCase star = textured_star(dir_.string());
    const std::string cross_png = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";
    const std::string star_args = star.image + " " + star.mesh + " --corners " + star.corners;
    const std::string cross_args = cross_png + " " + std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";
    // Each transition as a float export and as a meshopt one (KHR_mesh_quantization + EXT_meshopt_compression).
    const std::vector<Case> cases = {
        {"star", star.image, star_args, path("star.glb"), "ease-in-out"},
        {"cross", cross_png, cross_args, path("cross.gltf"), "spring"},
        {"star_meshopt", star.image, star_args + " --gltf-compress meshopt", path("star_meshopt.glb"), "ease-in-out"},
        {"cross_meshopt", cross_png, cross_args + " --gltf-compress meshopt", path("cross_meshopt.gltf"), "spring"},
    };
    const std::vector<float> weights = {0.0f, 0.5f, 1.0f};
    json job = {{"width", 256}, {"height", 256}, {"background", {255, 255, 255}}, {"cases", json::array()}};
    const std::vector<double> times = {0.0, 0.3, 0.75, 1.2, 1.5};  // seconds of a 1.5 s animation
    for (const Case& c : cases) {
        const std::string seam = path(c.name + ".seam");
        const CommandRun baked = bake(c.bake_args + " -o " + seam + " --embed-image --report " + path(c.name + ".json") +
                                      " --gltf " + c.gltf + " --gltf-ease " + c.ease + " --gltf-duration 1.5");
        ASSERT_EQ(baked.exit_code, 0) << baked.output;
        const CommandRun played = run_command(std::string(SEAMLESS_PLAY_EXE) + " " + seam + " --t 0 --t 0.5 --t 1 --size 256x256 -o " +
                                              path(c.name + "_play"));
        ASSERT_EQ(played.exit_code, 0) << played.output;
        json frames = json::array();
        for (size_t w = 0; w < weights.size(); ++w)
            frames.push_back({{"weight", weights[w]}, {"view_projection", camera_at(seam, weights[w])},
                              {"output", path(c.name + "_three_w" + std::to_string(w) + ".png")}});
        job["cases"].push_back({{"file", c.gltf}, {"frames", frames}, {"animation_times", times}});
    }
    std::ofstream(path("job.json")) << job.dump(1);
    const CommandRun three = run_command("SEAMLESS_CHROMIUM=" + quoted(chromium) + " " + quoted(node) + " " +
                                         quoted(node_script("render_three.mjs")) + " " + path("job.json"));
    ASSERT_EQ(three.exit_code, 0) << three.output;

    std::istringstream lines(three.output);
    std::string line;
    size_t k = 0;
    while (std::getline(lines, line)) {
        if (line.empty() || line[0] != '{') continue;
        ASSERT_LT(k, cases.size()) << three.output;
        const Case& c = cases[k++];
        SCOPED_TRACE(c.name);
        const json result = json::parse(line);
        const Rgba play0 = read_png(path(c.name + "_play/frame_000_t0.000.png"));
        const Rgba play_half = read_png(path(c.name + "_play/frame_001_t0.500.png"));
        const Rgba play1 = read_png(path(c.name + "_play/frame_002_t1.000.png"));
        const Rgba three0 = read_png(path(c.name + "_three_w0.png"));
        const Rgba three_half = read_png(path(c.name + "_three_w1.png"));
        const Rgba three1 = read_png(path(c.name + "_three_w2.png"));
        ASSERT_EQ(three0.width, 256);
        ASSERT_EQ(three0.height, 256);
        const double iou0 = iou(silhouette(three0), silhouette(play0)), iou1 = iou(silhouette(three1), silhouette(play1));
        const double iou_half = iou(silhouette(three_half), silhouette(play_half));
        EXPECT_GE(iou0, 0.97);
        EXPECT_GE(iou_half, 0.97);
        EXPECT_GE(iou1, 0.97);
        // Weight 1 is not weight 0 (the tilted camera sees the prism's sides).
        EXPECT_LT(iou(silhouette(three0), silhouette(three1)), 0.95);

        // Weight 0 shows the image: where three.js drew, its pixels are the image's. On the outline a
        // renderer's bilinear filter may reach a neighbouring texel (SwiftShader's weights are not exact at
        // texel centres), so the outline counts only in the mean and the strict test is the interior.
        const Rgba image = read_png(c.image);
        ASSERT_EQ(image.width, 256);
        const std::vector<bool> drawn = silhouette(three0);
        auto interior = [&](int x, int y) {
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int u = x + dx, v = y + dy;
                    if (u < 0 || v < 0 || u >= 256 || v >= 256 || !drawn[static_cast<size_t>(v) * 256 + u]) return false;
                }
            return true;
        };
        double sum = 0;
        size_t pixels = 0, inside = 0, off = 0;
        for (int y = 0; y < 256; ++y)
            for (int x = 0; x < 256; ++x) {
                const size_t i = static_cast<size_t>(y) * 256 + x;
                if (!drawn[i]) continue;
                int worst = 0;
                for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(three0.pixels[4 * i + ch] - image.pixels[4 * i + ch]));
                sum += worst;
                ++pixels;
                if (!interior(x, y)) continue;
                ++inside;
                off += worst > 8;
            }
        ASSERT_GT(inside, 5000u);
        EXPECT_LT(sum / static_cast<double>(pixels), 1.0) << "mean of the largest channel difference";
        EXPECT_LT(static_cast<double>(off) / static_cast<double>(inside), 0.001) << "interior pixels more than 8 levels off";
        std::printf("%s: IoU t=0 %.4f, t=0.5 %.4f, t=1 %.4f; weight 0 vs image: mean %.3f levels, interior %.3f%% over 8\n",
                    c.name.c_str(), iou0, iou_half, iou1, sum / static_cast<double>(pixels),
                    100.0 * static_cast<double>(off) / static_cast<double>(inside));

        // The animation three.js plays: 1.5 s, the easing at each time (keys are linear between samples).
        EXPECT_NEAR(result["animation_duration"].get<double>(), 1.5, 1e-6);
        seam_easing easing;
        ASSERT_TRUE(seamless::platform::parse_easing_name(c.ease, &easing));
        for (size_t i = 0; i < times.size(); ++i)
            EXPECT_NEAR(result["weights_at_times"][i].get<double>(), seam_ease(&easing, static_cast<float>(times[i] / 1.5)), 2e-3)
                << "t = " << times[i];
        // The extras as three.js hands them to an app (mesh.userData).
        const json report = json::parse(read_text(path(c.name + ".json")));
        EXPECT_DOUBLE_EQ(result["extras"]["seamless"]["objective"].get<double>(), report["best"]["objective"].get<double>());
        EXPECT_EQ(result["extras"]["seamless"]["algorithm"], report["best"]["algorithm"]);
    }
    EXPECT_EQ(k, cases.size()) << three.output;
    // The meshopt export draws what its float twin draws, at every weight.
    for (const std::string name : {"star", "cross"})
        for (size_t w = 0; w < weights.size(); ++w) {
            const std::string frame = "_three_w" + std::to_string(w) + ".png";
            const double same = iou(silhouette(read_png(path(name + frame))), silhouette(read_png(path(name + "_meshopt" + frame))));
            std::printf("%s: meshopt vs float IoU at weight %.1f: %.4f\n", name.c_str(), weights[w], same);
            EXPECT_GE(same, 0.99) << name << " weight " << weights[w];
        }
}

}  // namespace
