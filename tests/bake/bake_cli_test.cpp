// seamless-bake as a user runs it: the Cross example, a case never seen before checked by an independent
// recomputation of docs/vap.md, read-back of the .seam, determinism, and every bad input with its exit code,
// its message and no output file.
#include "io/obj_mesh.h"
#include "bake_process.h"
#include "map_case.h"
#include "prism_case.h"
#include "test_dir.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct BakeRun {
    int exit_code;
    std::string err;
};

class BakeTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = seamless::testing::fresh_test_dir(std::string("bake_") + info->name());
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    // Runs seamless-bake ARGS through the shell (in the folder `cwd` when given).
    BakeRun run_bake(const std::string& args, const std::string& cwd = "") const {
        const std::string err = path("stderr.txt");
        const std::string command = (cwd.empty() ? "" : "cd '" + cwd + "' && ") + std::string(SEAMLESS_BAKE_EXE) + " " + args +
                                    " 2>" + err + " >/dev/null";
        const int status = std::system(command.c_str());
        std::ifstream in(err);
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, std::string(std::istreambuf_iterator<char>(in), {})};
    }

    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name)) << text;
        return path(name);
    }

    // An antialiased map of `buildings` footprints in a `size`-pixel image: map.png and map.obj, and the
    // bake of them with `options` writing m.seam and m.json.
    BakeRun bake_map(int buildings, int size, const std::string& options) const {
        seamless::testing::MapOptions map;
        map.buildings = buildings;
        map.size = size;
        map.antialias = true;
        seamless::testing::write_map_case(seamless::testing::make_map_case(map), dir_.string());
        return run_bake(path("map.png") + " " + path("map.obj") + " -o " + path("m.seam") + " --report " + path("m.json") +
                        " --quiet " + options);
    }

    fs::path dir_;
};

const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";
const std::string kCrossObj = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";

json read_json(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in);
}

std::vector<uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// docs/vap.md written out once more, independently of offline_tool/src/vap: f1, f2 and f of an assignment.
struct Recomputed {
    double f1, f2, f;
};
Recomputed recompute(const std::vector<std::array<double, 2>>& c, const std::vector<double>& v, const std::vector<int>& a,
                     double w1, bool flip_y) {
    const size_t m = v.size() / 3, n = c.size();
    auto sq2 = [](double x, double y) { return x * x + y * y; };
    double dc = 0, dv = 0;
    for (size_t k = 0; k < n; ++k)
        for (size_t l = 0; l < n; ++l) dc = std::max(dc, sq2(c[k][0] - c[l][0], c[k][1] - c[l][1]));
    for (size_t k = 0; k < m; ++k)
        for (size_t l = 0; l < m; ++l) {
            const double dx = v[3 * k] - v[3 * l], dy = v[3 * k + 1] - v[3 * l + 1], dz = v[3 * k + 2] - v[3 * l + 2];
            dv = std::max(dv, dx * dx + dy * dy + dz * dz);
        }
    double f1 = 0;
    for (size_t i = 0; i < m; ++i)
        for (size_t j = i + 1; j < m; ++j) {
            const double aij = sq2(c[a[i]][0] - c[a[j]][0], c[a[i]][1] - c[a[j]][1]) / dc;
            const double dx = v[3 * i] - v[3 * j], dy = v[3 * i + 1] - v[3 * j + 1], dz = v[3 * i + 2] - v[3 * j + 2];
            const double bij = (dx * dx + dy * dy + dz * dz) / dv;
            const double top = std::max(aij, bij);
            f1 += top > 0 ? std::fabs(aij - bij) / top : 0;
        }
    double ax = 1e300, ay = 1e300, dx = -1e300, dy = -1e300, mx0 = 1e300, my0 = 1e300, mx1 = -1e300, my1 = -1e300,
           mz = 1e300;
    for (const auto& p : c) ax = std::min(ax, p[0]), ay = std::min(ay, p[1]), dx = std::max(dx, p[0]), dy = std::max(dy, p[1]);
    for (size_t i = 0; i < m; ++i) {
        mx0 = std::min(mx0, v[3 * i]), mx1 = std::max(mx1, v[3 * i]);
        my0 = std::min(my0, v[3 * i + 1]), my1 = std::max(my1, v[3 * i + 1]);
        mz = std::min(mz, v[3 * i + 2]);
    }
    auto g = [&](int k) {
        const double gx = mx0 + (c[k][0] - ax) / (dx - ax) * (mx1 - mx0);
        const double gy = my0 + (flip_y ? dy - c[k][1] : c[k][1] - ay) / (dy - ay) * (my1 - my0);
        return std::array<double, 3>{gx, gy, mz};
    };
    double r = 0, snap = 0;
    for (size_t k = 0; k < m; ++k)
        for (size_t l = 0; l < m; ++l) {
            const auto p = g(a[k]);
            r = std::max(r, sq2(p[0] - v[3 * l], p[1] - v[3 * l + 1]) + std::pow(p[2] - v[3 * l + 2], 2));
        }
    for (size_t i = 0; i < m; ++i) {
        const auto p = g(a[i]);
        snap += sq2(p[0] - v[3 * i], p[1] - v[3 * i + 1]) + std::pow(p[2] - v[3 * i + 2], 2);
    }
    const double f2 = r > 0 ? snap / r : 0;
    return {f1, f2, 2 * w1 / (m * (m - 1.0)) * f1 + (1 - w1) / m * f2};
}

TEST_F(BakeTest, CrossExampleBakesAndReadsBack) {
    // The raw layout keeps the mesh's vertex order, so the file compares with the OBJ vertex by vertex (the
    // default compact layout against the raw one: CompactBake.*).
    const BakeRun run = run_bake(kCrossPng + " " + kCrossObj + " -o " + path("cross.seam") + " --report " + path("r.json") +
                         " --algo all --quiet --layout raw");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json report = read_json(path("r.json"));
    EXPECT_EQ(report["inputs"]["vertex_count"], 24);
    EXPECT_EQ(report["inputs"]["triangle_count"], 44);
    EXPECT_EQ(report["inputs"]["image_width"], 256);
    EXPECT_EQ(report["corners"].size(), 12u);  // the plus sign's 12 outline corners
    ASSERT_EQ(report["results"].size(), 5u);
    const char* reasons[] = {"constructed", "local_optimum", "local_optimum", "schedule_end", "no_improvement"};
    for (size_t k = 0; k < 5; ++k) EXPECT_EQ(report["results"][k]["stop_reason"], reasons[k]);
    // The peak memory, measured and predicted (docs/errors.md, "Memory"): a process of some MiB, below the
    // prediction (LimitsTest.PredictedPeakBoundsTheMeasuredPeak checks how close, in the release build).
    const uint64_t peak = report["memory"]["peak_bytes"], predicted = report["memory"]["predicted_peak_bytes"];
    EXPECT_GT(peak, 4u << 20);
    EXPECT_GT(predicted, 64u << 20);

    seam_asset* asset = nullptr;
    seam_diagnostic d;
    ASSERT_EQ(seam_asset_load_file(path("cross.seam").c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
    seam_info info;
    seam_asset_get_info(asset, &info);
    EXPECT_EQ(info.vertex_count, 24u);
    EXPECT_EQ(info.corner_count, 12u);
    EXPECT_DOUBLE_EQ(info.objective, report["best"]["objective"].get<double>());
    const seamless::bake::Mesh mesh = seamless::bake::load_obj_mesh(kCrossObj);
    const json& best = report["results"][report["best"]["index"].get<size_t>()];
    for (size_t i = 0; i < 24; ++i) {
        for (int a = 0; a < 3; ++a)
            EXPECT_EQ(seam_asset_target_positions(asset)[i * 3 + a], static_cast<float>(mesh.positions[i * 3 + a]));
        EXPECT_EQ(seam_asset_assignment(asset)[i], best["assignment"][i].get<uint32_t>());
        // UV = the assigned corner's pixel centre as a texture coordinate (docs/format.md, UV00).
        const json& corner = report["corners"][best["assignment"][i].get<size_t>()];
        EXPECT_FLOAT_EQ(seam_asset_uvs(asset)[i * 2 + 0], static_cast<float>((corner[0].get<double>() + 0.5) / 256));
        EXPECT_FLOAT_EQ(seam_asset_uvs(asset)[i * 2 + 1], static_cast<float>((corner[1].get<double>() + 0.5) / 256));
        // The flat state lies at the mesh's lowest z (eq. 4.2) and, for the Cross, exactly under the
        // vertex's outline corner: the matching found puts each vertex on its own corner.
        EXPECT_FLOAT_EQ(seam_asset_flat_positions(asset)[i * 3 + 2], 0.0f);
        EXPECT_NEAR(seam_asset_flat_positions(asset)[i * 3 + 0], mesh.positions[i * 3 + 0], 0.02);
        EXPECT_NEAR(seam_asset_flat_positions(asset)[i * 3 + 1], mesh.positions[i * 3 + 1], 0.02);
    }
    seam_asset_free(asset);
}

TEST_F(BakeTest, UnseenCaseObjectivesMatchAnIndependentRecomputation) {
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(200, 5, 0.45, 0.3), 200, 0.4,
                                                          dir_.string(), "star");
    for (const std::string& extra : {std::string(""), std::string(" --no-flip-y --w1 0.3")}) {
        const BakeRun run = run_bake(star.image_path + " " + star.mesh_path + " -o " + path("star.seam") + " --report " +
                             path("star.json") + " --algo all --quiet --seed 7 --up z" + extra);
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const json report = read_json(path("star.json"));
        std::vector<std::array<double, 2>> corners;
        for (const json& c : report["corners"]) corners.push_back({c[0].get<double>(), c[1].get<double>()});
        EXPECT_GE(corners.size(), 10u);
        const seamless::bake::Mesh mesh = seamless::bake::load_obj_mesh(star.mesh_path);
        const double w1 = report["options"]["w1"];
        const bool flip = report["options"]["flip_y"];
        EXPECT_EQ(flip, extra.empty());
        for (const json& r : report["results"]) {
            const std::vector<int> a = r["assignment"].get<std::vector<int>>();
            ASSERT_EQ(a.size(), mesh.vertex_count());
            const Recomputed x = recompute(corners, mesh.positions, a, w1, flip);
            EXPECT_NEAR(r["objective"].get<double>(), x.f, 1e-6) << r["algorithm"];
            EXPECT_NEAR(r["f1"].get<double>(), x.f1, 1e-6 * std::max(1.0, x.f1)) << r["algorithm"];
            EXPECT_NEAR(r["f2"].get<double>(), x.f2, 1e-6 * std::max(1.0, x.f2)) << r["algorithm"];
        }
        EXPECT_TRUE(fs::exists(path("star.seam")));
    }
}

TEST_F(BakeTest, QuantisedPositionsReadBackWithinOneStep) {
    ASSERT_EQ(run_bake(kCrossPng + " " + kCrossObj + " -o " + path("q.seam") + " --quantize --embed-image -q").exit_code, 0);
    ASSERT_EQ(run_bake(kCrossPng + " " + kCrossObj + " -o " + path("f.seam") + " -q --layout raw").exit_code, 0);
    seam_asset *q = nullptr, *f = nullptr;
    ASSERT_EQ(seam_asset_load_file(path("q.seam").c_str(), nullptr, &q, nullptr), SEAM_OK);
    ASSERT_EQ(seam_asset_load_file(path("f.seam").c_str(), nullptr, &f, nullptr), SEAM_OK);
    seam_info info;
    seam_asset_get_info(f, &info);
    for (size_t i = 0; i < 24 * 3; ++i) {
        const float extent = info.bounds_max[i % 3] - info.bounds_min[i % 3];
        EXPECT_NEAR(seam_asset_flat_positions(q)[i], seam_asset_flat_positions(f)[i], extent / 65535.0 + 1e-7);
        EXPECT_NEAR(seam_asset_target_positions(q)[i], seam_asset_target_positions(f)[i], extent / 65535.0 + 1e-7);
    }
    size_t image_size = 0;
    ASSERT_NE(seam_asset_image(q, &image_size), nullptr);
    EXPECT_EQ(image_size, fs::file_size(kCrossPng));
    EXPECT_EQ(seam_asset_image(f, &image_size), nullptr);
    seam_asset_free(q);
    seam_asset_free(f);
}

TEST_F(BakeTest, SameInputsGiveByteIdenticalFilesWhateverTheThreads) {
    // 1,600 vertices x 20 corners: large enough that the gain table's passes are split over threads.
    std::string obj, corners = "{\"corners\": [";
    for (int j = 0; j < 40; ++j)
        for (int i = 0; i < 40; ++i)
            obj += "v " + std::to_string(i * 0.1) + " " + std::to_string(j * 0.1) + " " + std::to_string(((i * 7 + j * 3) % 11) * 0.05) + "\n";
    obj += "f 1 2 41\n";  // a mesh needs a triangle to be played
    for (int k = 0; k < 20; ++k)
        corners += (k ? ", [" : "[") + std::to_string((k * 37) % 250) + ", " + std::to_string((k * 91) % 250) + "]";
    const std::string mesh = write("grid.obj", obj), corner_file = write("grid.json", corners + "]}");
    const std::string common = kCrossPng + " " + mesh + " --corners " + corner_file +
                               " --algo all --sa-steps 20000 --ils-patience 3 --seed 3 -q ";
    ASSERT_EQ(run_bake(common + "--threads 1 -o " + path("a.seam")).exit_code, 0);
    ASSERT_EQ(run_bake(common + "--threads 2 -o " + path("b.seam")).exit_code, 0);
    ASSERT_EQ(run_bake(common + "--threads 3 -o " + path("c.seam")).exit_code, 0);
    EXPECT_EQ(read_bytes(path("a.seam")), read_bytes(path("b.seam")));
    EXPECT_EQ(read_bytes(path("b.seam")), read_bytes(path("c.seam")));
    EXPECT_GT(read_bytes(path("a.seam")).size(), 1600u * 2);  // every vertex, at a few bytes each (compact layout)
}

TEST_F(BakeTest, TransparentBackgroundCountsAsBackground) {
    const auto cross = seamless::testing::write_prism_case(seamless::testing::cross_outline(128), 128, 0.5,
                                                           dir_.string(), "clear", /*transparent=*/true);
    ASSERT_EQ(run_bake(cross.image_path + " " + cross.mesh_path + " -o " + path("t.seam") + " --report " + path("t.json") + " -q")
                  .exit_code,
              0);
    EXPECT_EQ(read_json(path("t.json"))["corners"].size(), 12u);
}

// docs/vap.md, "The foreground F": an alpha channel of one value (an opaque RGBA export) says nothing, so the
// colours decide as for RGB (the whole image counted as foreground: greedy's IoU was 0.445); an alpha that
// varies counts from its least to its largest value (a faint cross of alpha 20 on 10 had IoU 0).
TEST_F(BakeTest, AnAlphaChannelCountsOnlyWhenItVaries) {
    const cv::Mat rgb = cv::imread(kCrossPng, cv::IMREAD_COLOR);
    ASSERT_FALSE(rgb.empty());
    cv::Mat opaque, faint;
    cv::cvtColor(rgb, opaque, cv::COLOR_BGR2BGRA);
    faint = opaque.clone();
    for (int y = 0; y < faint.rows; ++y)
        for (int x = 0; x < faint.cols; ++x) {
            const cv::Vec3b c = rgb.at<cv::Vec3b>(y, x);
            faint.at<cv::Vec4b>(y, x)[3] = (c[0] < 200 || c[1] < 200 || c[2] < 200) ? 20 : 10;  // the cross, faintly
        }
    ASSERT_TRUE(cv::imwrite(path("opaque.png"), opaque));
    ASSERT_TRUE(cv::imwrite(path("faint.png"), faint));
    for (const std::string name : {"opaque", "faint"}) {
        const BakeRun run = run_bake(path(name + ".png") + " " + kCrossObj + " -o " + path(name + ".seam") + " --report " +
                                     path(name + ".json") + " -q");
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const json report = read_json(path(name + ".json"));
        EXPECT_GT(report["results"][0]["iou"].get<double>(), 0.95) << name;  // greedy puts the cross on the cross
    }
}

TEST_F(BakeTest, CornersFromAFile) {
    const std::string corners = write("c.json", R"({"corners": [[32, 96], [224, 96], [224, 160], [32, 160]]})");
    ASSERT_EQ(run_bake(kCrossPng + " " + kCrossObj + " --corners " + corners + " -o " + path("c.seam") + " --report " +
                   path("c.report.json") + " -q")
                  .exit_code,
              0);
    const json report = read_json(path("c.report.json"));
    EXPECT_EQ(report["corners"], json::parse("[[32.0, 96.0], [224.0, 96.0], [224.0, 160.0], [32.0, 160.0]]"));
    EXPECT_EQ(report["options"]["detector"]["method"], "file");
}

// A bad input: its exit code, a message naming the file and the problem, and no output written (an
// existing output keeps its bytes).
TEST_F(BakeTest, BadInputsGiveTheirExitCodeAMessageAndNoOutput) {
    const std::string blank = path("blank.png");
    {
        // An image with no corners: one flat colour, written as a real PNG.
        const auto c = seamless::testing::write_prism_case({{10, 10}, {11, 10}, {11, 11}}, 64, 1, dir_.string(), "tiny");
        fs::rename(c.image_path, blank);  // a 1-pixel triangle: at most one corner-like spot
    }
    const std::string not_image = write("not_image.png", "this is text, not a PNG");
    const std::string no_vertices = write("empty.obj", "# no vertices\n");
    const std::string nan = write("nan.obj", "v 0 0 0\nv nan 1 0\nv 1 1 0\nf 1 2 3\n");
    const std::string bad_face = write("badface.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n");
    const std::string same = write("same.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n");
    const std::string bad_json = write("bad.json", "{\"corners\": [[1, 2], [3]]}");
    const std::string one_corner = write("one.json", "{\"corners\": [[5, 5]]}");
    const std::string out = path("out.seam");
    struct Case {
        std::string args;
        int exit_code;
        std::string file, message;
    };
    const std::vector<Case> cases = {
        {path("missing.png") + " " + kCrossObj, 1, "missing.png", "cannot open"},
        {kCrossPng + " " + path("missing.obj"), 1, "missing.obj", "cannot open"},
        {not_image + " " + kCrossObj, 1, "not_image.png", "not an image"},
        {kCrossPng + " " + no_vertices, 1, "empty.obj", "no vertices"},
        {kCrossPng + " " + nan, 1, "nan.obj", "non-finite"},
        {kCrossPng + " " + bad_face, 1, "badface.obj", "refers to vertex 7"},
        {kCrossPng + " " + same, 1, "same.obj", "degenerate"},
        {blank + " " + kCrossObj, 1, "blank.png", "at least 2 distinct corners"},
        {kCrossPng + " " + kCrossObj + " --corners " + bad_json, 1, "bad.json", "corner 1"},
        {kCrossPng + " " + kCrossObj + " --corners " + one_corner, 1, "one.json", "at least 2"},
        {kCrossPng + " " + kCrossObj + " --w1 2", 2, "", "w1"},
        {kCrossPng + " " + kCrossObj + " --algo magic", 2, "", "algo"},
        {kCrossPng + " " + kCrossObj + " --no-such-option", 2, "", "no-such-option"},
        {kCrossPng, 2, "", "mesh"},
#if SEAMLESS_HAVE_PREVIEW
        {kCrossPng + " " + kCrossObj + " --preview " + path("sheet.jpg"), 2, "sheet.jpg", "written as PNG"},
#else
        {kCrossPng + " " + kCrossObj + " --preview " + path("sheet.png"), 2, "--preview", "built without it"},
#endif
    };
    for (const Case& c : cases) {
        for (bool existing : {false, true}) {
            fs::remove(out);
            if (existing) write("out.seam", "keep me");
            const BakeRun run = run_bake(c.args + " -o " + out + " --report " + path("out.json") + " -q");
            EXPECT_EQ(run.exit_code, c.exit_code) << c.args << "\n" << run.err;
            EXPECT_NE(run.err.find(c.file), std::string::npos) << run.err;
            EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
            EXPECT_FALSE(fs::exists(path("out.json"))) << c.args;
            if (existing) {
                std::ifstream in(out);
                EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me") << c.args;
            } else {
                EXPECT_FALSE(fs::exists(out)) << c.args;
            }
            for (const auto& entry : fs::directory_iterator(dir_))  // no temporary left behind
                EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
        }
    }
}

TEST_F(BakeTest, UnwritableOutputIsExitCodeThreeAndLeavesNothing) {
    const BakeRun run = run_bake(kCrossPng + " " + kCrossObj + " -o " + path("no/such/dir/out.seam") + " -q");
    EXPECT_EQ(run.exit_code, 3) << run.err;
    EXPECT_NE(run.err.find("no/such/dir/out.seam"), std::string::npos) << run.err;
}

// A flat logo saved as JPEG rings at every edge; the outlines are read through mean-shift filtering
// (image_corners.cpp), so auto keeps the contour detector and the Cross at quality 90 and 30 gives its 12
// vertices within 0.5 px of the PNG's (it gave 0 outline vertices, and auto fell back to Shi-Tomasi).
TEST_F(BakeTest, AJpegsOutlinesGiveItsVertices) {
    const cv::Mat cross = cv::imread(kCrossPng, cv::IMREAD_COLOR);
    ASSERT_FALSE(cross.empty());
    ASSERT_EQ(run_bake(kCrossPng + " " + kCrossObj + " -o " + path("p.seam") + " --report " + path("p.json") + " --algo greedy -q").exit_code, 0);
    const json lossless = read_json(path("p.json"))["corners"];
    ASSERT_EQ(lossless.size(), 12u);
    for (int quality : {90, 30}) {
        const std::string jpeg = path("cross" + std::to_string(quality) + ".jpg");
        ASSERT_TRUE(cv::imwrite(jpeg, cross, {cv::IMWRITE_JPEG_QUALITY, quality}));
        const BakeRun run = run_bake(jpeg + " " + kCrossObj + " -o " + path("c.seam") + " --report " + path("c.json") + " --algo greedy -q");
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const json report = read_json(path("c.json"));
        EXPECT_EQ(report["options"]["detector"]["method"], "contour") << quality;
        const json& corners = report["corners"];
        ASSERT_EQ(corners.size(), 12u) << quality << ": " << corners.dump();
        for (const json& want : lossless) {
            double nearest = 1e9;
            for (const json& got : corners)
                nearest = std::min(nearest, std::hypot(got[0].get<double>() - want[0].get<double>(), got[1].get<double>() - want[1].get<double>()));
            EXPECT_LT(nearest, 0.5) << quality << ": " << want.dump();
        }
    }
}

// A mesh read from a pipe (a FIFO, or `<(generator)` in a shell) bakes as the file does: the check for a
// swapped argument reads only regular files, since a pipe's bytes read there would be gone for the loader.
TEST_F(BakeTest, AMeshFromAPipeBakes) {
    // (With the pipe's bytes read twice, the loader reopened the FIFO and waited for a writer for ever: the
    // timeout makes that a failure, exit 124.)
    ASSERT_EQ(mkfifo(path("mesh.obj").c_str(), 0644), 0);
    const std::string bake = "timeout 60 " + std::string(SEAMLESS_BAKE_EXE) + " -q " + kCrossPng + " " + path("mesh.obj") +
                             " -o " + path("p.seam");
    const int status = std::system((bake + " & cat " + kCrossObj + " > " + path("mesh.obj") + "; wait $!").c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    ASSERT_EQ(run_bake(kCrossPng + " " + kCrossObj + " -o " + path("f.seam") + " -q").exit_code, 0);
    EXPECT_EQ(read_bytes(path("p.seam")), read_bytes(path("f.seam"))) << "the same file as from the OBJ itself";
}

// An output that is a link replaces the link's target and keeps the link; one that is a FIFO (or a device
// such as /dev/null) is written through, and stays what it was.
TEST_F(BakeTest, OutputsThroughALinkOrIntoAFifo) {
    write("target.seam", "old");
    fs::create_symlink(path("target.seam"), path("link.seam"));
    BakeRun run = run_bake(kCrossPng + " " + kCrossObj + " -o " + path("link.seam") + " --algo greedy -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::is_symlink(path("link.seam")));
    std::ifstream target(path("target.seam"), std::ios::binary);
    const std::string seam{std::istreambuf_iterator<char>(target), {}};
    EXPECT_EQ(seam.substr(0, 4), "SEAM");

    // Held open both ways, the FIFO takes the bake's write at once (the file is far below a pipe's buffer)
    // and reads back without blocking; a bake that replaced it would leave nothing to read, not a hang.
    ASSERT_EQ(mkfifo(path("pipe").c_str(), 0644), 0);
    const int pipe_fd = open(path("pipe").c_str(), O_RDWR | O_NONBLOCK);
    ASSERT_GE(pipe_fd, 0);
    run = run_bake(kCrossPng + " " + kCrossObj + " -o " + path("pipe") + " --report " + path("pipe.json") + " --algo greedy -q");
    std::string piped;
    char chunk[4096];
    for (ssize_t got; (got = read(pipe_fd, chunk, sizeof chunk)) > 0;) piped.append(chunk, static_cast<size_t>(got));
    close(pipe_fd);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::is_fifo(path("pipe")));
    EXPECT_EQ(piped, seam);  // the same bake, byte for byte
    EXPECT_TRUE(fs::exists(path("pipe.json")));
}

// An output on an input's path, or two outputs on one path, are refused before anything is written, however
// the path is spelt; a glTF's external buffer counts as an input once the mesh is read (exit 3 then).
TEST_F(BakeTest, NoOutputOverwritesAnInputOrAnotherOutput) {
    fs::copy_file(kCrossPng, path("img.png"));
    fs::copy_file(kCrossObj, path("mesh.obj"));
    // A one-triangle glTF whose buffer is another file's: b.gltf reads a.bin.
    {
        const float xyz[9] = {0, 0, 0, 1, 0, 0, 1, 1, 0};
        const uint16_t idx[4] = {0, 1, 2, 0};
        std::ofstream bin(path("a.bin"), std::ios::binary);
        bin.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
        bin.write(reinterpret_cast<const char*>(idx), sizeof idx);
    }
    write("b.gltf", R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "a.bin", "byteLength": 44}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}], "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}], "scene": 0})");
    const auto snapshot = [&] {
        std::vector<std::pair<std::string, std::string>> files;
        for (const auto& entry : fs::directory_iterator(dir_)) {
            if (entry.path().filename() == "stderr.txt") continue;
            std::ifstream in(entry.path(), std::ios::binary);
            files.emplace_back(entry.path().filename().string(), std::string(std::istreambuf_iterator<char>(in), {}));
        }
        std::sort(files.begin(), files.end());
        return files;
    };
    const auto before = snapshot();
    const std::string img = path("img.png"), mesh = path("mesh.obj");
    struct Case {
        std::string args;
        int exit_code;
        std::string message;
    };
    const Case cases[] = {
        {img + " " + mesh + " -o " + img, 2, "-o " + img + " would overwrite the input image"},
        {img + " " + mesh + " -o " + (dir_ / "." / "mesh.obj").string(), 2, "would overwrite the input mesh"},
        {img + " " + mesh + " -o " + path("x.seam") + " --report " + img, 2, "--report " + img + " would overwrite the input image"},
        {img + " " + mesh + " -o " + path("x.seam") + " --preview " + mesh, 2, "would overwrite the input mesh"},
        {img + " " + mesh + " -o " + path("a.seam") + " --report " + path("a.seam"), 2, "would overwrite -o " + path("a.seam")},
        {img + " " + mesh + " -o " + path("x.seam") + " --report " + path("c.json") + " --preview " + path("sub/../c.json"), 2,
         "--preview " + path("sub/../c.json") + " would overwrite --report " + path("c.json")},
        {img + " " + mesh + " -o " + path("x.seam") + " --gltf " + path("m.gltf") + " --report " + path("m.bin"), 2,
         "--gltf's buffer " + path("m.bin") + " would overwrite --report"},
        {img + " " + path("b.gltf") + " -o " + path("a.bin"), 3, "-o " + path("a.bin") + " would overwrite a file the input mesh reads"},
    };
    for (const Case& c : cases) {
        const BakeRun run = run_bake(c.args + " -q");
        EXPECT_EQ(run.exit_code, c.exit_code) << c.args << "\n" << run.err;
        EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << "\n" << run.err;
        EXPECT_EQ(snapshot(), before) << c.args;  // nothing written, nothing changed
    }
    // Relative names, run in the folder, of outputs that do not exist yet: a bare name is the same file as
    // its "./" or "sub/../" spelling (the report used to land in a.seam, exit 0).
    const Case relative[] = {
        {"img.png mesh.obj -o a.seam --report ./a.seam", 2, "--report ./a.seam would overwrite -o a.seam"},
        {"img.png mesh.obj -o x.glb --gltf ./x.glb", 2, "--gltf ./x.glb would overwrite -o x.glb"},
        {"img.png mesh.obj -o a.seam --preview sub/../a.seam", 2, "--preview sub/../a.seam would overwrite -o a.seam"},
        {"img.png mesh.obj -o ../" + dir_.filename().string() + "/a.seam --report a.seam", 2, "--report a.seam would overwrite -o ../"},
        {"./img.png mesh.obj -o a.seam --report img.png", 2, "--report img.png would overwrite the input image"},
    };
    for (const Case& c : relative) {
        const BakeRun run = run_bake(c.args + " -q", dir_.string());
        EXPECT_EQ(run.exit_code, c.exit_code) << c.args << "\n" << run.err;
        EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << "\n" << run.err;
        EXPECT_EQ(snapshot(), before) << c.args;
    }
}

// A file name given empty is bad usage, for an input or an output: -o "" used to fail only after the
// searches (exit 3), --report "" to write no report and say nothing.
TEST_F(BakeTest, AnEmptyFileNameIsBadUsage) {
    const std::string out = " -o " + path("out.seam");
    const std::pair<std::string, std::string> cases[] = {
        {kCrossPng + " " + kCrossObj + " -o ''", "-o was given an empty file name"},
        {kCrossPng + " " + kCrossObj + out + " --report ''", "--report was given an empty file name"},
        {kCrossPng + " " + kCrossObj + out + " --preview ''", "--preview was given an empty file name"},
        {kCrossPng + " " + kCrossObj + out + " --gltf ''", "--gltf was given an empty file name"},
        {kCrossPng + " " + kCrossObj + out + " --corners ''", "--corners was given an empty file name"},
        {"'' " + kCrossObj + out, "the image was given an empty file name"},
        {kCrossPng + " ''" + out, "the mesh was given an empty file name"},
    };
    for (const auto& [args, message] : cases) {
        const BakeRun run = run_bake(args + " -q");
        EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
        EXPECT_EQ(run.err, "seamless-bake: " + message + "\n") << args;
        EXPECT_FALSE(fs::exists(path("out.seam"))) << args;
    }
}

// Identical triangles (the same three vertices) cover the same pixels, and f3 depends only on their union:
// 1,000,000 copies of one of the Cross's triangles change no figure of the bake (the coverage model keeps
// each distinct triangle once; every move of the copies' vertices re-rasterised them all, 204 s). The view
// is given: --view auto's silhouettes are another matter.
TEST_F(BakeTest, DuplicateTrianglesChangeNoFigure) {
    std::ifstream cross(kCrossObj);
    std::string obj{std::istreambuf_iterator<char>(cross), {}};
    const std::string plain = write("plain.obj", obj);
    for (int k = 0; k < 1000000; ++k) obj += k % 2 ? "f 1 2 3\n" : "f 3 1 2\n";
    const std::string copies = write("copies.obj", obj);
    // --view auto too: its silhouettes and the simplified mesh of its first stages take each triangle once
    // (meshopt_simplify of the 1,000,000 copies ran for more than a minute).
    for (const std::string view : {"front", "auto"}) {
        const std::string common = " --view " + view + " --algo greedy --algo ls-best -q";
        ASSERT_EQ(run_bake(kCrossPng + " " + plain + " -o " + path("p.seam") + " --report " + path("p.json") + common).exit_code, 0);
        const BakeRun run = run_bake(kCrossPng + " " + copies + " -o " + path("c.seam") + " --report " + path("c.json") + common);
        ASSERT_EQ(run.exit_code, 0) << run.err;
        json p = read_json(path("p.json")), c = read_json(path("c.json"));
        EXPECT_EQ(c["inputs"]["triangle_count"].get<int>(), p["inputs"]["triangle_count"].get<int>() + 1000000);
        for (json* report : {&p, &c}) (*report)["view"].erase("seconds"), (*report)["view"].erase("stage_seconds");  // times may differ
        EXPECT_EQ(c["view"], p["view"]) << view;
        ASSERT_EQ(p["results"].size(), c["results"].size());
        for (size_t k = 0; k < p["results"].size(); ++k) {
            const json &a = p["results"][k], &b = c["results"][k];
            EXPECT_EQ(a["f3"], b["f3"]) << view << " " << a["algorithm"];
            EXPECT_EQ(a["iou"], b["iou"]) << view << " " << a["algorithm"];
            EXPECT_EQ(a["searched"], b["searched"]) << view << " " << a["algorithm"];
            EXPECT_EQ(a["assignment"], b["assignment"]) << view << " " << a["algorithm"];
        }
    }
}

TEST_F(BakeTest, CtrlCStopsTheSearchAndWritesTheBestFound) {
    // A search that would run for minutes: full re-evaluation of a 900-vertex grid.
    std::string obj;
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 30; ++i) obj += "v " + std::to_string(i) + " " + std::to_string(j) + " " + std::to_string((i * j) % 7) + "\n";
    obj += "f 1 2 31\n";
    const std::string mesh = write("grid.obj", obj);
    const std::string out = path("int.seam"), report = path("int.json");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        const int null = open("/dev/null", O_WRONLY);
        dup2(null, 2);
        execl(SEAMLESS_BAKE_EXE, SEAMLESS_BAKE_EXE, kCrossPng.c_str(), mesh.c_str(), "-o", out.c_str(), "--report",
              report.c_str(), "--algo", "greedy", "--algo", "ls-first", "--algo", "ils", "--eval", "full", "-q",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait until the bake catches Ctrl-C (however slow its start, e.g. under the sanitizers), then a little
    // longer so that the search is under way (greedy is instant; the first full evaluations take a while).
    ASSERT_TRUE(seamless::testing::wait_until_catching(child, SIGINT));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_EQ(kill(child, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    const json r = read_json(report);
    EXPECT_TRUE(r["interrupted"].get<bool>());
    ASSERT_EQ(r["results"].size(), 2u);  // ils never started
    EXPECT_EQ(r["results"][1]["stop_reason"], "interrupted");
    // What the search minimises (F, docs/vap.md) is no worse than the greedy start.
    EXPECT_LE(r["results"][1]["searched"].get<double>(), r["results"][0]["searched"].get<double>());
    seam_asset* asset = nullptr;
    EXPECT_EQ(seam_asset_load_file(out.c_str(), nullptr, &asset, nullptr), SEAM_OK);
    seam_asset_free(asset);
}

#if SEAMLESS_HAVE_PREVIEW
TEST_F(BakeTest, PreviewRendersAContactSheetThroughHeadlessEgl) {
    const BakeRun run = run_bake(kCrossPng + " " + kCrossObj + " -o " + path("p.seam") + " --embed-image --preview " +
                                 path("sheet.png") + " --preview-frames 5 --preview-size 96 -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const cv::Mat sheet = cv::imread(path("sheet.png"), cv::IMREAD_COLOR);
    ASSERT_FALSE(sheet.empty());
    EXPECT_GE(sheet.rows, 96);
    EXPECT_GE(sheet.cols, 5 * 96);
    // Each frame shows the orange cross on white: count strongly coloured pixels in each fifth.
    for (int frame = 0; frame < 5; ++frame) {
        int coloured = 0;
        for (int y = 0; y < sheet.rows; ++y)
            for (int x = frame * sheet.cols / 5; x < (frame + 1) * sheet.cols / 5; ++x) {
                const cv::Vec3b p = sheet.at<cv::Vec3b>(y, x);
                if (p[2] > p[0] + 60) ++coloured;  // red well above blue
            }
        EXPECT_GT(coloured, 96 * 96 / 10) << "frame " << frame;
    }
}
#endif

// docs/vap.md, "The flat state": the flat state is the image's layout at one scale on both axes, so a
// wide image (a 300 x 100 px bar) and a cube (a square footprint) give a flat state of the bar's aspect and
// of the footprint's area, and the runtime's image fit is a similarity: t = 1 draws the cube square (with
// g's two scales the cube was drawn three times as wide as tall).
TEST_F(BakeTest, AWideImageKeepsItsAspectAndTheMeshItsShape) {
    cv::Mat bar(160, 400, CV_8UC3, cv::Scalar(255, 255, 255));
    bar(cv::Rect(50, 30, 300, 100)).setTo(cv::Scalar(40, 90, 200));
    ASSERT_TRUE(cv::imwrite(path("bar.png"), bar));
    const std::string cube = write("cube.obj",
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                   "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                                   "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
    const BakeRun run = run_bake(path("bar.png") + " " + cube + " -o " + path("bar.seam") + " --up z -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    ASSERT_EQ(seam_asset_load_file(path("bar.seam").c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
    const float* flat = seam_asset_flat_positions(asset);
    float lo[2] = {flat[0], flat[1]}, hi[2] = {flat[0], flat[1]};
    for (int i = 0; i < 8; ++i)
        for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], flat[i * 3 + a]), hi[a] = std::max(hi[a], flat[i * 3 + a]);
    const double width = hi[0] - lo[0], height = hi[1] - lo[1];
    EXPECT_NEAR(width / height, 3.0, 0.03) << width << " x " << height;  // the bar: 300 x 100 px
    EXPECT_NEAR(width * height, 1.0, 1e-4);                                          // the cube's footprint
    EXPECT_NEAR(0.5 * (lo[0] + hi[0]), 0.5, 1e-5);                                   // centred on it
    EXPECT_NEAR(0.5 * (lo[1] + hi[1]), 0.5, 1e-5);
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(asset, &fit, nullptr), SEAM_OK);
    EXPECT_NEAR(fit.to_pixels[0][0], -fit.to_pixels[1][1], 1e-6 * fit.pixels_per_unit);  // y flipped, same scale
    EXPECT_NEAR(fit.to_pixels[0][1], 0.0, 1e-6 * fit.pixels_per_unit);
    EXPECT_NEAR(fit.to_pixels[1][0], 0.0, 1e-6 * fit.pixels_per_unit);
    seam_asset_free(asset);
}

// The runtime's image fit is relative to the mesh's size: a cube of side 2e-9 maps every flat vertex onto
// its texture coordinate's pixel as a unit cube does (an absolute 1e-6 in the fit drew nothing).
TEST_F(BakeTest, ATinyMeshFitsTheImageAsAUnitOneDoes) {
    const std::string cube = write("tiny.obj",
                                   "v 0 0 0\nv 2e-9 0 0\nv 2e-9 2e-9 0\nv 0 2e-9 0\nv 0 0 2e-9\nv 2e-9 0 2e-9\nv 2e-9 2e-9 2e-9\n"
                                   "v 0 2e-9 2e-9\nf 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                                   "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
    const BakeRun run = run_bake(kCrossPng + " " + cube + " -o " + path("tiny.seam") + " --up z -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    ASSERT_EQ(seam_asset_load_file(path("tiny.seam").c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
    seam_image_fit fit;
    ASSERT_EQ(seam_image_fit_compute(asset, &fit, nullptr), SEAM_OK);
    const float* flat = seam_asset_flat_positions(asset);
    const float* uv = seam_asset_uvs(asset);
    for (int i = 0; i < 8; ++i) {
        const double x = flat[i * 3 + fit.axis_u], y = flat[i * 3 + fit.axis_v];
        EXPECT_NEAR(fit.to_pixels[0][0] * x + fit.to_pixels[0][1] * y + fit.to_pixels[0][2], uv[i * 2] * 256.0, 0.01) << i;
        EXPECT_NEAR(fit.to_pixels[1][0] * x + fit.to_pixels[1][1] * y + fit.to_pixels[1][2], uv[i * 2 + 1] * 256.0, 0.01) << i;
    }
    seam_asset_free(asset);
}

// A vertex no face uses is kept (the thesis counts it) but named in a warning, on stderr and in the report;
// the Cross has none.
TEST_F(BakeTest, AVertexNoFaceUsesIsNamedInAWarning) {
    std::ifstream in(kCrossObj);
    const std::string stray = write("stray.obj", std::string(std::istreambuf_iterator<char>(in), {}) + "v 40 40 40\n");
    const BakeRun run = run_bake(kCrossPng + " " + stray + " -o " + path("s.seam") + " --report " + path("s.json"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string text = "1 of the mesh's 25 vertices is used by no face";
    EXPECT_NE(run.err.find("warning: " + text), std::string::npos) << run.err;
    const json warnings = read_json(path("s.json"))["warnings"];
    ASSERT_EQ(warnings.size(), 1u) << warnings.dump();
    EXPECT_EQ(warnings[0].get<std::string>().rfind(text, 0), 0u) << warnings.dump();
    ASSERT_EQ(run_bake(kCrossPng + " " + kCrossObj + " -o " + path("c.seam") + " --report " + path("c.json") + " -q").exit_code, 0);
    EXPECT_TRUE(read_json(path("c.json"))["warnings"].empty());
}

// A mesh whose vertices all lie on one line still has a flat state with area (it is the image's layout),
// so t = 0 shows the image (g maps every corner onto the line: the flat state drew nothing).
TEST_F(BakeTest, ACollinearMeshStillShowsTheImageAtTheStart) {
    const std::string line = write("line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n");
    const BakeRun run = run_bake(kCrossPng + " " + line + " -o " + path("line.seam") + " --up z -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    ASSERT_EQ(seam_asset_load_file(path("line.seam").c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
    const float* flat = seam_asset_flat_positions(asset);
    float lo_y = flat[1], hi_y = flat[1];
    for (int i = 0; i < 4; ++i) lo_y = std::min(lo_y, flat[i * 3 + 1]), hi_y = std::max(hi_y, flat[i * 3 + 1]);
    seam_asset_free(asset);
    EXPECT_GT(hi_y - lo_y, 0.1);  // the cross's corners span 3 units across when its width maps onto 0..3
}

// A bake that succeeds but will not look right says so, in the report and on stderr even with --quiet: a
// mesh whose triangles have no area (t = 1 draws nothing), a flat state covering under half of the image
// (IoU below kPoorCoverageIou: one triangle under the cross). A good bake says nothing.
TEST_F(BakeTest, WarnsOfAMeshWithNoAreaAndOfAPoorCover) {
    struct Case {
        std::string name, mesh;
        std::vector<std::string> warnings;  // each a part of one warning, in order
    };
    const std::vector<Case> cases = {
        {"line", write("line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n"), {"every triangle of the mesh has zero area"}},
        {"triangle", write("triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
         {"the written flat state covers the image poorly (IoU 0.", "t = 0 will not look like the image"}},
        {"cross", kCrossObj, {}},
    };
    for (const Case& c : cases) {
        // Seen from +Z: --view auto would find a view of the triangle that covers the cross better.
        const BakeRun run = run_bake(kCrossPng + " " + c.mesh + " -o " + path(c.name + ".seam") + " --report " +
                                     path(c.name + ".json") + " -q --up z");
        ASSERT_EQ(run.exit_code, 0) << c.name << ": " << run.err;
        const json warnings = read_json(path(c.name + ".json"))["warnings"];
        if (c.warnings.empty()) {
            EXPECT_TRUE(warnings.empty()) << c.name << ": " << warnings.dump();
            EXPECT_EQ(run.err, "") << c.name;
            continue;
        }
        std::string all;
        for (const json& w : warnings) all += w.get<std::string>() + "\n";
        for (const std::string& part : c.warnings) {
            EXPECT_NE(all.find(part), std::string::npos) << c.name << ": " << all;
            EXPECT_NE(run.err.find(part), std::string::npos) << c.name << ": " << run.err;
        }
        EXPECT_NE(run.err.find("seamless-bake: warning: "), std::string::npos) << c.name;
    }
}

// An OBJ under another mesh format's name is read as the OBJ it is (the name alone refuses only files with
// no OBJ vertex record: docs/errors.md, 2b).
TEST_F(BakeTest, AnObjNamedLikeAnotherFormatIsRead) {
    std::ifstream in(kCrossObj, std::ios::binary);
    const std::string mesh = write("cross.stl", std::string(std::istreambuf_iterator<char>(in), {}));
    const BakeRun run = run_bake(kCrossPng + " " + mesh + " -o " + path("c.seam") + " -q");
    EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST_F(BakeTest, HelpAndVersion) {
    ASSERT_EQ(std::system((std::string(SEAMLESS_BAKE_EXE) + " --help >" + path("help.txt")).c_str()), 0);
    std::ifstream help_file(path("help.txt"));
    const std::string help(std::istreambuf_iterator<char>(help_file), {});
    // Value names and defaults a reader can use, not CLI11's type and validator labels.
    for (const char* noise : {"TEXT:", "FLOAT:", "INT:", "UINT", "=[]", "1099511627776", "NONNEGATIVE", "POSITIVE", "Excludes:"})
        EXPECT_EQ(help.find(noise), std::string::npos) << noise << "\n" << help;
    for (const char* shown : {"--algo greedy|ls-first|ls-best|sa|ils|all ...", "--time-limit NUMBER", "--threads N", "(default 0.5)",
                              "--view TEXT", "Not with --up.", "-o,--output TEXT", "(required)", "(default 14)"})
        EXPECT_NE(help.find(shown), std::string::npos) << shown << "\n" << help;
    const BakeRun version = run_bake("--version");
    EXPECT_EQ(version.exit_code, 0);
}

}  // namespace

// docs/vap.md, "The fidelity term": every result carries the figures; the written result is the lowest F
// and looks no worse than greedy (IoU within 0.002, no foreground left uncovered beyond greedy's: f4 = 0);
// --w3 0 is the thesis' objective; --view auto sees a Z-extruded prism from +z.
TEST_F(BakeTest, DefaultResultCoversTheImageAsWellAsGreedy) {
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(240, 7, 0.5, 0.2), 240, 0.5,
                                                          dir_.string(), "star7");
    for (const std::string& w3 : {std::string(""), std::string(" --w3 0")}) {
        const BakeRun run = run_bake(star.image_path + " " + star.mesh_path + " -o " + path("s.seam") + " --report " +
                                     path("s.json") + " --algo all --quiet" + w3);
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const json report = read_json(path("s.json"));
        // The prism drawn from +Z: seen straight on and upright (the front, or the back of its mirror image).
        EXPECT_TRUE(report["view"]["axis_aligned"].get<bool>() && report["view"]["upright"].get<bool>()) << report["view"].dump();
        const double weight = report["options"]["w3"];
        EXPECT_EQ(weight, w3.empty() ? 0.5 : 0.0);
        const json& results = report["results"];
        ASSERT_EQ(results[0]["algorithm"], "greedy");
        const double greedy_iou = results[0]["iou"];
        EXPECT_GT(greedy_iou, 0.9);
        size_t lowest = 0;
        for (size_t k = 0; k < results.size(); ++k) {
            const json& r = results[k];
            EXPECT_NEAR(r["f3"].get<double>(), 1.0 - r["iou"].get<double>(), 1e-12);
            EXPECT_GE(r["f4"].get<double>(), 0.0);
            EXPECT_NEAR(r["searched"].get<double>(),
                        r["objective"].get<double>() + weight * (r["f3"].get<double>() + 1000 * r["f4"].get<double>()), 1e-12);
            EXPECT_GT(r["psnr"].get<double>(), 10.0);
            EXPECT_GE(r["largest_corner_load"].get<int>(), 1);
            EXPECT_GE(r["flipped_triangles"].get<int>(), 0);
            if (r["searched"] < results[lowest]["searched"]) lowest = k;
            if (weight > 0) {
                EXPECT_GE(r["iou"].get<double>(), greedy_iou - 0.002) << r["algorithm"];
            }
        }
        EXPECT_EQ(report["best"]["index"].get<size_t>(), lowest);
        EXPECT_EQ(results[0]["f4"].get<double>(), 0.0);  // greedy is the guard's budget
        if (weight > 0) {
            EXPECT_EQ(results[lowest]["f4"].get<double>(), 0.0);
        }
    }
}

// --no-multilevel: ls-best descends from greedy on the full mesh alone. A prism of 2,200 vertices (above
// kMultilevelMinVertices) then takes other moves (the report's iterations count every level's), while a
// mesh below 2,000 vertices, which has no coarser levels, gives the same file either way.
TEST_F(BakeTest, NoMultilevelDescendsOnTheFullMeshAlone) {
    const auto disc = seamless::testing::write_prism_case(seamless::testing::star_outline(240, 550, 0.97, 0.1), 240, 0.5,
                                                          dir_.string(), "disc");
    ASSERT_GE(disc.vertex_count, 2000);
    const auto small = seamless::testing::write_prism_case(seamless::testing::star_outline(240, 7, 0.5, 0.2), 240, 0.5,
                                                           dir_.string(), "star");
    std::map<std::string, json> reports;
    for (const auto* c : {&disc, &small})
        for (const std::string& flag : {std::string(""), std::string(" --no-multilevel")}) {
            const std::string name = (c == &disc ? "disc" : "star") + std::string(flag.empty() ? "" : "_single");
            const BakeRun run = run_bake(c->image_path + " " + c->mesh_path + " -o " + path(name + ".seam") + " --report " +
                                         path(name + ".json") + " --algo ls-best --quiet --up z" + flag);
            ASSERT_EQ(run.exit_code, 0) << run.err;
            reports[name] = read_json(path(name + ".json"));
            EXPECT_EQ(reports[name]["options"]["multilevel"].get<bool>(), flag.empty()) << name;
        }
    const auto ls_best = [&](const std::string& name) {
        for (const json& r : reports[name]["results"])
            if (r["algorithm"] == "ls-best") return r;
        ADD_FAILURE() << name << ": no ls-best result";
        return json();
    };
    EXPECT_NE(ls_best("disc")["iterations"], ls_best("disc_single")["iterations"]);
    EXPECT_EQ(ls_best("star")["assignment"], ls_best("star_single")["assignment"]);
    EXPECT_EQ(read_bytes(path("star.seam")), read_bytes(path("star_single.seam")));
}

// ls-best never ends above the greedy start it is given. On a map (300 buildings: 2,620 vertices, 1,310
// corners) greedy is near its optimum and a multilevel start is not (a cluster's vertices share one corner):
// taken as the start, it led ls-best to three times greedy's F. With fewer than kMultilevelRatio vertices
// a corner the multilevel start is not taken (takes_multilevel_start), so the map's ls-best is the
// single-level descent from greedy, move for move.
TEST_F(BakeTest, LsBestNeverEndsAboveGreedyOnAMap) {
    const BakeRun single = bake_map(300, 640, "--up z --no-multilevel");
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const json single_report = read_json(path("m.json"));
    const BakeRun run = bake_map(300, 640, "--up z");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json report = read_json(path("m.json"));
    ASSERT_GE(report["inputs"]["vertex_count"].get<int>(), 2000);  // enough vertices for the multilevel start
    ASSERT_GT(report["inputs"]["corner_count"].get<int>(), report["inputs"]["vertex_count"].get<int>() / 4);
    const json& results = report["results"];
    ASSERT_EQ(results.size(), 2u);
    ASSERT_EQ(results[0]["algorithm"], "greedy");
    EXPECT_LE(results[1]["searched"].get<double>(), results[0]["searched"].get<double>());
    EXPECT_EQ(results[1]["assignment"], single_report["results"][1]["assignment"]);
    EXPECT_EQ(results[1]["iterations"], single_report["results"][1]["iterations"]);
}

// A dense map (1,600 buildings, each a few pixels wide) ends on the side it is drawn from: on the search's
// 160-cell grid a building is about a cell wide and the mirror view (back, roll 180) scored higher; the final
// ranking on a grid that resolves the buildings tells them apart (docs/vap.md, "The view search").
TEST_F(BakeTest, ADenseMapEndsOnItsDrawnSide) {
    const BakeRun run = bake_map(1600, 1024, "--algo greedy");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json report = read_json(path("m.json"));
    EXPECT_EQ(report["view"]["name"], "front");
    EXPECT_GT(report["results"][0]["iou"].get<double>(), 0.95);  // its flat state covers the drawn buildings
}

// --up auto keeps the view whose silhouette looks like the image, not the one whose greedy flat state covers
// it best: a goblet (a lathe around z) drawn from the side. Its top view, a disc, snaps onto the side view's
// outline better than the side view does (greedy IoU 0.83 against 0.49), but its search stopped at IoU 0.84;
// the side view's reaches the image.
TEST_F(BakeTest, UpAutoKeepsTheViewThatLooksLikeTheImage) {
    // (height, radius) from the foot up: a foot, a thin stem, a wide bowl.
    const std::vector<std::array<double, 2>> profile = {{0, 0.65},   {0.05, 0.65}, {0.2, 0.25}, {1.35, 0.22}, {1.4, 0.8},
                                                        {1.55, 1.3}, {1.85, 2.0},  {2.4, 2.53}, {3.45, 2.53}};
    const int around = 32, rings = static_cast<int>(profile.size());
    std::string obj;
    char line[128];
    for (const auto& [z, r] : profile)
        for (int k = 0; k < around; ++k) {
            const double a = 2 * M_PI * k / around;
            std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", r * std::cos(a), r * std::sin(a), z);
            obj += line;
        }
    obj += "v 0 0 0\nv 0 0 3.45\n";
    const int foot = rings * around + 1, top = foot + 1;  // OBJ indices start at 1
    const auto at = [&](int ring, int k) { return ring * around + (k % around) + 1; };
    for (int l = 0; l + 1 < rings; ++l)
        for (int k = 0; k < around; ++k) {
            std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", at(l, k), at(l, k + 1), at(l + 1, k + 1), at(l, k),
                          at(l + 1, k + 1), at(l + 1, k));
            obj += line;
        }
    for (int k = 0; k < around; ++k) {
        std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", foot, at(0, k + 1), at(0, k), top, at(rings - 1, k),
                      at(rings - 1, k + 1));
        obj += line;
    }
    const std::string mesh = write("goblet.obj", obj);
    // The side view, upright: 100 pixels a unit, the foot at row 385.
    cv::Mat image(430, 600, CV_8UC3, cv::Scalar(255, 255, 255));
    std::vector<cv::Point> outline;
    for (const auto& [z, r] : profile) outline.emplace_back(cvRound(300 + 100 * r), cvRound(385 - 100 * z));
    for (auto it = profile.rbegin(); it != profile.rend(); ++it) outline.emplace_back(cvRound(300 - 100 * (*it)[1]), cvRound(385 - 100 * (*it)[0]));
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(200, 90, 40));
    ASSERT_TRUE(cv::imwrite(path("goblet.png"), image));

    const BakeRun run =
        run_bake(path("goblet.png") + " " + mesh + " -o " + path("g.seam") + " --report " + path("g.json") + " -q --up auto");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json report = read_json(path("g.json"));
    const json& trials = report["options"]["up_auto"];
    ASSERT_EQ(trials.size(), 3u);
    EXPECT_EQ(report["options"]["up"], "x");  // y sees it upside down, z from above
    for (const json& trial : trials)
        if (trial["up"] != "x") {
            EXPECT_LT(trial["view_iou"].get<double>(), trials[2]["view_iou"].get<double>()) << trial["up"];
        }
    EXPECT_GT(trials[2]["view_iou"].get<double>(), 0.98);
    EXPECT_GT(trials[0]["greedy_iou"].get<double>(), trials[2]["greedy_iou"].get<double>());  // the trap is still there
    const json& results = report["results"];
    ASSERT_EQ(results[1]["algorithm"], "ls-best");
    EXPECT_GT(results[1]["iou"].get<double>(), 0.99);
}

// The time limit covers the whole bake: spent before the searches start (here in reading the inputs and
// detecting corners), every search returns the greedy start with time_limit, and the bake still writes it.
TEST_F(BakeTest, TimeLimitSpentInSetUpReturnsTheGreedyStart) {
    const BakeRun run = run_bake(kCrossPng + " " + kCrossObj + " -o " + path("t.seam") + " --report " + path("t.json") +
                                 " --time-limit 0.0001 --algo greedy --algo ls-first --algo ls-best --algo sa --algo ils -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json results = read_json(path("t.json"))["results"];
    ASSERT_EQ(results.size(), 5u);
    for (size_t k = 1; k < results.size(); ++k) {
        EXPECT_EQ(results[k]["stop_reason"], "time_limit") << results[k]["algorithm"];
        EXPECT_EQ(results[k]["iterations"], 0) << results[k]["algorithm"];
        EXPECT_EQ(results[k]["searched"], results[0]["searched"]) << results[k]["algorithm"];
    }
    seam_asset* asset = nullptr;
    EXPECT_EQ(seam_asset_load_file(path("t.seam").c_str(), nullptr, &asset, nullptr), SEAM_OK);
    seam_asset_free(asset);
}
