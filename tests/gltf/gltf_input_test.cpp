// glTF input (offline_tool/src/io/gltf_mesh.h): files made here in every storage, index type and
// primitive mode against the OBJ they were made from; node transforms, welding, quantised, sparse,
// meshopt- and Draco-compressed data; and every bad file through the CLI: exit 1, the file named, nothing written.
#include "bake_process.h"
#include "gltf_builder.h"
#include "gltf_compressed.h"
#include "gltf_hostile.h"
#include "io/gltf_accessors.h"
#include "io/gltf_json_checks.h"
#include "io/gltf_limits.h"
#include "io/gltf_mesh.h"
#include "io/input_error.h"
#include "io/mesh_input.h"
#include "io/obj_mesh.h"

#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using seamless::bake::Mesh;
using namespace seamless::testing;

const std::string kCrossObj = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";
const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";

class GltfInput : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("seamless_gltf_in_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

using Triangle = std::array<std::array<double, 3>, 3>;

// A triangle as its three positions, rotated so that the smallest comes first (orientation kept).
Triangle triangle_of(const Mesh& mesh, size_t t) {
    Triangle tri;
    for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) tri[k][a] = mesh.positions[3 * mesh.indices[3 * t + k] + a];
    const int first = static_cast<int>(std::min_element(tri.begin(), tri.end()) - tri.begin());
    std::rotate(tri.begin(), tri.begin() + first, tri.end());
    return tri;
}

std::vector<Triangle> sorted_triangles(const Mesh& mesh) {
    std::vector<Triangle> out;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) out.push_back(triangle_of(mesh, t));
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::array<double, 3>> sorted_positions(const Mesh& mesh) {
    std::vector<std::array<double, 3>> out;
    for (size_t i = 0; i < mesh.vertex_count(); ++i)
        out.push_back({mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]});
    std::sort(out.begin(), out.end());
    return out;
}

// The OBJ's triangles with every corner its own vertex (as a converter splits them at UV or normal
// seams): 3 vertices per triangle, indices 0, 1, 2, ...
std::vector<float> split_corners(const Mesh& mesh) {
    std::vector<float> xyz;
    for (uint32_t index : mesh.indices)
        for (int a = 0; a < 3; ++a) xyz.push_back(static_cast<float>(mesh.positions[3 * index + a]));
    return xyz;
}

std::vector<uint32_t> iota(size_t n) {
    std::vector<uint32_t> v(n);
    for (size_t k = 0; k < n; ++k) v[k] = static_cast<uint32_t>(k);
    return v;
}

TEST_F(GltfInput, PrismInEveryStorageAndIndexTypeMatchesItsObj) {
    const Mesh obj = seamless::bake::load_obj_mesh(kCrossObj);
    const std::vector<float> corners = split_corners(obj);
    for (GltfStorage storage : {GltfStorage::Glb, GltfStorage::DataUri, GltfStorage::ExternalBin}) {
        for (int index_type : {0, kUnsignedByte, kUnsignedShort, kUnsignedInt}) {
            GltfBuilder b;
            const int positions = b.positions(corners);
            const int indices = index_type ? b.indices(iota(corners.size() / 3), index_type) : -1;
            b.scene({b.node(b.mesh(positions, indices))});
            const std::string file = path("cross" + std::string(storage == GltfStorage::Glb ? ".glb" : ".gltf"));
            b.write(file, storage);
            SCOPED_TRACE("storage " + std::to_string(static_cast<int>(storage)) + ", index type " + std::to_string(index_type));
            const Mesh mesh = seamless::bake::load_mesh(file);
            EXPECT_EQ(mesh.vertex_count(), obj.vertex_count());
            EXPECT_EQ(mesh.welded_vertices, corners.size() / 3 - obj.vertex_count());
            EXPECT_EQ(mesh.unused_vertices, 0u);
            EXPECT_EQ(sorted_positions(mesh), sorted_positions(obj));
            EXPECT_EQ(sorted_triangles(mesh), sorted_triangles(obj));
        }
    }
}

TEST_F(GltfInput, StripsAndFansBecomeTheSpecsTriangles) {
    // A strip over two rows b_i = (i, 0), t_i = (i, 1): b0 t0 b1 t1 b2 t2 b3 t3 (glTF 2.0, 3.7.2.1).
    std::vector<float> strip;
    for (int i = 0; i < 4; ++i) strip.insert(strip.end(), {float(i), 0, 0, float(i), 1, 0});
    GltfBuilder b;
    b.scene({b.node(b.mesh(b.positions(strip), b.indices(iota(8), kUnsignedByte), 5))});
    b.write(path("strip.glb"), GltfStorage::Glb);
    Mesh mesh = seamless::bake::load_gltf_mesh(path("strip.glb"));
    auto at = [](double x, double y) { return std::array<double, 3>{x, y, 0}; };
    const std::vector<Triangle> expected_strip = {
        {at(0, 0), at(0, 1), at(1, 0)}, {at(0, 1), at(1, 1), at(1, 0)}, {at(1, 0), at(1, 1), at(2, 0)},
        {at(1, 1), at(2, 1), at(2, 0)}, {at(2, 0), at(2, 1), at(3, 0)}, {at(2, 1), at(3, 1), at(3, 0)}};
    ASSERT_EQ(mesh.triangle_count(), expected_strip.size());
    for (size_t t = 0; t < expected_strip.size(); ++t) {
        Triangle want = expected_strip[t];
        std::rotate(want.begin(), std::min_element(want.begin(), want.end()), want.end());
        EXPECT_EQ(triangle_of(mesh, t), want) << "strip triangle " << t;
    }

    // A fan: the centre, then a ring of six whose last vertex repeats the first one's position.
    std::vector<float> fan = {0, 0, 0};
    for (int k = 0; k <= 6; ++k) fan.insert(fan.end(), {float(std::round(std::cos(k % 6 * M_PI / 3) * 4)), float(std::round(std::sin(k % 6 * M_PI / 3) * 4)), 0});
    GltfBuilder f;
    f.scene({f.node(f.mesh(f.positions(fan), f.indices(iota(8), kUnsignedShort), 6))});
    f.write(path("fan.gltf"), GltfStorage::DataUri);
    mesh = seamless::bake::load_gltf_mesh(path("fan.gltf"));
    ASSERT_EQ(mesh.triangle_count(), 6u);
    EXPECT_EQ(mesh.vertex_count(), 7u);
    EXPECT_EQ(mesh.welded_vertices, 1u);
    for (size_t t = 0; t < 6; ++t) {
        // p_t = {v_(t+1), v_(t+2), v_0}
        Triangle want;
        for (int k = 0; k < 3; ++k) {
            const size_t v = k == 2 ? 0 : t + 1 + k;
            want[k] = {fan[3 * v], fan[3 * v + 1], fan[3 * v + 2]};
        }
        std::rotate(want.begin(), std::min_element(want.begin(), want.end()), want.end());
        EXPECT_EQ(triangle_of(mesh, t), want) << "fan triangle " << t;
    }
}

TEST_F(GltfInput, NodeTransformsOfTheDefaultSceneOnly) {
    GltfBuilder b;
    const int unit = b.mesh(b.positions({1, 0, 0, 0, 1, 0, 0, 0, 1}), -1);
    const int elsewhere = b.mesh(b.positions({100, 0, 0, 0, 100, 0, 0, 0, 100}), -1);
    const int other = b.node(elsewhere);
    // Parent: translate (1, 2, 3), scale 2; child: 90 degrees about Z. Another root: a matrix moving x by 10.
    const int child = b.node(unit, {{"rotation", {0, 0, std::sqrt(0.5), std::sqrt(0.5)}}});
    const int parent = b.node(-1, {{"translation", {1, 2, 3}}, {"scale", {2, 2, 2}}, {"children", {child}}});
    const int moved = b.node(unit, {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1}}});
    b.scene({other});
    b.scene({parent, moved});  // the default (the last one made)
    b.write(path("nodes.glb"), GltfStorage::Glb);
    const Mesh mesh = seamless::bake::load_gltf_mesh(path("nodes.glb"));
    // Rz90 (x, y, z) = (-y, x, z); then * 2; then + (1, 2, 3).
    const std::vector<double> expected = {1, 4, 3, -1, 2, 3, 1, 2, 5, 11, 0, 0, 10, 1, 0, 10, 0, 1};
    ASSERT_EQ(mesh.positions.size(), expected.size());
    for (size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(mesh.positions[k], expected[k], 1e-12) << k;
    EXPECT_EQ(mesh.triangle_count(), 2u);

    // No scene at all: every root node.
    GltfBuilder n;
    const int tri = n.mesh(n.positions({0, 0, 0, 1, 0, 0, 0, 1, 0}), -1);
    n.node(tri);
    n.node(tri, {{"translation", {0, 0, 5}}});
    n.write(path("no_scene.gltf"), GltfStorage::ExternalBin);
    EXPECT_EQ(seamless::bake::load_gltf_mesh(path("no_scene.gltf")).vertex_count(), 6u);
}

TEST_F(GltfInput, WeldsEqualPositionsWithinAPrimitiveOnly) {
    // A cube as exporters write it: 4 vertices per face (per-face normals), 24 in all.
    std::vector<float> xyz;
    std::vector<uint32_t> indices;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const uint32_t base = static_cast<uint32_t>(xyz.size() / 3);
            for (int corner = 0; corner < 4; ++corner) {
                float p[3];
                p[axis] = float(side);
                p[(axis + 1) % 3] = float(corner & 1);
                p[(axis + 2) % 3] = float((corner >> 1) & 1);
                xyz.insert(xyz.end(), p, p + 3);
            }
            indices.insert(indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
        }
    GltfBuilder b;
    b.scene({b.node(b.mesh(b.positions(xyz), b.indices(indices, kUnsignedShort)))});
    b.write(path("cube.glb"), GltfStorage::Glb);
    Mesh mesh = seamless::bake::load_gltf_mesh(path("cube.glb"));
    EXPECT_EQ(mesh.vertex_count(), 8u);
    EXPECT_EQ(mesh.welded_vertices, 16u);
    EXPECT_EQ(mesh.triangle_count(), 12u);
    for (uint32_t i : mesh.indices) EXPECT_LT(i, 8u);

    // Two primitives sharing an edge stay apart; a vertex no triangle uses is dropped.
    GltfBuilder two;
    const int a = two.positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 7, 7, 7});
    const int c = two.positions({1, 0, 0, 0, 1, 0, 1, 1, 0});
    const int ia = two.indices({0, 1, 2}, kUnsignedByte);
    two.doc["meshes"].push_back({{"primitives",
                                  {{{"attributes", {{"POSITION", a}}}, {"indices", ia}}, {{"attributes", {{"POSITION", c}}}}}}});
    two.scene({two.node(0)});
    two.write(path("two.gltf"), GltfStorage::DataUri);
    mesh = seamless::bake::load_gltf_mesh(path("two.gltf"));
    EXPECT_EQ(mesh.vertex_count(), 6u);
    EXPECT_EQ(mesh.welded_vertices, 0u);
    EXPECT_EQ(mesh.unused_vertices, 1u);
    EXPECT_EQ(mesh.triangle_count(), 2u);

    // Triangles that welding collapses into a line are dropped.
    GltfBuilder line;
    line.scene({line.node(line.mesh(line.positions({0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0}), -1))});
    line.write(path("line.glb"), GltfStorage::Glb);
    mesh = seamless::bake::load_gltf_mesh(path("line.glb"));
    EXPECT_EQ(mesh.triangle_count(), 1u);
    EXPECT_EQ(mesh.vertex_count(), 3u);
}

TEST_F(GltfInput, QuantisedAndSparsePositions) {
    // KHR_mesh_quantization: normalised SHORT positions (c / 32767, at least -1) under a scaling node.
    GltfBuilder b;
    const std::vector<int16_t> shorts = {32767, 0, 0, 0, -32768, 0, 0, 0, 16384};
    const int q = b.accessor(shorts, kShort, "VEC3", true);
    b.doc["accessors"][q]["min"] = {0, -32768, 0};
    b.doc["accessors"][q]["max"] = {32767, 0, 16384};
    b.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    b.scene({b.node(b.mesh(q, -1), {{"scale", {2, 2, 2}}})});
    b.write(path("quantised.glb"), GltfStorage::Glb);
    Mesh mesh = seamless::bake::load_gltf_mesh(path("quantised.glb"));
    const std::vector<double> expected = {2, 0, 0, 0, -2, 0, 0, 0, 2 * 16384.0 / 32767.0};
    ASSERT_EQ(mesh.positions.size(), expected.size());
    for (size_t k = 0; k < expected.size(); ++k) EXPECT_DOUBLE_EQ(mesh.positions[k], expected[k]) << k;

    // Sparse: vertex 1 of a buffer-backed accessor replaced; and an accessor with no buffer view (zeros).
    GltfBuilder s;
    const int base = s.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int where = s.view(std::vector<uint8_t>{1}.data(), 1);
    const std::vector<float> value = {5, 5, 5};
    const int what = s.view(value.data(), 12);
    s.doc["accessors"][base]["sparse"] = {{"count", 1},
                                          {"indices", {{"bufferView", where}, {"componentType", kUnsignedByte}}},
                                          {"values", {{"bufferView", what}}}};
    const int zeros = s.add_accessor(-1, kFloat, 3, "VEC3");
    const std::vector<uint8_t> two = {1, 2};
    const std::vector<float> values = {3, 0, 0, 0, 3, 0};
    s.doc["accessors"][zeros]["sparse"] = {{"count", 2},
                                           {"indices", {{"bufferView", s.view(two.data(), 2)}, {"componentType", kUnsignedByte}}},
                                           {"values", {{"bufferView", s.view(values.data(), 24)}}}};
    s.doc["accessors"][zeros]["min"] = {0, 0, 0};
    s.doc["accessors"][zeros]["max"] = {3, 3, 0};
    s.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", base}}}}, {{"attributes", {{"POSITION", zeros}}}}}}});
    s.scene({s.node(0)});
    s.write(path("sparse.gltf"), GltfStorage::ExternalBin);
    mesh = seamless::bake::load_gltf_mesh(path("sparse.gltf"));
    EXPECT_EQ(mesh.positions, (std::vector<double>{0, 0, 0, 5, 5, 5, 0, 1, 0, 0, 0, 0, 3, 0, 0, 0, 3, 0}));
}

void write_bytes(const std::string& file, const std::vector<uint8_t>& bytes) {
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<float> floats(const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); }

// The OBJ as an EXT_meshopt_compression file encoded with meshoptimizer, fallback buffer and all.
void write_meshopt_cross(const std::string& file, Damage damage) {
    const Mesh obj = seamless::bake::load_obj_mesh(kCrossObj);
    write_bytes(file, meshopt_glb(floats(obj.positions), obj.indices, damage));
}

TEST_F(GltfInput, MeshoptCompressedViewsDecodeToTheObj) {
    write_meshopt_cross(path("meshopt.glb"), Damage::None);
    const Mesh obj = seamless::bake::load_obj_mesh(kCrossObj);
    const Mesh mesh = seamless::bake::load_gltf_mesh(path("meshopt.glb"));
    EXPECT_EQ(mesh.positions, obj.positions);  // same order: the file keeps the OBJ's vertex order
    // The index codec may rotate a triangle's corners (keeping its winding).
    EXPECT_EQ(sorted_triangles(mesh), sorted_triangles(obj));
}

TEST_F(GltfInput, DracoPrimitivesDecodeToTheObj) {
    const Mesh obj = seamless::bake::load_obj_mesh(kCrossObj);
    for (int bits : {0, 14}) {
        SCOPED_TRACE(bits);
        write_bytes(path("draco.glb"), draco_glb(floats(obj.positions), obj.indices, bits));
        const Mesh mesh = seamless::bake::load_gltf_mesh(path("draco.glb"));
        ASSERT_EQ(mesh.vertex_count(), obj.vertex_count());
        ASSERT_EQ(mesh.triangle_count(), obj.triangle_count());
        // Draco orders the points its own way: every decoded vertex lies on one of the OBJ's (within the
        // quantisation step of a 3-unit box), and the triangles are the OBJ's.
        const double step = bits ? 3.0 / ((1 << bits) - 1) : 0.0;
        for (size_t i = 0; i < mesh.vertex_count(); ++i) {
            double nearest = INFINITY;
            for (size_t j = 0; j < obj.vertex_count(); ++j)
                nearest = std::min(nearest, std::max({std::fabs(mesh.positions[3 * i] - obj.positions[3 * j]),
                                                      std::fabs(mesh.positions[3 * i + 1] - obj.positions[3 * j + 1]),
                                                      std::fabs(mesh.positions[3 * i + 2] - obj.positions[3 * j + 2])}));
            EXPECT_LE(nearest, step * 0.5 + 1e-7) << "vertex " << i;
        }
        if (bits == 0) {
            EXPECT_EQ(sorted_triangles(mesh), sorted_triangles(obj));
        }
    }
}

struct CliRun {
    int exit_code;
    std::string err;
};

CliRun run_bake(const std::string& args, const std::string& err_file) {
    const std::string command = std::string(SEAMLESS_BAKE_EXE) + " " + args + " 2>" + err_file + " >/dev/null";
    const int status = std::system(command.c_str());
    std::ifstream in(err_file);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, std::string(std::istreambuf_iterator<char>(in), {})};
}

TEST_F(GltfInput, BadFilesAreExitOneWithTheFileNamedAndNothingWritten) {
    struct Case {
        std::string name, expected;  // file name, a part of the message
        std::function<void(const std::string&)> make;
    };
    auto triangle = [](GltfBuilder& b) { return b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0}); };
    const std::vector<Case> cases = {
        {"points.glb", "no triangle primitive", [&](const std::string& f) {
             GltfBuilder b;
             b.scene({b.node(b.mesh(triangle(b), -1, 0))});
             b.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", 0}}}, {"mode", 1}});
             b.write(f, GltfStorage::Glb);
         }},
        {"no_position.glb", "no POSITION attribute", [&](const std::string& f) {
             GltfBuilder b;
             const int n = triangle(b);
             b.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"NORMAL", n}}}}}}});
             b.scene({b.node(0)});
             b.write(f, GltfStorage::Glb);
         }},
        {"bad_index.gltf", "outside its 3 vertices", [&](const std::string& f) {
             GltfBuilder b;
             b.scene({b.node(b.mesh(triangle(b), b.indices({0, 1, 3}, kUnsignedShort)))});
             b.write(f, GltfStorage::DataUri);
         }},
        {"nan.glb", "is not finite", [&](const std::string& f) {
             GltfBuilder b;
             b.scene({b.node(b.mesh(b.accessor(std::vector<float>{0, 0, 0, std::nanf(""), 0, 0, 0, 1, 0}, kFloat, "VEC3"), -1))});
             b.write(f, GltfStorage::Glb);
         }},
        {"inf.glb", "is not finite", [&](const std::string& f) {
             GltfBuilder b;
             const float inf = std::numeric_limits<float>::infinity();
             b.scene({b.node(b.mesh(b.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, -inf, 0}, kFloat, "VEC3"), -1))});
             b.write(f, GltfStorage::Glb);
         }},
        {"scaled_beyond_float.glb", "beyond +-1e36, the largest coordinate the renderer can draw", [&](const std::string& f) {
             GltfBuilder b;  // finite floats a node scale of 1e39 takes past what the renderer can draw
             b.scene({b.node(b.mesh(triangle(b), -1), {{"scale", {1e39, 1e39, 1e39}}})});
             b.write(f, GltfStorage::Glb);
         }},
        {"instancing.glb", "requires the glTF extension EXT_mesh_gpu_instancing", [&](const std::string& f) {
             GltfBuilder b;
             b.scene({b.node(b.mesh(triangle(b), -1))});
             b.doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
             b.doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
             b.write(f, GltfStorage::Glb);
         }},
        {"outside.glb", "do not fit in its buffer view", [&](const std::string& f) {
             GltfBuilder b;
             const int p = triangle(b);
             b.doc["accessors"][p]["count"] = 4;
             b.scene({b.node(b.mesh(p, -1))});
             b.write(f, GltfStorage::Glb);
         }},
        {"huge_count.glb", "elements, at most 16777216 are supported", [&](const std::string& f) {
             GltfBuilder b;  // a POSITION of 10^9 zeros (no buffer view): refused before any memory is taken
             b.scene({b.node(b.mesh(b.add_accessor(-1, kFloat, 1000000000, "VEC3"), -1))});
             b.write(f, GltfStorage::Glb);
         }},
        {"cycle.gltf", "cycle", [&](const std::string& f) {
             GltfBuilder b;
             const int m = b.mesh(triangle(b), -1);
             b.node(m, {{"children", {1}}});
             b.node(-1, {{"children", {0}}});
             b.doc["scenes"] = {{{"nodes", {0}}}};
             b.write(f, GltfStorage::DataUri);
         }},
        {"no_mesh.glb", "places no mesh", [&](const std::string& f) {
             GltfBuilder b;
             triangle(b);
             b.scene({b.node(-1)});
             b.write(f, GltfStorage::Glb);
         }},
        {"missing_bin.gltf", "buffers[0]: its uri 'missing_bin.bin': a file the glTF refers to cannot be read", [&](const std::string& f) {
             GltfBuilder b;
             b.scene({b.node(b.mesh(triangle(b), -1))});
             b.write(f, GltfStorage::ExternalBin);
             fs::remove(fs::path(f).replace_extension(".bin"));
         }},
        {"version_1.glb", "asset.version is '1.0': seamless-bake reads glTF 2.0", [&](const std::string& f) {
             GltfBuilder b;
             b.scene({b.node(b.mesh(triangle(b), -1))});
             b.doc["asset"]["version"] = "1.0";
             b.write(f, GltfStorage::Glb);
         }},
        {"triangles_not_multiple_of_3.glb", "mesh 0 primitive 0: TRIANGLES with 4 indices, not a multiple of 3",
         [&](const std::string& f) {
             GltfBuilder b;
             b.scene({b.node(b.mesh(triangle(b), b.indices({0, 1, 2, 0}, kUnsignedShort)))});
             b.write(f, GltfStorage::Glb);
         }},
        {"not_json.gltf", "not a readable glTF JSON file", [&](const std::string& f) { std::ofstream(f) << "{ this is not json"; }},
        {"truncated.glb", "not a readable glTF binary", [&](const std::string& f) {
             GltfBuilder b;
             b.scene({b.node(b.mesh(triangle(b), -1))});
             std::vector<uint8_t> bytes = b.glb();
             bytes.resize(bytes.size() - 10);
             std::ofstream(f, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
         }},
        {"meshopt_corrupt.glb", "EXT_meshopt_compression", [&](const std::string& f) { write_meshopt_cross(f, Damage::TruncatedStream); }},
        {"draco_corrupt.glb", "KHR_draco_mesh_compression", [&](const std::string& f) {
             const Mesh obj = seamless::bake::load_obj_mesh(kCrossObj);
             write_bytes(f, draco_glb(floats(obj.positions), obj.indices, 14, Damage::TruncatedStream));
         }},
        {"missing.glb", "cannot read the mesh file", [](const std::string&) {}},
    };
    for (const Case& c : cases) {
        const std::string file = path(c.name);
        c.make(file);
        const std::string out = path("out.seam"), report = path("out.json"), gltf = path("out.glb");
        const CliRun run = run_bake(kCrossPng + " " + file + " -o " + out + " --report " + report + " --gltf " + gltf + " -q",
                                    path("err.txt"));
        EXPECT_EQ(run.exit_code, 1) << c.name << ": " << run.err;
        EXPECT_NE(run.err.find(file), std::string::npos) << c.name << ": " << run.err;
        EXPECT_NE(run.err.find(c.expected), std::string::npos) << c.name << ": " << run.err;
        EXPECT_FALSE(fs::exists(out)) << c.name;
        EXPECT_FALSE(fs::exists(report)) << c.name;
        EXPECT_FALSE(fs::exists(gltf)) << c.name;
    }
}

// Buffer URIs name files inside the glTF's own folder only (docs/gltf.md, "Input"; docs/errors.md,
// "glTF input"): after percent-decoding, no '..' that leaves it, no absolute path or scheme, no symbolic
// link out of it, and no look in the working directory. Each bad case bakes from a working directory
// that holds the file too, and must fail naming the glTF and the URI, writing nothing.
TEST_F(GltfInput, BufferUrisResolveOnlyInsideTheGltfsFolder) {
    GltfBuilder b;
    b.scene({b.node(b.mesh(b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0}), -1))});
    const fs::path model = dir_ / "model", secret = dir_ / "secret", cwd = dir_ / "cwd";
    for (const fs::path& d : {model, secret, cwd, model / "sub"}) fs::create_directories(d);
    for (const fs::path& bin : {secret / "cross.bin", cwd / "beside.bin", model / "real.bin", model / "a b.bin",
                                model / "a+b.bin", model / "sub" / "x.bin"})
        std::ofstream(bin, std::ios::binary).write(reinterpret_cast<const char*>(b.bin.data()), static_cast<std::streamsize>(b.bin.size()));
    fs::create_symlink("../secret/cross.bin", model / "link.bin");  // leads out
    fs::create_symlink("real.bin", model / "alias.bin");            // stays inside
    fs::create_directory_symlink("../secret", model / "linked_dir");
    auto gltf_with_uri = [&](const std::string& name, const std::string& uri) {
        nlohmann::json d = b.doc;
        d["buffers"][0] = {{"uri", uri}, {"byteLength", b.bin.size()}};
        std::ofstream((model / name).string()) << d.dump();
        return (model / name).string();
    };

    const std::string secret_file = (secret / "cross.bin").string();
    struct Bad {
        std::string uri, expected;
    };
    const std::vector<Bad> bad = {
        {"../secret/cross.bin", "leaves the glTF's folder ('..')"},
        {"%2e%2e/secret/cross.bin", "(decoded: '../secret/cross.bin') leaves the glTF's folder"},
        {"..%2Fsecret%2Fcross.bin", "(decoded: '../secret/cross.bin') leaves the glTF's folder"},
        {"sub/../../secret/cross.bin", "leaves the glTF's folder"},
        {"../../../../etc/passwd", "leaves the glTF's folder"},
        {secret_file, "is an absolute path"},
        {"%2Fetc%2Fpasswd", "(decoded: '/etc/passwd') is an absolute path"},
        {"file://" + secret_file, "has a scheme (file:)"},
        {"http://example.com/cross.bin", "has a scheme (http:)"},
        {"beside.bin", "a file the glTF refers to cannot be read"},  // in the working directory only
        {"link.bin", "leads through a symbolic link to " + fs::canonical(secret / "cross.bin").string() + ", outside the glTF's folder"},
        {"linked_dir/cross.bin", "leads through a symbolic link to"},
        {"bad%zzescape.bin", "has a malformed %-escape or a NUL byte"},
        {"nul%00.bin", "has a malformed %-escape or a NUL byte"},
    };
    for (size_t k = 0; k < bad.size(); ++k) {
        const std::string file = gltf_with_uri("bad" + std::to_string(k) + ".gltf", bad[k].uri);
        const std::string out = path("out.seam");
        const auto run = seamless::testing::run_child(
            "/bin/sh", {"-c", "cd '" + cwd.string() + "' && exec '" + SEAMLESS_BAKE_EXE + "' '" + kCrossPng + "' '" + file + "' -o '" + out + "' -q"},
            path("err.txt"));
        EXPECT_EQ(run.exit_code, 1) << bad[k].uri << ": " << run.err;
        EXPECT_NE(run.err.find(file + ": buffers[0]: its uri '" + bad[k].uri + "'"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find(bad[k].expected), std::string::npos) << bad[k].uri << ": " << run.err;
        EXPECT_FALSE(fs::exists(out)) << bad[k].uri;
    }

    // Inside the folder: percent-escapes decoded as RFC 3986 says ('+' is a plus), './', subfolders, and
    // links that end inside. The file read is reported as a side file, canonical.
    for (const auto& [uri, read] : std::vector<std::pair<std::string, fs::path>>{
             {"real.bin", model / "real.bin"}, {"./real.bin", model / "real.bin"}, {"a%20b.bin", model / "a b.bin"},
             {"a+b.bin", model / "a+b.bin"}, {"sub/x.bin", model / "sub" / "x.bin"}, {"sub/../real.bin", model / "real.bin"},
             {"alias.bin", model / "real.bin"}}) {
        SCOPED_TRACE(uri);
        const Mesh mesh = seamless::bake::load_mesh(gltf_with_uri("good.gltf", uri));
        EXPECT_EQ(mesh.vertex_count(), 3u);
        EXPECT_EQ(mesh.side_files, std::vector<std::string>{fs::canonical(read).string()});
    }
    // A glTF named relative to the working directory finds its buffer there, its own folder.
    gltf_with_uri("relative.gltf", "real.bin");
    const auto run = seamless::testing::run_child(
        "/bin/sh", {"-c", "cd '" + model.string() + "' && exec '" + SEAMLESS_BAKE_EXE + "' '" + kCrossPng + "' relative.gltf -o '" + path("out.seam") + "' -q"},
        path("err.txt"));
    EXPECT_EQ(run.exit_code, 0) << run.err;
}

// Out of memory while loading a glTF is exit code 5, as anywhere else in the bake (docs/errors.md, row 46):
// 2^24 positions without a buffer view (zeros, as the spec says) take 400 MB of doubles, more than an
// address space of 256 MiB gives.
TEST_F(GltfInput, OutOfMemoryWhileLoadingIsExitCodeFive) {
#ifdef SEAMLESS_UNDER_ASAN
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space; RLIMIT_AS cannot be used under it";
#else
    GltfBuilder b;
    b.scene({b.node(b.mesh(b.add_accessor(-1, kFloat, size_t{1} << 24, "VEC3"), -1))});
    b.write(path("zeros.glb"), GltfStorage::Glb);
    seamless::testing::ChildOptions options;
    options.address_space_limit = 256ull << 20;
    const auto run = seamless::testing::run_child(SEAMLESS_BAKE_EXE, {kCrossPng, path("zeros.glb"), "-o", path("o.seam"), "-q"},
                                                  path("err.txt"), options);
    EXPECT_EQ(run.exit_code, 5) << run.err;
    EXPECT_NE(run.err.find("seamless-bake: out of memory"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(path("o.seam")));
#endif
}

// The JSON's shape is checked before any parser runs (gltf_json_checks.h): 64 levels load, 65 do not
// (the triangle's root, nodes and node take three, its extras the rest); the size is refused from the
// size alone, before a byte is read.
TEST_F(GltfInput, JsonDepthAndSizeLimitsAreExact) {
    using seamless::bake::kGltfMaxJsonDepth;
    std::ofstream(path("64.gltf")) << triangle_gltf_with_extras(nested_arrays(kGltfMaxJsonDepth - 3));
    EXPECT_EQ(seamless::bake::load_gltf_mesh(path("64.gltf")).vertex_count(), 3u);
    std::ofstream(path("65.gltf")) << triangle_gltf_with_extras(nested_arrays(kGltfMaxJsonDepth - 2));
    EXPECT_THROW(seamless::bake::load_gltf_mesh(path("65.gltf")), seamless::bake::InputError);
    const char text[] = "{}";
    try {
        seamless::bake::check_json_shape(text, seamless::bake::kGltfMaxJsonBytes + 1, "big.gltf");
        ADD_FAILURE() << "no error";
    } catch (const seamless::bake::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("big.gltf: its glTF JSON is 536870913 bytes, above the 512 MiB"), std::string::npos) << e.what();
    }
    seamless::bake::check_json_shape(text, 2, "small.gltf");
}

// meshopt_min_stream_bytes is meshoptimizer's own bound: an all-zero stream of exactly that many bytes
// decodes, one byte fewer does not, and the encoder never writes fewer (for strides below and above 32,
// counts within a block, on a block's edge and past it).
TEST(MeshoptStreamBound, IsTheDecodersOwn) {
    for (size_t stride : {4, 12, 20, 32, 36, 64, 128, 256})
        for (size_t count : {0, 1, 15, 16, 17, 255, 256, 257, 1000, 5000}) {
            SCOPED_TRACE("stride " + std::to_string(stride) + ", count " + std::to_string(count));
            const size_t bound = seamless::bake::meshopt_min_stream_bytes("ATTRIBUTES", count, stride);
            std::vector<uint8_t> zeros = meshopt_zero_stream(count, stride);
            EXPECT_EQ(zeros.size(), bound);
            std::vector<uint8_t> out(count * stride + 1);
            EXPECT_EQ(meshopt_decodeVertexBuffer(out.data(), count, stride, zeros.data(), zeros.size()), 0);
            zeros.pop_back();
            EXPECT_NE(meshopt_decodeVertexBuffer(out.data(), count, stride, zeros.data(), zeros.size()), 0);
            std::vector<uint8_t> data(count * stride);
            for (size_t k = 0; k < data.size(); ++k) data[k] = static_cast<uint8_t>(k * 2654435761u >> 13);
            std::vector<uint8_t> encoded(meshopt_encodeVertexBufferBound(count, stride));
            EXPECT_GE(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), data.data(), count, stride), bound);
        }
    for (size_t count : {3, 30, 3000}) {
        std::vector<uint32_t> triangles(count);
        for (size_t k = 0; k < count; ++k) triangles[k] = static_cast<uint32_t>(k % 7);
        std::vector<uint8_t> encoded(meshopt_encodeIndexBufferBound(count, 7));
        encoded.resize(meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), triangles.data(), count));
        EXPECT_GE(encoded.size(), seamless::bake::meshopt_min_stream_bytes("TRIANGLES", count, 4));
        std::vector<uint32_t> out(count);
        const size_t short_by_one = seamless::bake::meshopt_min_stream_bytes("TRIANGLES", count, 4) - 1;
        EXPECT_EQ(meshopt_decodeIndexBuffer(out.data(), count, 4, encoded.data(), short_by_one), -2);
        std::vector<uint8_t> sequence(meshopt_encodeIndexSequenceBound(count, 7));
        sequence.resize(meshopt_encodeIndexSequence(sequence.data(), sequence.size(), triangles.data(), count));
        EXPECT_GE(sequence.size(), seamless::bake::meshopt_min_stream_bytes("INDICES", count, 4));
        EXPECT_EQ(meshopt_decodeIndexSequence(out.data(), count, 4, sequence.data(),
                                              seamless::bake::meshopt_min_stream_bytes("INDICES", count, 4) - 1), -2);
    }
}

}  // namespace
