// A glTF made from an OBJ by someone else's converter bakes to the same result as the OBJ: obj2gltf (npm;
// Z-up to Y-up, so the glTF's default view axis y meets the OBJ's z), assimp (Debian; coordinates kept, so
// the OBJ is baked with --up y), and those files recompressed by gltfpack (EXT_meshopt_compression, with
// and without quantisation) and draco_transcoder (KHR_draco_mesh_compression). The OBJs carry per-face
// normals, so every converter splits vertices at the edges and the loader must weld them back.
#include "gltf_tools.h"
#include "io/gltf_mesh.h"
#include "io/obj_mesh.h"
#include "prism_case.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <vector>

namespace {

using namespace seamless::gltf_testing;
using nlohmann::json;
using seamless::bake::Mesh;

// `mesh` as an OBJ with one normal per face: the same `v` records, faces `f a//n b//n c//n`.
void write_obj_with_face_normals(const Mesh& mesh, const std::string& file) {
    std::ofstream out(file);
    out.precision(9);
    for (size_t i = 0; i < mesh.vertex_count(); ++i)
        out << "v " << mesh.positions[3 * i] << " " << mesh.positions[3 * i + 1] << " " << mesh.positions[3 * i + 2] << "\n";
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        double p[3][3];
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) p[k][a] = mesh.positions[3 * mesh.indices[3 * t + k] + a];
        const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
        const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
        double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (double& c : n) c = length > 0 ? c / length : 0;
        out << "vn " << n[0] << " " << n[1] << " " << n[2] << "\n";
    }
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        out << "f";
        for (int k = 0; k < 3; ++k) out << " " << mesh.indices[3 * t + k] + 1 << "//" << t + 1;
        out << "\n";
    }
}

struct BakeResult {
    double objective;
    std::vector<int> assignment;
    json inputs;
};

class GltfConverters : public ScratchTest {
protected:
    BakeResult bake_report(const std::string& image, const std::string& mesh, const std::string& extra) {
        const std::string report = path("report.json");
        fs::remove(report);
        const CommandRun run = bake(image + " " + mesh + " -o " + path("out.seam") + " --report " + report + " " + extra);
        EXPECT_EQ(run.exit_code, 0) << mesh << ": " << run.output;
        if (run.exit_code != 0) return {NAN, {}, {}};
        const json r = json::parse(read_text(report));
        return {r["best"]["objective"].get<double>(), r["results"][r["best"]["index"].get<int>()]["assignment"].get<std::vector<int>>(),
                r["inputs"]};
    }
};

// The assignment of the OBJ's vertex that each glTF vertex (mapped back to OBJ coordinates by `to_obj`)
// lies on, nearest within `tolerance`.
std::vector<int> obj_assignment_per_gltf_vertex(const Mesh& obj, const std::vector<int>& obj_assignment, const Mesh& gltf,
                                                const std::function<std::array<double, 3>(const double*)>& to_obj,
                                                double tolerance) {
    std::vector<int> out;
    for (size_t i = 0; i < gltf.vertex_count(); ++i) {
        const std::array<double, 3> p = to_obj(&gltf.positions[3 * i]);
        size_t best = 0;
        double best_d = INFINITY;
        for (size_t j = 0; j < obj.vertex_count(); ++j) {
            const double d = std::hypot(p[0] - obj.positions[3 * j], p[1] - obj.positions[3 * j + 1], p[2] - obj.positions[3 * j + 2]);
            if (d < best_d) best_d = d, best = j;
        }
        EXPECT_LE(best_d, tolerance) << "glTF vertex " << i << " lies on no OBJ vertex";
        out.push_back(obj_assignment.at(best));
    }
    return out;
}

TEST_F(GltfConverters, ThirdPartyGlbBakesToTheSameResultAsItsObj) {
    const std::string obj2gltf = tool(node_bin("obj2gltf")), assimp = tool("assimp"), gltfpack = tool("gltfpack"),
                      draco = tool("draco_transcoder");
    ASSERT_FALSE(obj2gltf.empty() || assimp.empty() || gltfpack.empty() || draco.empty());

    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(256, 7, 0.5, 0.1), 256, 0.5,
                                                          dir_.string(), "star");
    struct Case {
        std::string name, image, obj;
    };
    const std::vector<Case> cases = {{"cross", std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png",
                                      std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj"},
                                     {"star", star.image_path, star.mesh_path}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const Mesh source = seamless::bake::load_obj_mesh(c.obj);
        const std::string obj = path(c.name + "_normals.obj");
        write_obj_with_face_normals(source, obj);
        const Mesh obj_mesh = seamless::bake::load_obj_mesh(obj);
        const BakeResult z = bake_report(c.image, obj, "--up z");
        const BakeResult y = bake_report(c.image, obj, "--up y");
        ASSERT_FALSE(z.assignment.empty() || y.assignment.empty());
        const double f_z = z.objective, f_y = y.objective;
        ASSERT_NE(f_z, f_y);  // the two views are different problems, so matching one is not luck

        // OBJ Z-up (x, y, z) is glTF (x, z, -y) after obj2gltf --inputUpAxis Z; assimp keeps coordinates.
        const auto from_y_up = [](const double* p) { return std::array<double, 3>{p[0], -p[2], p[1]}; };
        const auto same = [](const double* p) { return std::array<double, 3>{p[0], p[1], p[2]}; };
        struct Converted {
            std::string name, command;
            const BakeResult* expected;
            std::function<std::array<double, 3>(const double*)> to_obj;
            double objective_tolerance;  // relative
            double position_tolerance;   // relative to the mesh's extent: the converter's quantisation
        };
        const std::string o2g = path(c.name + "_obj2gltf.glb");
        const std::vector<Converted> converted = {
            {"obj2gltf", quoted(obj2gltf) + " -i " + obj + " -o " + o2g + " --inputUpAxis Z", &z, from_y_up, 1e-12, 1e-7},
            {"assimp", quoted(assimp) + " export " + obj + " " + path(c.name + "_assimp.glb") + " -fglb2", &y, same, 1e-12, 1e-7},
            {"gltfpack -cc -noq", quoted(gltfpack) + " -i " + o2g + " -o " + path(c.name + "_meshopt.glb") + " -cc -noq", &z,
             from_y_up, 1e-12, 1e-7},
            // 20-bit positions (more bits make draco_transcoder allocate 2^bits tables: 26 bits take seconds).
            {"draco_transcoder -qp 20", quoted(draco) + " -i " + o2g + " -o " + path(c.name + "_draco.glb") + " -qp 20", &z,
             from_y_up, 1e-4, 1.0 / (1 << 19)},
            {"gltfpack -cc", quoted(gltfpack) + " -i " + o2g + " -o " + path(c.name + "_quantised.glb") + " -cc", &z, from_y_up,
             2e-3, 1.0 / (1 << 13)},
        };
        const std::vector<std::string> outputs = {o2g, path(c.name + "_assimp.glb"), path(c.name + "_meshopt.glb"),
                                                  path(c.name + "_draco.glb"), path(c.name + "_quantised.glb")};
        for (size_t k = 0; k < converted.size(); ++k) {
            const Converted& v = converted[k];
            SCOPED_TRACE(v.name);
            const CommandRun run = run_command(v.command);
            ASSERT_EQ(run.exit_code, 0) << v.command << "\n" << run.output;
            const BakeResult r = bake_report(c.image, outputs[k], "--up y");  // the OBJ's view in glTF's Y-up axes
            ASSERT_FALSE(r.assignment.empty());
            EXPECT_EQ(r.inputs["vertex_count"], obj_mesh.vertex_count());
            if (k < 2) {
                EXPECT_GT(r.inputs["welded_vertices"].get<int>(), 0) << "the converter split no vertex";
            }
            EXPECT_NEAR(r.objective, v.expected->objective, v.objective_tolerance * v.expected->objective);
            std::printf("%s via %s: f = %.17g (OBJ %.17g), %d welded\n", c.name.c_str(), v.name.c_str(), r.objective,
                        v.expected->objective, r.inputs["welded_vertices"].get<int>());
            // Vertex by vertex, the same corners (the order of the glTF's vertices is the converter's).
            const Mesh gltf = seamless::bake::load_gltf_mesh(outputs[k]);
            double extent = 0;
            for (double p : obj_mesh.positions) extent = std::max(extent, 2 * std::fabs(p));
            EXPECT_EQ(obj_assignment_per_gltf_vertex(obj_mesh, v.expected->assignment, gltf, v.to_obj, v.position_tolerance * extent),
                      r.assignment);
        }
    }
}

}  // namespace
