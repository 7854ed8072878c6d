// The view as a rotation (docs/vap.md, "The view"; offline_tool/src/vap/view.h): the legacy --up views
// bit for bit, the named views of both conventions, angles and back, the 24 axis-aligned views, --view's
// parser.
#include "vap/view.h"
#include "vap/view_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace {

using namespace seamless::vap;

// R R^T = I and det R = +1, to 1e-12.
void expect_rotation(const ViewRotation& r) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double dot = 0;
            for (int k = 0; k < 3; ++k) dot += r.m[i][k] * r.m[j][k];
            EXPECT_NEAR(dot, i == j ? 1.0 : 0.0, 1e-12) << i << " " << j;
        }
    const auto& m = r.m;
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    EXPECT_NEAR(det, 1.0, 1e-12);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(View, LegacyViewsGiveTheOldCoordinatesBitForBit) {
    // The coordinates the baker wrote before views were rotations, -0.0 included.
    const double values[] = {1.5, -0.0, 0.0, -2.25, 1e-300, 3e30};
    for (double x : values)
        for (double y : values)
            for (double z : values) {
                const Vec3 old[3] = {{x, y, z}, {x, -z, y}, {y, z, x}};
                const UpAxis axes[3] = {UpAxis::Z, UpAxis::Y, UpAxis::X};
                for (int k = 0; k < 3; ++k) {
                    const Vec3 v = view_coordinates(axes[k], x, y, z);
                    EXPECT_TRUE(same_bits(v.x, old[k].x) && same_bits(v.y, old[k].y) && same_bits(v.z, old[k].z))
                        << up_axis_name(axes[k]) << " " << x << " " << y << " " << z;
                    const Vec3 back = legacy_view(axes[k]).to_mesh(v);
                    EXPECT_TRUE(same_bits(back.x, x) && same_bits(back.y, y) && same_bits(back.z, z)) << up_axis_name(axes[k]);
                }
            }
    for (UpAxis up : {UpAxis::Z, UpAxis::Y, UpAxis::X}) {
        expect_rotation(legacy_view(up));
        ASSERT_TRUE(legacy_axis_of(legacy_view(up)).has_value());
        EXPECT_EQ(*legacy_axis_of(legacy_view(up)), up);
    }
    EXPECT_FALSE(legacy_axis_of(view_from_angles(MeshUp::Y, 30, 10, 0)).has_value());
}

TEST(View, NamedViewsInTheYUpConvention) {
    // Towards the viewer: front +Z, back -Z, right +X, left -X, top +Y, bottom -Y; upright ones have +Y up.
    const struct {
        const char* name;
        double towards[3];
        double up[3];
    } expected[] = {{"front", {0, 0, 1}, {0, 1, 0}},  {"back", {0, 0, -1}, {0, 1, 0}}, {"right", {1, 0, 0}, {0, 1, 0}},
                    {"left", {-1, 0, 0}, {0, 1, 0}},  {"top", {0, 1, 0}, {0, 0, -1}},  {"bottom", {0, -1, 0}, {0, 0, 1}}};
    for (const auto& e : expected) {
        const std::optional<ViewRotation> v = named_view(MeshUp::Y, e.name);
        ASSERT_TRUE(v.has_value()) << e.name;
        expect_rotation(*v);
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(v->m[2][a], e.towards[a]) << e.name;
            EXPECT_EQ(v->m[1][a], e.up[a]) << e.name;
        }
        EXPECT_EQ(view_name(MeshUp::Y, *v), e.name);
        EXPECT_TRUE(axis_aligned(*v)) << e.name;
    }
    EXPECT_EQ(*named_view(MeshUp::Y, "front"), ViewRotation());
    EXPECT_EQ(*named_view(MeshUp::Y, "top"), legacy_view(UpAxis::Y));  // --up y was the top view of a Y-up mesh
    EXPECT_EQ(view_name(MeshUp::Y, legacy_view(UpAxis::X)).rfind("right, roll ", 0), 0u);
    EXPECT_FALSE(named_view(MeshUp::Y, "side").has_value());
}

TEST(View, NamedViewsInTheZUpConvention) {
    // Z-up, -Y in front (Blender's own axes): the front view looks along +Y with +Z up the screen.
    const ViewRotation front = *named_view(MeshUp::Z, "front");
    expect_rotation(front);
    const double right[3] = {1, 0, 0}, up[3] = {0, 0, 1}, towards[3] = {0, -1, 0};
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(front.m[0][a], right[a]);
        EXPECT_EQ(front.m[1][a], up[a]);
        EXPECT_EQ(front.m[2][a], towards[a]);
    }
    EXPECT_EQ(*named_view(MeshUp::Z, "top"), ViewRotation());  // from +Z, +Y up: the thesis' view
    EXPECT_TRUE(upright(MeshUp::Z, front));
    EXPECT_FALSE(upright(MeshUp::Y, front));  // read as a Y-up mesh, the same rotation is its bottom view
}

TEST(View, AnglesGoThereAndBack) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> azimuth(-179, 179), elevation(-89, 89), roll(-179, 179);
    for (MeshUp up : {MeshUp::Y, MeshUp::Z})
        for (int k = 0; k < 200; ++k) {
            const double az = azimuth(random), el = elevation(random), ro = roll(random);
            const ViewRotation v = view_from_angles(up, az, el, ro);
            expect_rotation(v);
            const ViewAngles a = view_angles(up, v);
            EXPECT_NEAR(a.azimuth, az, 1e-9);
            EXPECT_NEAR(a.elevation, el, 1e-9);
            EXPECT_NEAR(a.roll, ro, 1e-9);
        }
    // Roll turns the picture counter-clockwise: screen-right moves towards screen-up.
    const ViewRotation turned = view_from_angles(MeshUp::Y, 0, 0, 90);
    const Vec3 x_axis = turned.to_view({1, 0, 0});
    EXPECT_NEAR(x_axis.x, 0, 1e-15);
    EXPECT_NEAR(x_axis.y, 1, 1e-15);
    // Elevation raises the eye: seen from 30 degrees above, the top of the mesh tips towards the viewer.
    EXPECT_GT(view_from_angles(MeshUp::Y, 0, 30, 0).to_view({0, 1, 0}).z, 0.49);
}

TEST(View, TheTwentyFourAxisAlignedViewsAreDistinct) {
    for (MeshUp up : {MeshUp::Y, MeshUp::Z}) {
        const std::vector<ViewRotation> views = axis_aligned_views(up);
        ASSERT_EQ(views.size(), 24u);
        for (size_t a = 0; a < views.size(); ++a) {
            expect_rotation(views[a]);
            EXPECT_TRUE(axis_aligned(views[a]));
            EXPECT_FALSE(view_name(up, views[a]).empty());
            for (size_t b = 0; b < a; ++b) EXPECT_FALSE(views[a] == views[b]) << a << " " << b;
        }
        EXPECT_EQ(views.front(), *named_view(up, "front"));
    }
    EXPECT_FALSE(axis_aligned(view_from_angles(MeshUp::Y, 45, 0, 0)));
    EXPECT_FALSE(axis_aligned(view_from_angles(MeshUp::Y, 0, 0, 1)));
}

TEST(View, UprightMeansTheMeshsUpPointsUpTheScreen) {
    EXPECT_TRUE(upright(MeshUp::Y, view_from_angles(MeshUp::Y, 35, 20, 0)));
    EXPECT_TRUE(upright(MeshUp::Y, *named_view(MeshUp::Y, "left")));
    EXPECT_FALSE(upright(MeshUp::Y, view_from_angles(MeshUp::Y, 35, 20, 5)));
    EXPECT_FALSE(upright(MeshUp::Y, *named_view(MeshUp::Y, "top")));  // from above, up points at the viewer
    EXPECT_TRUE(upright(MeshUp::Y, view_from_angles(MeshUp::Y, 10, -45, 0)));
    EXPECT_FALSE(upright(MeshUp::Y, view_from_angles(MeshUp::Y, 10, 46, 0)));  // more at the viewer than up
    EXPECT_FALSE(upright(MeshUp::Y, view_from_angles(MeshUp::Y, 0, 0, 180)));
}

TEST(View, ParsesAzimuthElevationAndRoll) {
    ViewAngles a;
    std::string error;
    ASSERT_TRUE(parse_view_angles("30,10", &a, &error)) << error;
    EXPECT_EQ(a.azimuth, 30);
    EXPECT_EQ(a.elevation, 10);
    EXPECT_EQ(a.roll, 0);
    ASSERT_TRUE(parse_view_angles("-45.5,-90,12", &a, &error)) << error;
    EXPECT_EQ(a.azimuth, -45.5);
    EXPECT_EQ(a.elevation, -90);
    EXPECT_EQ(a.roll, 12);
    for (const char* bad : {"", "30", "a,b", "30,100", "1,2,3,4", "nan,0", "inf,0", "30;10", "30,10,", "30,,10"}) {
        error.clear();
        EXPECT_FALSE(parse_view_angles(bad, &a, &error)) << bad;
        EXPECT_NE(error.find("--view"), std::string::npos) << bad;
    }
}

}  // namespace
