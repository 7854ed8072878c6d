// The in-memory Cross of the runtime's tests (tests/support/prism_mesh.h) is examples/cross/cross.obj as
// the baker loads it, every prism case's in-memory mesh is its OBJ's, and comments in an OBJ are comments.
#include "io/obj_mesh.h"
#include "io/input_error.h"
#include "prism_case.h"
#include "test_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
