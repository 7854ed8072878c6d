// The corner detector through seamless-bake as a user runs it: `--detector auto|contour|shi-tomasi|harris`
// (and `--harris`), the report's `options.detector` fields, the note on stderr saying which limit bound
// Shi-Tomasi/Harris, `--max-corners` (0: none), and a map case made with seamless-make-case's library.
#include "map_case.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <sys/wait.h>

namespace fs = std::filesystem;
namespace drawn = seamless::testing;
using nlohmann::json;

namespace {

struct ToolRun {
    int exit_code;
    std::string err, out;
};

class DetectorCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / (std::string("seamless_detector_cli_") + info->name() + "_" + std::to_string(getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        drawn::MapOptions options;
        options.buildings = 30;
        options.size = 160;
        options.antialias = true;
        map_ = drawn::make_map_case(options);
        drawn::write_map_case(map_, dir_.string());
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    ToolRun run(const std::string& exe, const std::string& args) const {
        const std::string command = exe + " " + args + " 2>" + path("err.txt") + " >" + path("out.txt");
        const int status = std::system(command.c_str());
        std::ifstream err(path("err.txt")), out(path("out.txt"));
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, std::string(std::istreambuf_iterator<char>(err), {}),
                std::string(std::istreambuf_iterator<char>(out), {})};
    }
    ToolRun bake(const std::string& options) const {
        return run(SEAMLESS_BAKE_EXE, path("map.png") + " " + path("map.obj") + " -o " + path("map.seam") + " --report " +
                                          path("report.json") + " --algo greedy " + options);
    }
    json report() const {
        std::ifstream in(path("report.json"));
        return json::parse(in);
    }

    fs::path dir_;
    drawn::MapCase map_;
};

TEST_F(DetectorCliTest, DefaultsTakeTheContourDetectorAndFindEveryFootprintCorner) {
    const ToolRun r = bake("");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json rep = report();
    const json& detector = rep["options"]["detector"];
    EXPECT_EQ(detector["requested"], "auto");
    EXPECT_EQ(detector["method"], "contour");
    EXPECT_GE(detector["flat_share"].get<double>(), 0.5);
    EXPECT_EQ(detector["bound_by"], "outlines");
    EXPECT_EQ(detector["max_corners"], 0);
    EXPECT_NE(r.err.find("contour"), std::string::npos) << r.err;  // the summary says which detector ran

    const std::vector<drawn::Point2> truth = drawn::drawing_vertices(map_.drawing);
    ASSERT_EQ(rep["corners"].size(), truth.size());
    EXPECT_EQ(detector["candidates"].get<size_t>(), truth.size());
    for (const drawn::Point2& t : truth) {
        double best = INFINITY;
        for (const json& c : rep["corners"]) best = std::min(best, std::hypot(c[0].get<double>() - t.x, c[1].get<double>() - t.y));
        EXPECT_LE(best, 0.5) << "true vertex (" << t.x << ", " << t.y << ")";
    }
}

TEST_F(DetectorCliTest, ShiTomasiReportsWhichLimitBoundIt) {
    const ToolRun r = bake("--detector shi-tomasi --min-distance 30");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json rep = report();
    const json& detector = rep["options"]["detector"];
    EXPECT_EQ(detector["requested"], "shi-tomasi");
    EXPECT_EQ(detector["method"], "shi-tomasi");
    EXPECT_TRUE(detector["flat_share"].is_null());
    EXPECT_EQ(detector["bound_by"], "min_distance");
    EXPECT_GT(detector["candidates"].get<int>(), rep["inputs"]["corner_count"].get<int>());
    EXPECT_NE(r.err.find("note: shi-tomasi found"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bound by --min-distance 30"), std::string::npos) << r.err;

    const ToolRun q = bake("--detector shi-tomasi --min-distance 0 --quality 0.9");
    ASSERT_EQ(q.exit_code, 0) << q.err;
    EXPECT_EQ(report()["options"]["detector"]["bound_by"], "quality");
    EXPECT_NE(q.err.find("bound by --quality 0.9"), std::string::npos) << q.err;
}

TEST_F(DetectorCliTest, HarrisFlagIsAnAliasAndTheCapHolds) {
    ASSERT_EQ(bake("--harris --max-corners 12").exit_code, 0);
    EXPECT_EQ(report()["options"]["detector"]["method"], "harris");
    EXPECT_EQ(report()["options"]["detector"]["bound_by"], "max_corners");
    EXPECT_EQ(report()["inputs"]["corner_count"], 12);

    const ToolRun r = bake("--detector contour --max-corners 7");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(report()["options"]["detector"]["bound_by"], "max_corners");
    EXPECT_EQ(report()["inputs"]["corner_count"], 7);
    EXPECT_NE(r.err.find("--max-corners 7 kept the sharpest"), std::string::npos) << r.err;
}

TEST_F(DetectorCliTest, CornersFileSaysFile) {
    ASSERT_EQ(bake("--corners " + path("vertices.json")).exit_code, 0);  // vertices.json is a corners file
    EXPECT_EQ(report()["options"]["detector"]["method"], "file");
    EXPECT_EQ(report()["inputs"]["corner_count"].get<size_t>(), drawn::drawing_vertices(map_.drawing).size());
}

TEST_F(DetectorCliTest, BadDetectorIsBadUsageAndHelpShowsTheDefaults) {
    const ToolRun r = bake("--detector sobel");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--detector"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("map.seam")));
    const ToolRun help = run(SEAMLESS_BAKE_EXE, "--help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("--detector auto|contour|shi-tomasi|harris"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("(default auto)"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--max-corners"), std::string::npos);
}

TEST_F(DetectorCliTest, AnImageWithoutOutlinesIsBadInputWithAHint) {
    // A smooth ramp: no outline to trace and no corner to find, but not one flat colour (refused before any
    // detector runs: errors.md row 31b, checked at the end).
    cv::Mat ramp(64, 64, CV_8UC3);
    for (int y = 0; y < ramp.rows; ++y)
        for (int x = 0; x < ramp.cols; ++x) ramp.at<cv::Vec3b>(y, x) = cv::Vec3b(40, 80, static_cast<uint8_t>(100 + x / 2));
    ASSERT_TRUE(cv::imwrite(path("plain.png"), ramp));
    // The contour detector alone hints at the other; auto has tried it already (it falls back).
    const ToolRun r = run(SEAMLESS_BAKE_EXE, path("plain.png") + " " + path("map.obj") + " -o " + path("plain.seam") + " --detector contour");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("plain.png: found 0 corner(s)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("try --detector shi-tomasi"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("plain.seam")));
    const ToolRun automatic = run(SEAMLESS_BAKE_EXE, path("plain.png") + " " + path("map.obj") + " -o " + path("plain.seam"));
    EXPECT_EQ(automatic.exit_code, 1);
    EXPECT_NE(automatic.err.find("plain.png: found 0 corner(s)"), std::string::npos) << automatic.err;
    EXPECT_NE(automatic.err.find("so shi-tomasi instead"), std::string::npos) << automatic.err;
    EXPECT_NE(automatic.err.find("try a lower --quality"), std::string::npos) << automatic.err;
    EXPECT_FALSE(fs::exists(path("plain.seam")));
    const drawn::Drawing flat{64, 64, {120, 80, 40}, {}};  // one colour, no shape
    drawn::write_drawing(flat, false, dir_.string(), "flat");
    const ToolRun one_colour = run(SEAMLESS_BAKE_EXE, path("flat.png") + " " + path("map.obj") + " -o " + path("flat.seam"));
    EXPECT_EQ(one_colour.exit_code, 1);
    EXPECT_NE(one_colour.err.find("flat.png: found 0 corner(s)"), std::string::npos) << one_colour.err;
    EXPECT_NE(one_colour.err.find("the image is one flat colour"), std::string::npos) << one_colour.err;
    EXPECT_NE(one_colour.err.find("give --corners FILE.json"), std::string::npos) << one_colour.err;
    EXPECT_FALSE(fs::exists(path("flat.seam")));
}

TEST_F(DetectorCliTest, MakeCaseToolWritesTheThreeFiles) {
    const ToolRun r = run(SEAMLESS_MAKE_CASE_EXE, "--buildings 20 --size 128 --seed 3 -o " + path("made"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* name : {"map.png", "map.obj", "vertices.json"}) EXPECT_TRUE(fs::exists(path("made/") + name)) << name;
    std::ifstream in(path("made/vertices.json"));
    const json vertices = json::parse(in);
    size_t corners = 0;
    for (const json& fp : vertices["footprints"]) corners += fp["vertices"].size();
    EXPECT_EQ(vertices["corners"].size(), corners);
    EXPECT_EQ(vertices["footprints"].size(), 20u);
    // Bad usage and buildings that do not fit.
    EXPECT_EQ(run(SEAMLESS_MAKE_CASE_EXE, "--size 128").exit_code, 2);
    const ToolRun crowded = run(SEAMLESS_MAKE_CASE_EXE, "--buildings 5000 --size 128 -o " + path("crowded"));
    EXPECT_EQ(crowded.exit_code, 1);
    EXPECT_NE(crowded.err.find("do not fit"), std::string::npos) << crowded.err;
}

}  // namespace
