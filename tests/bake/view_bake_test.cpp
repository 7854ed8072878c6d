// The view end to end (docs/vap.md, "The view"): --up bakes write the bytes of the baker before views were
// rotations; --view auto ends on the side the image shows and says so in the report and the file; f can be
// recomputed from the mesh file with the reported rotation; --view's names and angles, and its bad values.
#include "bake/bake.h"
#include "bake_process.h"
#include "test_dir.h"
#include "seamless/seamless.h"
#include "vap/view.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace seamless;
namespace st = seamless::testing;

namespace {

const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";
const std::string kCrossObj = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";

class ViewBake : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = st::fresh_test_dir(std::string("view_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    st::ChildRun bake(std::vector<std::string> args) const {
        args.push_back("-q");
        return st::finish_child(st::start_child(SEAMLESS_BAKE_EXE, args, path("err.txt")), path("err.txt"));
    }
    fs::path dir_;
};

std::vector<uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

json read_json(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in);
}

uint32_t u32_at(const std::vector<uint8_t>& b, size_t offset) {
    uint32_t v;
    std::memcpy(&v, b.data() + offset, 4);
    return v;
}

// CRC-32 of a .seam file with its checksum and META's tool version zeroed: what stays when only the
// version string of the tool changes.
uint32_t crc_without_tool_version(std::vector<uint8_t> bytes) {
    std::fill(bytes.begin() + 36, bytes.begin() + 40, 0);
    size_t offset = u32_at(bytes, 8);
    for (uint32_t k = 0, count = u32_at(bytes, 32); k < count && offset + 8 <= bytes.size(); ++k) {
        const uint32_t size = u32_at(bytes, offset + 4);
        if (std::memcmp(bytes.data() + offset, "META", 4) == 0) std::fill(bytes.begin() + offset + 8 + 80, bytes.begin() + offset + 8 + 96, 0);
        offset = (offset + 8 + size + 3) & ~size_t{3};
    }
    return seam_crc32(0, bytes.data(), bytes.size());
}

// A 1 x 2 x 3 box, and its silhouette drawn as seen along `view` (filled in a 320-pixel image, y down).
std::string write_box(const std::string& path) {
    std::ofstream out(path);
    for (int k = 0; k < 8; ++k) out << "v " << ((k & 1) ? 0.5 : -0.5) << " " << ((k & 2) ? 1.0 : -1.0) << " " << ((k & 4) ? 1.5 : -1.5) << "\n";
    // Each face as two triangles, counter-clockwise from outside (OBJ indices from 1).
    const int faces[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
    for (const auto& f : faces) out << "f " << f[0] << " " << f[1] << " " << f[2] << "\nf " << f[0] << " " << f[2] << " " << f[3] << "\n";
    return path;
}

// `stroke` > 0: only the silhouette's outline, that many pixels wide (line art).
void draw_box_seen(const vap::ViewRotation& view, const std::string& path, int stroke = 0) {
    std::vector<cv::Point2f> points;
    for (int k = 0; k < 8; ++k) {
        const vap::Vec3 v = view.to_view({(k & 1) ? 0.5 : -0.5, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.5 : -1.5});
        points.emplace_back(static_cast<float>(160 + 70 * v.x), static_cast<float>(160 - 70 * v.y));
    }
    std::vector<cv::Point2f> hull;
    cv::convexHull(points, hull);
    std::vector<cv::Point> polygon;
    for (const cv::Point2f& p : hull) polygon.emplace_back(cvRound(p.x), cvRound(p.y));
    cv::Mat image(320, 320, CV_8UC3, cv::Scalar(255, 255, 255));
    if (stroke > 0)
        cv::polylines(image, std::vector<std::vector<cv::Point>>{polygon}, true, cv::Scalar(40, 40, 40), stroke, cv::LINE_AA);
    else
        cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(40, 120, 220), cv::LINE_AA);
    ASSERT_TRUE(cv::imwrite(path, image));
}

// f (docs/vap.md eq. 4.4) of `assignment`, from the mesh file's vertices turned by `view` and the corners:
// written out here, apart from offline_tool/src/vap.
double recompute_f(const std::vector<std::array<double, 2>>& c, const std::vector<std::array<double, 3>>& v,
                   const std::vector<int>& a, double w1) {
    const size_t m = v.size(), n = c.size();
    const auto d2 = [](const auto& p, const auto& q, int dims) {
        double s = 0;
        for (int k = 0; k < dims; ++k) s += (p[k] - q[k]) * (p[k] - q[k]);
        return s;
    };
    double dc = 0, dv = 0;
    for (size_t k = 0; k < n; ++k)
        for (size_t l = 0; l < n; ++l) dc = std::max(dc, d2(c[k], c[l], 2));
    for (size_t k = 0; k < m; ++k)
        for (size_t l = 0; l < m; ++l) dv = std::max(dv, d2(v[k], v[l], 3));
    double f1 = 0;
    for (size_t i = 0; i < m; ++i)
        for (size_t j = i + 1; j < m; ++j) {
            const double x = d2(c[a[i]], c[a[j]], 2) / dc, y = d2(v[i], v[j], 3) / dv, top = std::max(x, y);
            f1 += top > 0 ? std::fabs(x - y) / top : 0;
        }
    // g (eq. 4.2, y flipped): the corners' box onto the mesh's x-y box, at the mesh's lowest z.
    double cx0 = 1e300, cy0 = 1e300, cx1 = -1e300, cy1 = -1e300, mx0 = 1e300, my0 = 1e300, mx1 = -1e300, my1 = -1e300, mz = 1e300;
    for (const auto& p : c) cx0 = std::min(cx0, p[0]), cy0 = std::min(cy0, p[1]), cx1 = std::max(cx1, p[0]), cy1 = std::max(cy1, p[1]);
    for (const auto& p : v)
        mx0 = std::min(mx0, p[0]), mx1 = std::max(mx1, p[0]), my0 = std::min(my0, p[1]), my1 = std::max(my1, p[1]), mz = std::min(mz, p[2]);
    const auto g = [&](int k) {
        return std::array<double, 3>{mx0 + (c[k][0] - cx0) / (cx1 - cx0) * (mx1 - mx0), my0 + (cy1 - c[k][1]) / (cy1 - cy0) * (my1 - my0), mz};
    };
    double r = 0, snap = 0;
    for (size_t k = 0; k < m; ++k)
        for (size_t l = 0; l < m; ++l) r = std::max(r, d2(g(a[k]), v[l], 3));
    for (size_t i = 0; i < m; ++i) snap += d2(g(a[i]), v[i], 3);
    return 2 * w1 / (m * (m - 1.0)) * f1 + (1 - w1) / m * (r > 0 ? snap / r : 0);
}

// The files the baker writes with --up as it was before views were rotations (639042a, given this build's
// corner detection), as CRC-32 of the bytes with the tool version left out, and their sizes: the raw and
// quantised layouts still write them.
TEST_F(ViewBake, UpBakesWriteTheBytesOfTheThreeAxisBaker) {
    const struct {
        std::vector<std::string> options;
        size_t size;
        uint32_t crc;
    } golden[] = {{{"--up", "z", "--embed-image", "--layout", "raw"}, 5080, 0x9f1f2babu},
                  {{"--up", "y", "--quantize"}, 1408, 0x1bebf7b6u},
                  {{"--up", "x", "--algo", "ils", "--seed", "3", "--layout", "raw"}, 1680, 0x00735694u},
                  {{"--up", "auto", "--layout", "raw"}, 1680, 0xaf7ecda1u}};
    for (const auto& g : golden) {
        std::vector<std::string> args = {kCrossPng, kCrossObj, "-o", path("cross.seam")};
        args.insert(args.end(), g.options.begin(), g.options.end());
        const st::ChildRun run = bake(args);
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const std::vector<uint8_t> bytes = read_bytes(path("cross.seam"));
        EXPECT_EQ(bytes.size(), g.size) << g.options[1];
        EXPECT_EQ(crc_without_tool_version(bytes), g.crc) << g.options[1];
        EXPECT_EQ(bytes[6] | bytes[7] << 8, 0) << "version_minor";
    }
}

TEST_F(ViewBake, TheDefaultEndsOnTheViewTheImageShows) {
    const std::string mesh = write_box(path("box.obj"));
    const vap::ViewRotation drawn = vap::view_from_angles(vap::MeshUp::Y, 40, 20, 35);
    draw_box_seen(drawn, path("box.png"));
    const st::ChildRun run = bake({path("box.png"), mesh, "-o", path("box.seam"), "--report", path("box.json")});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json report = read_json(path("box.json"));
    const json& view = report["view"];
    EXPECT_EQ(report["options"]["view"], "auto");
    EXPECT_TRUE(report["options"]["up"].is_null());
    EXPECT_GT(view["score"].get<double>(), 0.95);
    EXPECT_FALSE(view["axis_aligned"].get<bool>());
    EXPECT_EQ(view["next_candidates"].size(), 5u);
    for (const json& c : view["next_candidates"]) EXPECT_LE(c["score"].get<double>(), view["score"].get<double>() + 0.02);
    EXPECT_GE(view["seconds"].get<double>(), 0.0);
    // The stages' seconds, each stage by its name in docs/vap.md, within the search's.
    double stages = 0;
    for (const char* stage : {"rough", "coarse", "refined", "ranked", "preferred", "polished"}) {
        ASSERT_TRUE(view["stage_seconds"][stage].is_number()) << stage;
        EXPECT_GE(view["stage_seconds"][stage].get<double>(), 0.0) << stage;
        stages += view["stage_seconds"][stage].get<double>();
    }
    EXPECT_EQ(view["stage_seconds"].size(), 6u);
    EXPECT_GT(stages, 0.0);
    EXPECT_LE(stages, view["seconds"].get<double>());
    EXPECT_GT(view["views_scored"].get<int>(), 10000);
    EXPECT_FALSE(report["inputs"]["line_art"].get<bool>());
    EXPECT_TRUE(report["best"]["shape_iou"].is_null());
    vap::ViewRotation chosen;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) chosen.m[r][k] = view["matrix"][r][k].get<double>();
    for (int k = 0; k < 3; ++k) EXPECT_EQ(view["direction"][k].get<double>(), chosen.m[2][k]);

    // The file carries the same rotation (VIEW; in the default compact layout, format 1.2).
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_file(path("box.seam").c_str(), nullptr, &asset, nullptr), SEAM_OK);
    seam_info info;
    seam_asset_get_info(asset, &info);
    EXPECT_EQ(info.version_minor, 2);
    EXPECT_TRUE(info.has_view);
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(info.view[r][k], chosen.m[r][k]);
    seam_asset_free(asset);

    // f of every result, recomputed from the mesh file's vertices turned by the reported matrix.
    std::vector<std::array<double, 3>> turned;
    std::ifstream obj(mesh);
    for (std::string tag; obj >> tag;) {
        if (tag != "v") {
            std::getline(obj, tag);
            continue;
        }
        double x, y, z;
        obj >> x >> y >> z;
        const vap::Vec3 v = chosen.to_view({x, y, z});
        turned.push_back({v.x, v.y, v.z});
    }
    ASSERT_EQ(turned.size(), 8u);
    std::vector<std::array<double, 2>> corners;
    for (const json& c : report["corners"]) corners.push_back({c[0].get<double>(), c[1].get<double>()});
    for (const json& r : report["results"]) {
        const double f = recompute_f(corners, turned, r["assignment"].get<std::vector<int>>(), report["options"]["w1"].get<double>());
        EXPECT_NEAR(r["objective"].get<double>(), f, 1e-9) << r["algorithm"];
    }
}

// The same box drawn as an outline, 4 pixels wide: the search scores the shape the outline encloses and ends
// on a view as like the drawing as the filled one's (docs/vap.md, "Line art").
TEST_F(ViewBake, AnOutlinedDrawingEndsOnTheViewItShows) {
    const std::string mesh = write_box(path("box.obj"));
    const vap::ViewRotation drawn = vap::view_from_angles(vap::MeshUp::Y, 40, 20, 35);
    draw_box_seen(drawn, path("outline.png"), 4);
    const st::ChildRun run = bake({path("outline.png"), mesh, "-o", path("outline.seam"), "--report", path("outline.json"), "--algo", "greedy"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json report = read_json(path("outline.json"));
    const json& view = report["view"];
    EXPECT_TRUE(report["inputs"]["line_art"].get<bool>());
    EXPECT_GT(view["score"].get<double>(), 0.95);
    EXPECT_FALSE(view["axis_aligned"].get<bool>());
    // The flat state spreads over the box's outline, and is measured against that shape: no warning that
    // t = 0 will not look like the drawing, though its IoU with the thin strokes themselves is low.
    EXPECT_GT(report["best"]["shape_iou"].get<double>(), bake::kPoorCoverageIou);
    EXPECT_LT(report["best"]["iou"].get<double>(), report["best"]["shape_iou"].get<double>());
    for (const json& w : report["warnings"]) EXPECT_EQ(w.get<std::string>().find("covers the image poorly"), std::string::npos) << w;
}

TEST_F(ViewBake, NamedViewsAndAnglesAreTaken) {
    const struct {
        std::vector<std::string> options;
        int version_minor;
        vap::ViewRotation expected;
    } cases[] = {{{"--view", "front"}, 0, vap::ViewRotation()},
                 {{"--view", "top"}, 0, vap::legacy_view(vap::UpAxis::Y)},
                 {{"--view", "30,10,5"}, 1, vap::view_from_angles(vap::MeshUp::Y, 30, 10, 5)},
                 {{"--view", "front", "--mesh-up", "z"}, 1, *vap::named_view(vap::MeshUp::Z, "front")}};
    for (const auto& c : cases) {
        // The raw layout: a legacy view stays 1.0 bytes, any other adds VIEW (1.1).
        std::vector<std::string> args = {kCrossPng, kCrossObj, "-o", path("cross.seam"), "--report", path("cross.json"), "--layout", "raw"};
        args.insert(args.end(), c.options.begin(), c.options.end());
        const st::ChildRun run = bake(args);
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const json report = read_json(path("cross.json"));
        EXPECT_EQ(report["options"]["view"], c.options[1]);
        EXPECT_FALSE(report["view"].contains("score"));  // no search
        seam_asset* asset = nullptr;
        ASSERT_EQ(seam_asset_load_file(path("cross.seam").c_str(), nullptr, &asset, nullptr), SEAM_OK);
        seam_info info;
        seam_asset_get_info(asset, &info);
        EXPECT_EQ(info.version_minor, c.version_minor) << c.options[1];
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) {
                EXPECT_EQ(report["view"]["matrix"][r][k].get<double>(), c.expected.m[r][k]) << c.options[1];
                EXPECT_EQ(info.view[r][k], c.expected.m[r][k]) << c.options[1];
            }
        seam_asset_free(asset);
    }
}

TEST_F(ViewBake, BadViewsAreUsageErrors) {
    for (const std::vector<std::string>& bad : {std::vector<std::string>{"--view", "sideways"}, {"--view", "30"},
                                                {"--view", "0,95"}, {"--view", "front", "--up", "z"}, {"--mesh-up", "x"}}) {
        std::vector<std::string> args = {kCrossPng, kCrossObj, "-o", path("bad.seam")};
        args.insert(args.end(), bad.begin(), bad.end());
        const st::ChildRun run = bake(args);
        EXPECT_EQ(run.exit_code, 2) << bad[1];
        EXPECT_TRUE(run.err.find("--view") != std::string::npos || run.err.find("--up") != std::string::npos ||
                    run.err.find("--mesh-up") != std::string::npos)
            << run.err;
        EXPECT_FALSE(fs::exists(path("bad.seam")));
    }
}

}  // namespace
