// The in-memory Cross of the runtime's tests (tests/support/prism_mesh.h) is examples/cross/cross.obj as
// the baker loads it, and every prism case's in-memory mesh is its OBJ's.
#include "io/obj_mesh.h"
#include "prism_case.h"

#include <gtest/gtest.h>

#include <filesystem>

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

}  // namespace
