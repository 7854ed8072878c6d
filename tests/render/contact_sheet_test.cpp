// platform's render_contact_sheet creating its own context (none is current in this process), from an
// asset and from a path, as seamless-bake --preview calls it. In a binary of its own: LeakSanitizer's exit
// scan crashed (Mesa's dynamic TLS after its contexts came and went, "Tracer caught signal 11") when this
// test shared a process with seamless_play_test.cpp's many in-process bakes.
#include "baked_seam.h"
#include "seam_test_assets.h"
#include "test_dir.h"
#include "seamless_platform/headless_gl.h"
#include "seamless_platform/preview.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace seamless::rt_testing;
using seamless::render_testing::baked_seam;

class ContactSheet : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = seamless::testing::fresh_test_dir("contact_sheet", /*remove_at_exit=*/true);
        seam_ = (dir_ / "cross.seam").string();
        baked_seam(cross_png(), cross_obj(), seam_);  // the real pipeline, image embedded
    }
    fs::path dir_;
    std::string seam_;
};

TEST_F(ContactSheet, TheFunctionMakesItsOwnContext) {
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_file(seam_.c_str(), nullptr, &asset, nullptr), SEAM_OK);
    seamless::platform::SheetOptions o;
    o.frames = 6;
    o.columns = 3;
    o.frame.width = 80;
    o.frame.height = 60;
    const std::string sheet = (dir_ / "preview.png").string();
    std::string error;
    ASSERT_TRUE(seamless::platform::render_contact_sheet(asset, sheet, o, &error)) << error;
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;
    ASSERT_TRUE(seamless::platform::read_image_rgba(sheet, &w, &h, &rgba, &error)) << error;
    EXPECT_EQ(w, 3 * 80 + 4 * 4);
    EXPECT_EQ(h, 2 * 60 + 3 * 4);
    EXPECT_FALSE(seamless::platform::render_contact_sheet(asset, (dir_ / "no/such/dir/x.png").string(), o, &error));
    EXPECT_NE(error.find("x.png"), std::string::npos) << error;
    seam_asset_free(asset);
    // From a path, as seamless-bake --preview calls it.
    const std::string from_path = (dir_ / "from_path.png").string();
    ASSERT_TRUE(seamless::platform::render_contact_sheet(seam_, from_path, o, &error)) << error;
    std::vector<uint8_t> again;
    ASSERT_TRUE(seamless::platform::read_image_rgba(from_path, &w, &h, &again, &error));
    EXPECT_TRUE(again == rgba) << "same asset, same sheet";
    const std::string missing = (dir_ / "missing.seam").string();
    EXPECT_FALSE(seamless::platform::render_contact_sheet(missing, from_path, o, &error));
    EXPECT_NE(error.find(missing), std::string::npos) << error;
}

}  // namespace
