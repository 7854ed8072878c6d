// The in-memory Cross of the runtime's tests (tests/support/prism_mesh.h) is examples/cross/cross.obj as
// the baker loads it, every prism case's in-memory mesh is its OBJ's, and comments in an OBJ are comments.
#include "io/obj_mesh.h"
#include "io/input_error.h"
#include "prism_case.h"
#include "test_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

void expect_same_mesh(const seamless::bake::Mesh& loaded, const seamless::testing::PrismMesh& made, double tolerance) {
    ASSERT_EQ(loaded.positions.size(), made.positions.size());
    for (size_t i = 0; i < made.positions.size(); ++i) EXPECT_NEAR(loaded.positions[i], made.positions[i], tolerance) << i;
    EXPECT_EQ(loaded.indices, made.indices);
}

TEST(PrismMesh, TheCrossIsTheBundledExample) {
    expect_same_mesh(seamless::bake::load_obj_mesh(std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj"),
                     seamless::testing::cross_prism_mesh(), 0.0);
}

TEST(PrismMesh, APrismCaseMeshIsItsObj) {
    const std::string dir = (std::filesystem::temp_directory_path() / "seamless_prism_mesh").string();
    std::filesystem::create_directories(dir);
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(160, 7, 0.55, 0.2), 160, 0.3,
                                                          dir, "star");
    expect_same_mesh(seamless::bake::load_obj_mesh(star.mesh_path), star.mesh, 1e-5);  // the OBJ has 6 digits
    std::filesystem::remove_all(dir);
}

// A `#` after a record's numbers starts a comment (the face used to be refused: "face index '#' is not an
// integer"); the mesh is the same as without the comments, and an error still names its line.
TEST(ObjMesh, TrailingCommentsAreComments) {
    const std::filesystem::path dir = seamless::testing::fresh_test_dir("obj_comments", true);
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream((dir / name).string(), std::ios::binary) << text;
        return (dir / name).string();
    };
    const std::string plain = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
    const std::string commented = "# a square\nv 0 0 0 # origin\nv 1 0 0#x\r\nv 1 1 0\nv 0 1 0\n"
                                  "f 1 2 3 # the first half\n  f 1 3 4\t#\n";
    const seamless::bake::Mesh a = seamless::bake::load_obj_mesh(write("plain.obj", plain));
    const seamless::bake::Mesh b = seamless::bake::load_obj_mesh(write("commented.obj", commented));
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(b.indices.size(), 6u);
    try {
        seamless::bake::load_obj_mesh(write("bad.obj", commented + "f 1 2 5 # past the end\n"));
        ADD_FAILURE() << "a face past the vertex list was accepted";
    } catch (const seamless::bake::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("line 8: face index '5'"), std::string::npos) << error.what();
    }
}

// A triangle that repeats a vertex has no area in any state and is dropped, as a zero-area polygon is
// (`f 1 1 2` and `f 4 4 4` used to be kept while `f 1 2 3 1 2 3` was dropped); a mesh of nothing else is
// refused.
TEST(ObjMesh, TrianglesThatRepeatAVertexAreDropped) {
    const std::filesystem::path dir = seamless::testing::fresh_test_dir("obj_degenerate", true);
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream((dir / name).string(), std::ios::binary) << text;
        return (dir / name).string();
    };
    const seamless::bake::Mesh mesh =
        seamless::bake::load_obj_mesh(write("some.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 1 1 2\nf 4 4 4\n"));
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(mesh.vertex_count(), 4u);  // the vertices stay, as the thesis counts them
    try {
        seamless::bake::load_obj_mesh(write("none.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\nf 3 3 3\n"));
        ADD_FAILURE() << "a mesh of degenerate triangles was accepted";
    } catch (const seamless::bake::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("every face is degenerate"), std::string::npos) << error.what();
    }
}

}  // namespace

namespace {

// Polygon faces are triangulated by the loader (obj_mesh.cpp, triangulate_face); tinyobjloader's ear
// clipping took minutes on one large face, dropped parts of concave ones and held at most 255 vertices a
// face. A face of n vertices gives n - 2 triangles of its own vertices, and a simple face's triangles cover
// it exactly once: their areas add up to its area, up to the flat-vertex tolerance (a millionth of its size
// along its outline).
struct Outline {
    std::vector<double> x, y;
    size_t size() const { return x.size(); }
};

std::string outline_obj(const Outline& o) {
    std::string obj;
    char line[96];
    for (size_t k = 0; k < o.size(); ++k) {
        // In a tilted plane, so that the face is projected (z = 0.3 x).
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", o.x[k], o.y[k], 0.3 * o.x[k]);
        obj += line;
    }
    obj += "f";
    for (size_t k = 0; k < o.size(); ++k) obj += " " + std::to_string(k + 1);
    return obj + "\n";
}

struct Areas {
    double triangles = 0;  // the sum of the triangles' areas
    double face = 0;       // the face's, by the shoelace formula over the vertices as loaded
    double outline = 0;    // its outline's length
    double size = 0;       // its extent in x or y
};

// In the xy plane (the tilt scales every area alike).
Areas areas(const seamless::bake::Mesh& mesh) {
    Areas a;
    const auto x = [&](size_t v) { return mesh.positions[3 * v]; };
    const auto y = [&](size_t v) { return mesh.positions[3 * v + 1]; };
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const size_t p = mesh.indices[t], q = mesh.indices[t + 1], r = mesh.indices[t + 2];
        a.triangles += std::fabs((x(q) - x(p)) * (y(r) - y(p)) - (x(r) - x(p)) * (y(q) - y(p))) / 2;
    }
    const size_t n = mesh.vertex_count();
    double twice = 0, x0 = x(0), x1 = x(0), y0 = y(0), y1 = y(0);
    for (size_t k = 0; k < n; ++k) {
        const size_t l = (k + 1) % n;
        twice += x(k) * y(l) - x(l) * y(k);
        a.outline += std::hypot(x(l) - x(k), y(l) - y(k));
        x0 = std::min(x0, x(k)), x1 = std::max(x1, x(k)), y0 = std::min(y0, y(k)), y1 = std::max(y1, y(k));
    }
    a.face = std::fabs(twice) / 2;
    a.size = std::max(x1 - x0, y1 - y0);
    return a;
}

Outline circle(size_t n) {
    Outline o;
    for (size_t k = 0; k < n; ++k) {
        const double a = 2 * M_PI * static_cast<double>(k) / static_cast<double>(n);
        o.x.push_back(std::cos(a));
        o.y.push_back(std::sin(a));
    }
    return o;
}

// A star of n / 2 points away from the origin (tinyobjloader's orientation test depended on where it was).
Outline star(size_t n) {
    Outline o = circle(n);
    for (size_t k = 1; k < n; k += 2) o.x[k] *= 0.5, o.y[k] *= 0.5;
    for (double& x : o.x) x += 5;
    return o;
}

// Teeth along the top, a straight bottom: every other vertex of the top reflex, the bottom all flat.
Outline comb(size_t n) {
    Outline o;
    const size_t teeth = n / 2 - 1;
    for (size_t k = 0; k <= teeth; ++k) o.x.push_back(static_cast<double>(k)), o.y.push_back(k % 2 ? 10.0 : 1.0);
    const size_t bottom = n - o.size();
    for (size_t k = 0; k < bottom; ++k) o.x.push_back(static_cast<double>(teeth) * (1 - (k + 1.0) / (bottom + 1.0))), o.y.push_back(0.0);
    return o;
}

// A strip wound five times round: its inner side reflex all along.
Outline spiral(size_t n) {
    Outline o;
    const size_t half = n / 2;
    for (size_t side = 0; side < 2; ++side)
        for (size_t j = 0; j < half; ++j) {
            const size_t k = side == 0 ? j : half - 1 - j;
            const double t = static_cast<double>(k) / static_cast<double>(half - 1), a = 10 * M_PI * t;
            const double r = (side == 0 ? 1.0 : 1.6) + 10 * t;
            o.x.push_back(r * std::cos(a)), o.y.push_back(r * std::sin(a));
        }
    return o;
}

class ObjPolygon : public ::testing::Test {
protected:
    void SetUp() override { dir_ = seamless::testing::fresh_test_dir("obj_polygon", true); }
    std::string write(const std::string& name, const std::string& text) const {
        const std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    // Loads a one-face mesh and checks the triangulation: n - 2 triangles of the face's vertices, each
    // at most once a triangle, covering the face's area once.
    void expect_covered(const std::string& name, const Outline& outline) const {
        const auto began = std::chrono::steady_clock::now();
        const seamless::bake::Mesh mesh = seamless::bake::load_obj_mesh(write(name, outline_obj(outline)));
        std::printf("%s: %zu vertices in %.3f s\n", name.c_str(), outline.size(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());  // measured, not asserted
        ASSERT_EQ(mesh.triangle_count(), outline.size() - 2) << name;
        for (size_t t = 0; t < mesh.indices.size(); t += 3)
            ASSERT_TRUE(mesh.indices[t] != mesh.indices[t + 1] && mesh.indices[t + 1] != mesh.indices[t + 2] &&
                        mesh.indices[t] != mesh.indices[t + 2])
                << name << ": triangle " << t / 3;
        const Areas a = areas(mesh);
        EXPECT_NEAR(a.triangles, a.face, 2e-6 * a.size * a.outline + 1e-9 * a.face) << name;
    }
    std::filesystem::path dir_;
};

TEST_F(ObjPolygon, AConcaveFaceIsCoveredOnce) {
    // 40 vertices: tinyobjloader covered 1.48 of the star's 1.56, and 23 of the comb's 104.5.
    for (size_t n : {40, 1000, 20000}) {
        expect_covered("star" + std::to_string(n) + ".obj", star(n));
        expect_covered("comb" + std::to_string(n) + ".obj", comb(n));
        expect_covered("spiral" + std::to_string(n) + ".obj", spiral(n));
    }
}

// Issue 28: one face of 200,000 vertices ran for more than 300 s in tinyobjloader, 20,000 collinear ones
// for 193 s. Both are triangulated (a straight face as a strip of triangles of no area, which the flat
// state can still spread out), as is a star of 200,000.
TEST_F(ObjPolygon, LargeFacesAreTriangulated) {
    expect_covered("circle200000.obj", circle(200000));
    expect_covered("star200000.obj", star(200000));
    Outline line;
    for (size_t k = 0; k < 20000; ++k) line.x.push_back(static_cast<double>(k)), line.y.push_back(0);
    const seamless::bake::Mesh straight = seamless::bake::load_obj_mesh(write("line20000.obj", outline_obj(line)));
    EXPECT_EQ(straight.triangle_count(), 19998u);
    EXPECT_EQ(areas(straight).triangles, 0.0);
}

// A convex or straight face is cut into a strip, so that no vertex joins more than four of its triangles: as
// a fan, one vertex of a 20,000-vertex straight face joined 19,998, and each move of it in a search priced
// them all (the bake ran for minutes).
TEST_F(ObjPolygon, NoVertexOfAConvexOrStraightFaceJoinsMoreThanFourTriangles) {
    Outline line;
    for (size_t k = 0; k < 20000; ++k) line.x.push_back(static_cast<double>(k)), line.y.push_back(0);
    for (const auto& [name, outline] : {std::pair<std::string, Outline>{"circle20000.obj", circle(20000)}, {"line20000.obj", line},
                                        {"pentagon.obj", circle(5)}}) {
        const seamless::bake::Mesh mesh = seamless::bake::load_obj_mesh(write(name, outline_obj(outline)));
        std::vector<int> triangles_of(mesh.vertex_count(), 0);
        for (uint32_t v : mesh.indices) ++triangles_of[v];
        EXPECT_LE(*std::max_element(triangles_of.begin(), triangles_of.end()), 4) << name;
        EXPECT_EQ(mesh.triangle_count(), outline.x.size() - 2) << name;
    }
    expect_covered("circle5.obj", circle(5));
    expect_covered("circle7.obj", circle(7));
}

// A convex quad keeps tinyobjloader's split along its shorter diagonal (so meshes of quads bake to the
// bytes they did); a concave one is cut at its reflex vertex, where that diagonal would lie outside it.
TEST_F(ObjPolygon, QuadsSplitAlongTheDiagonalInside) {
    const seamless::bake::Mesh convex = seamless::bake::load_obj_mesh(write("convex.obj", "v 0 0 0\nv 4 0 0\nv 3 1 0\nv 0 1 0\nf 1 2 3 4\n"));
    EXPECT_EQ(convex.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));  // 0-2 is the shorter
    const seamless::bake::Mesh other = seamless::bake::load_obj_mesh(write("other.obj", "v 0 0 0\nv 4 0 0\nv 5 1 0\nv 0 1 0\nf 1 2 3 4\n"));
    EXPECT_EQ(other.indices, (std::vector<uint32_t>{0, 1, 3, 1, 2, 3}));  // 1-3 is
    // An arrowhead with a notch at its back, vertex 4: the shorter diagonal, 1-3, runs through the notch,
    // outside (tinyobjloader's triangles covered 11 of its 9).
    const seamless::bake::Mesh arrow = seamless::bake::load_obj_mesh(write("arrow.obj", "v 0 1 0\nv 10 0 0\nv 0 -1 0\nv 1 0 0\nf 1 2 3 4\n"));
    ASSERT_EQ(arrow.triangle_count(), 2u);
    const Areas a = areas(arrow);
    EXPECT_NEAR(a.face, 9.0, 1e-12);
    EXPECT_NEAR(a.triangles, 9.0, 1e-12);
}

// A face that crosses itself everywhere (200,000 random points) is refused within its work bound, naming its
// line, instead of running for minutes; a small twisted face (a bow tie) is still triangulated.
TEST_F(ObjPolygon, AFaceThatCrossesItselfEverywhereIsRefusedInBoundedTime) {
    Outline scribble;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0, 1);
    for (size_t k = 0; k < 200000; ++k) scribble.x.push_back(unit(random)), scribble.y.push_back(unit(random));
    try {
        seamless::bake::load_obj_mesh(write("scribble.obj", "# a scribble\n" + outline_obj(scribble)));
        ADD_FAILURE() << "the scribble was triangulated";
    } catch (const seamless::bake::InputError& error) {
        EXPECT_NE(std::string(error.what()).find("line 200002: face of 200000 vertices: ear clipping found no triangulation"),
                  std::string::npos)
            << error.what();
    }
    const seamless::bake::Mesh bow = seamless::bake::load_obj_mesh(write("bow.obj", "v 0 0 0\nv 1 1 0\nv 1 0 0\nv 0 1 0\nv 0.5 2 0\nf 1 2 3 4 5\n"));
    EXPECT_EQ(bow.triangle_count(), 3u);
}

}  // namespace
