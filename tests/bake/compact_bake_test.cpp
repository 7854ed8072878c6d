// The compact layout as seamless-bake writes it by default (docs/format.md, "The compact layout"): against
// the raw layout of the same bake, both ends within the stated bounds (t = 0: under half a pixel of the
// image; t = 1: under 1/4096 of the target box's largest side), on the Cross and on a case never seen
// before, along legacy and oblique views; and the layout options.
#include "bake_process.h"
#include "compact_samples.h"
#include "prism_case.h"
#include "test_dir.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace st = seamless::testing;

namespace {

const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";
const std::string kCrossObj = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";

std::vector<uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

struct Asset {
    seam_asset* asset = nullptr;
    seam_info info{};
    explicit Asset(const std::string& path) {
        seam_diagnostic d;
        EXPECT_EQ(seam_asset_load_file(path.c_str(), nullptr, &asset, &d), SEAM_OK) << path << ": " << d.message;
        seam_asset_get_info(asset, &info);
    }
    ~Asset() { seam_asset_free(asset); }
    Asset(const Asset&) = delete;
    Asset& operator=(const Asset&) = delete;
};

class CompactBake : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = st::fresh_test_dir(std::string("compact_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    st::ChildRun bake(std::vector<std::string> args) const { return st::run_child(SEAMLESS_BAKE_EXE, args, path("err.txt")); }

    // Bakes image + mesh with `extra` twice, the default layout and --layout raw, and compares them.
    st::TransitionDistance bake_both(const std::string& image, const std::string& mesh, const std::vector<std::string>& extra,
                                     const std::vector<std::string>& compact_extra = {}) {
        std::vector<std::string> compact = {image, mesh, "-o", path("c.seam"), "--algo", "greedy", "-q"};
        std::vector<std::string> raw = {image, mesh, "-o", path("r.seam"), "--algo", "greedy", "-q", "--layout", "raw"};
        compact.insert(compact.end(), extra.begin(), extra.end());
        compact.insert(compact.end(), compact_extra.begin(), compact_extra.end());
        raw.insert(raw.end(), extra.begin(), extra.end());
        const st::ChildRun a = bake(compact), b = bake(raw);
        EXPECT_EQ(a.exit_code, 0) << a.err;
        EXPECT_EQ(b.exit_code, 0) << b.err;
        Asset c(path("c.seam")), r(path("r.seam"));
        if (!c.asset || !r.asset) return {};
        EXPECT_EQ(c.info.version_minor, 2);
        EXPECT_NE(r.info.version_minor, 2);
        EXPECT_LT(fs::file_size(path("c.seam")), fs::file_size(path("r.seam")));
        seam_image_fit fit;
        EXPECT_EQ(seam_image_fit_compute(r.asset, &fit, nullptr), SEAM_OK);
        return st::compare_transitions(r.asset, c.asset, fit.pixels_per_unit);
    }

    void expect_within_bounds(const st::TransitionDistance& d, const std::string& what) {
        EXPECT_TRUE(d.one_to_one) << what;
        EXPECT_TRUE(d.same_triangles) << what;
        EXPECT_LT(d.flat_pixels, 0.5) << what;
        EXPECT_LT(d.target_fraction, 1.0 / 4096) << what;
    }

    fs::path dir_;
};

TEST_F(CompactBake, TheCrossWithinBothBoundsAlongEveryKindOfView) {
    for (const std::vector<std::string>& view : {std::vector<std::string>{}, {"--up", "z"}, {"--up", "y", "--no-flip-y"},
                                                 {"--view", "30,20,10"}, {"--view", "-75,-40"}}) {
        std::string what;
        for (const std::string& s : view) what += s + " ";
        expect_within_bounds(bake_both(kCrossPng, kCrossObj, view), what);
    }
}

TEST_F(CompactBake, ANewPrismWithinBothBounds) {
    const st::PrismCase prism =
        st::write_prism_case({{20, 30}, {100, 18}, {118, 70}, {84, 120}, {60, 92}, {26, 110}}, 140, 0.8, dir_.string(), "p");
    expect_within_bounds(bake_both(prism.image_path, prism.mesh_path, {"--view", "10,35"}), "prism");
}

TEST_F(CompactBake, TheBoundCheckCatchesACoarseGrid) {
    // 9 bits: half a step on three axes is sqrt(3) / 2 / 511 of the side, above 1/4096.
    const st::TransitionDistance d = bake_both(kCrossPng, kCrossObj, {"--up", "z"}, {"--position-bits", "9"});
    EXPECT_TRUE(d.one_to_one);
    EXPECT_GT(d.target_fraction, 1.0 / 4096);
}

TEST_F(CompactBake, LayoutOptions) {
    const std::vector<std::string> common = {kCrossPng, kCrossObj, "--up", "z", "-q"};
    auto with = [&](std::vector<std::string> extra, const std::string& out) {
        std::vector<std::string> args = common;
        args.push_back("-o");
        args.push_back(path(out));
        args.insert(args.end(), extra.begin(), extra.end());
        return bake(args);
    };
    ASSERT_EQ(with({"--quantize"}, "q1.seam").exit_code, 0);
    ASSERT_EQ(with({"--layout", "quantized"}, "q2.seam").exit_code, 0);
    EXPECT_EQ(read_bytes(path("q1.seam")), read_bytes(path("q2.seam")));
    ASSERT_EQ(with({}, "c1.seam").exit_code, 0);
    ASSERT_EQ(with({"--layout", "compact"}, "c2.seam").exit_code, 0);
    EXPECT_EQ(read_bytes(path("c1.seam")), read_bytes(path("c2.seam")));
    EXPECT_EQ(read_bytes(path("c1.seam"))[6], 2) << "version_minor";
    const st::ChildRun both = with({"--quantize", "--layout", "raw"}, "x.seam");
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
    const st::ChildRun bad = with({"--layout", "tiny"}, "y.seam");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_FALSE(fs::exists(path("x.seam")) || fs::exists(path("y.seam")));
}

}  // namespace
