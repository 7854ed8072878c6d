// seamless-corner-bench: the corner detector on a generated map (tests/support/map_case.h) as the baker
// runs it (PNG, or with --jpeg a JPEG, file -> load_image -> detect_corners), against the map's true vertices: how many found
// within 0.5 px / 1.5 px, spurious corners, and the time per phase (median of --repeat runs). Not run by
// ctest; docs/BENCHMARKS.md records its output.
#include "corners/contour_corners.h"
#include "corners/image_corners.h"
#include "map_case.h"

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    namespace drawn = seamless::testing;
    namespace bake = seamless::bake;
    drawn::MapOptions options;
    options.buildings = 1600;
    options.size = 1024;
    int repeat = 5, jpeg_quality = 0;
    CLI::App app{"seamless-corner-bench: the contour corner detector on a generated map"};
    app.add_option("--buildings", options.buildings)->capture_default_str();
    app.add_option("--size", options.size)->capture_default_str();
    app.add_option("--seed", options.seed)->capture_default_str();
    app.add_flag("--aa", options.antialias, "anti-aliased edges");
    app.add_option("--repeat", repeat, "runs to take the median of")->check(CLI::Range(1, 100))->capture_default_str();
    app.add_option("--jpeg", jpeg_quality, "save the map as a JPEG of this quality (1-100) instead of a PNG")->check(CLI::Range(1, 100));
    CLI11_PARSE(app, argc, argv);

    const drawn::MapCase map = drawn::make_map_case(options);
    const std::string file = (std::filesystem::temp_directory_path() /
                              ("seamless_corner_bench_" + std::to_string(getpid()) + (jpeg_quality ? ".jpg" : ".png"))).string();
    const std::vector<int> parameters = jpeg_quality ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, jpeg_quality} : std::vector<int>{};
    if (!cv::imwrite(file, drawn::render_drawing(map.drawing, options.antialias), parameters)) {
        std::fprintf(stderr, "cannot write %s\n", file.c_str());
        return 1;
    }
    using clock = std::chrono::steady_clock;
    auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
    std::vector<double> load, segment, outline, total;
    bake::CornerDetection detection;
    for (int r = 0; r < repeat; ++r) {
        const auto t0 = clock::now();
        const bake::LoadedImage image = bake::load_image(file);
        const auto t1 = clock::now();
        const bake::ColourRegions regions = bake::segment_colour_regions(image.colour);
        const auto t2 = clock::now();
        const std::vector<bake::ContourCorner> corners = bake::contour_corners(image.colour, regions, bake::background_label(regions, image.colour));
        const auto t3 = clock::now();
        bake::CornerOptions defaults;  // auto, as a bake with no corner options runs it
        detection = bake::detect_corners(image, defaults);
        const auto t4 = clock::now();
        load.push_back(seconds(t0, t1)), segment.push_back(seconds(t1, t2)), outline.push_back(seconds(t2, t3));
        total.push_back(seconds(t3, t4));
    }
    std::filesystem::remove(file);

    const std::vector<drawn::Point2> truth = drawn::drawing_vertices(map.drawing);
    std::vector<bool> used(detection.corners.size() / 2, false);
    int exact = 0, near = 0;
    double worst = 0;
    for (const drawn::Point2& t : truth) {
        double best = INFINITY;
        size_t index = 0;
        for (size_t c = 0; c < used.size(); ++c) {
            const double d = std::hypot(detection.corners[2 * c] - t.x, detection.corners[2 * c + 1] - t.y);
            if (d < best) best = d, index = c;
        }
        worst = std::max(worst, best);
        exact += best <= 0.5;
        if (best <= 1.5) ++near, used[index] = true;
    }
    const long spurious = std::count(used.begin(), used.end(), false);
    std::printf("map: %d buildings, %d px, seed %u, %s, %s; %zu true corners\n", options.buildings, options.size, options.seed,
                options.antialias ? "anti-aliased" : "hard edges",
                jpeg_quality ? ("JPEG quality " + std::to_string(jpeg_quality)).c_str() : "PNG", truth.size());
    std::printf("detector %s (flat share %.3f): %zu corners; %d within 0.5 px (%.2f %%), %d within 1.5 px, %ld spurious, "
                "worst %.3f px\n",
                bake::detector_name(detection.method), detection.flat_share, used.size(), exact, 100.0 * exact / truth.size(),
                near, spurious, worst);
    std::printf("seconds (median of %d): load_image %.3f, segment %.3f, outlines %.3f; detect_corners (auto) %.3f\n", repeat,
                median(load), median(segment), median(outline), median(total));
    return 0;
}
