// The glTF export (--gltf, offline_tool/src/io/gltf_writer.h): every exported file of several cases
// passes the Khronos glTF-Validator with 0 errors and 0 warnings, and reads back (tinygltf) as the same
// transition as the .seam beside it: flat base, target - flat morph target, the .seam's UVs and
// triangles, the image, the eased weight animation, the objective in extras. Written atomically.
#include "gltf_builder.h"
#include "gltf_tools.h"
#include "io/gltf_accessors.h"
#include "io/gltf_writer.h"
#include "io/obj_mesh.h"
#include "io/tinygltf.h"
#include "prism_case.h"
#include "seamless/seamless.h"
#include "seamless_platform/easing_name.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <sstream>
#include <vector>

namespace {

using namespace seamless::gltf_testing;
using nlohmann::json;

const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";
const std::string kCrossObj = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";

tinygltf::Model load_model(const std::string& file) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader([](tinygltf::Image*, int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; },
                          nullptr);
    tinygltf::Model model;
    std::string error, warning;
    const bool binary = fs::path(file).extension() == ".glb";
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, file)
                           : loader.LoadASCIIFromFile(&model, &error, &warning, file);
    EXPECT_TRUE(ok) << file << ": " << error;
    return model;
}

struct Validation {
    int exit_code;
    std::vector<json> reports;
    std::string output;
};

Validation validate(const std::vector<std::string>& files) {
    std::string command = quoted(tool("node")) + " " + quoted(node_script("validate.mjs"));
    for (const std::string& f : files) command += " " + quoted(f);
    const CommandRun run = run_command(command);
    Validation v{run.exit_code, {}, run.output};
    std::istringstream lines(run.output);
    std::string line;
    while (std::getline(lines, line))
        if (!line.empty() && line[0] == '{') v.reports.push_back(json::parse(line));
    return v;
}

class GltfExport : public ScratchTest {
protected:
    struct Baked {
        std::string name, gltf, seam, report, image, ease;
        double duration;
        bool quantized;
    };

    Baked bake_case(const std::string& name, const std::string& image, const std::string& mesh, const std::string& extension,
                    const std::string& ease, double duration, const std::string& extra = "") {
        Baked b{name, path(name + extension), path(name + ".seam"), path(name + ".json"), image, ease, duration,
                extra.find("--quantize") != std::string::npos};
        const CommandRun run = bake(image + " " + mesh + " -o " + b.seam + " --report " + b.report + " --gltf " + b.gltf +
                                    " --gltf-ease " + ease + " --gltf-duration " + std::to_string(duration) + " " + extra);
        EXPECT_EQ(run.exit_code, 0) << run.output;
        return b;
    }
};

// What the file says against the .seam beside it and the bake's report.
void check_against_seam(const GltfExport* test, const std::string& gltf, const std::string& seam_path,
                        const std::string& report_path, const std::string& image_path, const std::string& ease,
                        double duration, bool quantized) {
    (void)test;
    SCOPED_TRACE(gltf);
    const tinygltf::Model model = load_model(gltf);
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    ASSERT_EQ(seam_asset_load_file(seam_path.c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
    seam_info info;
    seam_asset_get_info(asset, &info);
    const size_t m = info.vertex_count;
    const float* flat = seam_asset_flat_positions(asset);
    const float* target = seam_asset_target_positions(asset);
    const float* uv = seam_asset_uvs(asset);
    const uint32_t* indices = seam_asset_indices(asset);
    double extent = 0;
    for (int a = 0; a < 3; ++a) extent = std::max(extent, double(info.bounds_max[a]) - info.bounds_min[a]);
    const double tolerance = quantized ? extent / 65535.0 * 1.01 : extent * 1e-6;

    ASSERT_EQ(model.meshes.size(), 1u);
    ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
    const tinygltf::Primitive& p = model.meshes[0].primitives[0];
    seamless::bake::AccessorReader reader(model, gltf);
    const std::vector<double> base = reader.read_floats(p.attributes.at("POSITION"), 3, "POSITION");
    const std::vector<double> normal = reader.read_floats(p.attributes.at("NORMAL"), 3, "NORMAL");
    const std::vector<double> texcoord = reader.read_floats(p.attributes.at("TEXCOORD_0"), 2, "TEXCOORD_0");
    ASSERT_EQ(p.targets.size(), 1u);
    const std::vector<double> delta = reader.read_floats(p.targets[0].at("POSITION"), 3, "morph POSITION");
    const std::vector<double> normal_delta = reader.read_floats(p.targets[0].at("NORMAL"), 3, "morph NORMAL");
    const std::vector<uint32_t> triangles = reader.read_indices(p.indices, "indices");
    ASSERT_EQ(base.size(), m * 3);
    ASSERT_EQ(texcoord.size(), m * 2);
    ASSERT_EQ(triangles.size(), size_t{info.triangle_count} * 3);
    for (size_t k = 0; k < m * 3; ++k) {
        ASSERT_NEAR(base[k], flat[k], tolerance) << "flat " << k;
        ASSERT_NEAR(base[k] + delta[k], target[k], tolerance) << "target " << k;
    }
    for (size_t k = 0; k < m * 2; ++k) ASSERT_EQ(static_cast<float>(texcoord[k]), uv[k]) << "uv " << k;
    for (size_t k = 0; k < triangles.size(); ++k) ASSERT_EQ(triangles[k], indices[k]) << "index " << k;
    // The flat normal points along the view the bake used, towards the viewer (the report's direction).
    const json direction = json::parse(read_text(report_path))["view"]["direction"];
    const float up[3] = {direction[0].get<float>(), direction[1].get<float>(), direction[2].get<float>()};
    for (size_t i = 0; i < m; ++i) {
        double length = 0;
        for (int a = 0; a < 3; ++a) {
            ASSERT_EQ(normal[3 * i + a], up[a]);
            length += std::pow(normal[3 * i + a] + normal_delta[3 * i + a], 2);
        }
        ASSERT_NEAR(std::sqrt(length), 1.0, 1e-5) << "target normal " << i;
    }
    seam_asset_free(asset);

    // The image, unlit and double-sided.
    ASSERT_EQ(model.materials.size(), 1u);
    const tinygltf::Material& material = model.materials[0];
    EXPECT_TRUE(material.doubleSided);
    EXPECT_EQ(material.extensions.count("KHR_materials_unlit"), 1u);
    ASSERT_EQ(material.pbrMetallicRoughness.baseColorTexture.index, 0);
    ASSERT_EQ(model.images.size(), 1u);
    const seamless::bake::AccessorReader::Bytes png = reader.view_bytes(model.images[0].bufferView, "image");
    const std::vector<uint8_t> image_file = [&] {
        const std::string text = read_text(image_path);
        return std::vector<uint8_t>(text.begin(), text.end());
    }();
    if (model.images[0].mimeType == "image/png" && image_file.size() > 4 && image_file[1] == 'P') {
        EXPECT_EQ(std::vector<uint8_t>(png.data, png.data + png.size), image_file);
    } else {
        // Re-encoded as PNG: the same pixels.
        EXPECT_EQ(model.images[0].mimeType, "image/png");
        const cv::Mat written = cv::imdecode(std::vector<uint8_t>(png.data, png.data + png.size), cv::IMREAD_UNCHANGED);
        const cv::Mat original = cv::imread(image_path, cv::IMREAD_UNCHANGED);
        ASSERT_EQ(written.size(), original.size());
        EXPECT_EQ(cv::norm(written, original, cv::NORM_INF), 0.0);
    }

    // The weight animation: the easing sampled at its key times.
    ASSERT_EQ(model.animations.size(), 1u);
    const tinygltf::AnimationSampler& sampler = model.animations[0].samplers.at(0);
    EXPECT_EQ(sampler.interpolation, "LINEAR");
    EXPECT_EQ(model.animations[0].channels.at(0).target_path, "weights");
    const std::vector<double> times = reader.read_floats(sampler.input, 1, "times");
    const std::vector<double> weights = reader.read_floats(sampler.output, 1, "weights");
    ASSERT_EQ(times.size(), weights.size());
    ASSERT_GE(times.size(), 2u);
    EXPECT_EQ(times.front(), 0.0);
    EXPECT_FLOAT_EQ(static_cast<float>(times.back()), static_cast<float>(duration));
    EXPECT_EQ(weights.front(), 0.0);
    EXPECT_EQ(weights.back(), 1.0);
    seam_easing easing;
    ASSERT_TRUE(seamless::platform::parse_easing_name(ease, &easing));
    if (ease == "linear") {
        EXPECT_EQ(times.size(), 2u);
    }
    for (size_t k = 0; k < times.size(); ++k)
        EXPECT_FLOAT_EQ(static_cast<float>(weights[k]), seam_ease(&easing, static_cast<float>(times[k] / duration))) << k;

    // The objective and how it was found.
    const json report = json::parse(read_text(report_path));
    const tinygltf::Value& extras = model.meshes[0].extras.Get("seamless");
    ASSERT_TRUE(extras.IsObject());
    EXPECT_EQ(extras.Get("objective").GetNumberAsDouble(), report["best"]["objective"].get<double>());
    EXPECT_EQ(extras.Get("algorithm").Get<std::string>(), report["best"]["algorithm"].get<std::string>());
    EXPECT_EQ(extras.Get("w1").GetNumberAsDouble(), report["options"]["w1"].get<double>());
    EXPECT_EQ(extras.Get("w2").GetNumberAsDouble(), report["options"]["w2"].get<double>());
    EXPECT_EQ(extras.Get("searched").GetNumberAsDouble(), report["best"]["searched"].get<double>());
    EXPECT_EQ(extras.Get("easing").Get<std::string>(), ease);

    // The view: an --up bake names its axis and has no camera, as before views were rotations; any other
    // has an orthographic camera node looking along the view (-Z turned by the node's rotation is the
    // direction away from the viewer) with the view's screen-up as its +Y.
    const json& view = report["view"];
    if (!report["options"]["up"].is_null()) {
        EXPECT_EQ(extras.Get("up").Get<std::string>(), report["options"]["up"].get<std::string>());
        EXPECT_TRUE(model.cameras.empty());
        EXPECT_EQ(model.nodes.size(), 1u);
        return;
    }
    ASSERT_EQ(model.cameras.size(), 1u);
    EXPECT_EQ(model.cameras[0].type, "orthographic");
    ASSERT_EQ(model.nodes.size(), 2u);
    ASSERT_EQ(model.scenes.at(0).nodes, (std::vector<int>{0, 1}));
    const tinygltf::Node& camera = model.nodes[1];
    EXPECT_EQ(camera.camera, 0);
    ASSERT_EQ(camera.rotation.size(), 4u);
    const double x = camera.rotation[0], y = camera.rotation[1], z = camera.rotation[2], w = camera.rotation[3];
    // Columns 1 and 2 of the quaternion's matrix: the camera's +Y and +Z in the scene.
    const double camera_y[3] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
    const double camera_z[3] = {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(camera_z[a], view["direction"][a].get<double>(), 1e-9);
        EXPECT_NEAR(camera_y[a], view["matrix"][1][a].get<double>(), 1e-9);
    }
    // The view in the extras: R row-major, or the axis name when R is one of the three --up views.
    const tinygltf::Value& written = extras.Get("view");
    if (written.IsArray()) {
        ASSERT_EQ(written.ArrayLen(), 9u);
        for (int k = 0; k < 9; ++k) EXPECT_EQ(written.Get(k).GetNumberAsDouble(), view["matrix"][k / 3][k % 3].get<double>());
    } else {
        EXPECT_TRUE(extras.Get("up").IsString());
    }
}

TEST_F(GltfExport, EveryExportPassesTheKhronosValidatorAndReadsBackAsTheSeam) {
    ASSERT_TRUE(node_module("gltf-validator"));
    // An unseen star, a transparent image, a BMP image, and a glTF input (Y up).
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(256, 6, 0.55, 0.2), 256, 0.4,
                                                          dir_.string(), "star");
    const auto clear = seamless::testing::write_prism_case(seamless::testing::cross_outline(256), 256, 0.5, dir_.string(),
                                                           "clear", true);
    ASSERT_TRUE(cv::imwrite(path("cross.bmp"), cv::imread(kCrossPng, cv::IMREAD_COLOR)));
    const seamless::bake::Mesh obj = seamless::bake::load_obj_mesh(kCrossObj);
    seamless::testing::GltfBuilder input;
    std::vector<float> xyz;
    for (uint32_t i : obj.indices) xyz.insert(xyz.end(), {float(obj.positions[3 * i]), float(obj.positions[3 * i + 2]), float(-obj.positions[3 * i + 1])});
    input.scene({input.node(input.mesh(input.positions(xyz), -1))});
    input.write(path("input.glb"), seamless::testing::GltfStorage::Glb);

    const std::vector<Baked> cases = {
        bake_case("cross", kCrossPng, kCrossObj, ".glb", "linear", 1.0),
        bake_case("cross_eased", kCrossPng, kCrossObj, ".gltf", "spring", 2.0, "--quantize --algo all --up z"),
        bake_case("star", star.image_path, star.mesh_path, ".glb", "ease-in-out", 0.5),
        bake_case("clear", clear.image_path, clear.mesh_path, ".gltf", "bezier:0.3,0,0.2,1.4", 1.25),
        bake_case("bmp", path("cross.bmp"), kCrossObj, ".glb", "smoothstep", 1.0),
        bake_case("from_gltf", kCrossPng, path("input.glb"), ".glb", "ease", 1.0),
    };
    std::vector<std::string> files;
    for (const Baked& b : cases) {
        ASSERT_TRUE(fs::exists(b.gltf)) << b.gltf;
        files.push_back(b.gltf);
        check_against_seam(this, b.gltf, b.seam, b.report, b.image, b.ease, b.duration, b.quantized);
    }
    EXPECT_TRUE(fs::exists(path("cross_eased.bin")));
    // The cross lies across glTF's Y: seen from the top, turned by some multiple of 90 degrees.
    EXPECT_EQ(json::parse(read_text(path("from_gltf.json")))["view"]["name"].get<std::string>().rfind("top", 0), 0u);
    EXPECT_EQ(json::parse(read_text(path("from_gltf.json")))["inputs"]["welded_vertices"], xyz.size() / 3 - obj.vertex_count());

    // The writer's edges, through the library: 32-bit indices (70,000 vertices) and no triangles at all.
    for (const auto& [name, columns, rows, triangles] : std::vector<std::tuple<std::string, int, int, bool>>{
             {"big.glb", 350, 200, true}, {"points.gltf", 3, 1, false}}) {
        seamless::bake::SeamContents s;
        for (int y = 0; y < rows; ++y)
            for (int x = 0; x < columns; ++x) {
                s.flat.insert(s.flat.end(), {float(x), float(y), 0});
                s.target.insert(s.target.end(), {float(x), float(y), float((x * 7 + y * 3) % 5) * 0.1f});
                s.uvs.insert(s.uvs.end(), {(x + 0.5f) / columns, (y + 0.5f) / rows});
                s.assignment.push_back(0);
            }
        for (int y = 0; triangles && y + 1 < rows; ++y)
            for (int x = 0; x + 1 < columns; ++x) {
                const uint32_t a = static_cast<uint32_t>(y * columns + x), b = a + 1, c = a + columns, e = c + 1;
                s.indices.insert(s.indices.end(), {a, b, e, a, e, c});
            }
        s.corners = {0, 0, 1, 1};
        s.algorithm = "greedy";
        s.tool_version = "test";
        seamless::bake::GltfTransition t;
        t.seam = &s;
        const std::string text = read_text(kCrossPng);
        t.image.assign(text.begin(), text.end());
        const seamless::bake::GltfFiles out = seamless::bake::encode_gltf(t, path(name));
        std::ofstream(path(name), std::ios::binary).write(reinterpret_cast<const char*>(out.main.data()), static_cast<std::streamsize>(out.main.size()));
        if (!out.bin_path.empty())
            std::ofstream(out.bin_path, std::ios::binary).write(reinterpret_cast<const char*>(out.bin.data()), static_cast<std::streamsize>(out.bin.size()));
        files.push_back(path(name));
        const tinygltf::Model model = load_model(path(name));
        const int index_accessor = model.meshes.at(0).primitives.at(0).indices;
        if (triangles) {
            EXPECT_EQ(model.accessors.at(index_accessor).componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
        } else {
            EXPECT_EQ(model.meshes[0].primitives[0].mode, TINYGLTF_MODE_POINTS);
        }
    }

    const Validation v = validate(files);
    EXPECT_EQ(v.exit_code, 0) << v.output;
    ASSERT_EQ(v.reports.size(), files.size()) << v.output;
    for (const json& r : v.reports) {
        EXPECT_EQ(r["errors"], 0) << r.dump();
        EXPECT_EQ(r["warnings"], 0) << r.dump();
    }
}

TEST_F(GltfExport, TheValidatorCatchesABrokenFile) {
    // The validator run is a real check: a file with an accessor outside its buffer fails it.
    ASSERT_TRUE(node_module("gltf-validator"));
    seamless::testing::GltfBuilder b;
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    b.doc["accessors"][p]["count"] = 4;
    b.scene({b.node(b.mesh(p, -1))});
    b.write(path("broken.glb"), seamless::testing::GltfStorage::Glb);
    const Validation v = validate({path("broken.glb")});
    EXPECT_EQ(v.exit_code, 1) << v.output;
    ASSERT_EQ(v.reports.size(), 1u) << v.output;
    EXPECT_GT(v.reports[0]["errors"].get<int>(), 0);
}

TEST_F(GltfExport, WrittenWithTheOtherOutputsOrNotAtAll) {
    // An unwritable glTF path: exit 3, and neither the .seam nor the report appears.
    CommandRun run = bake(kCrossPng + " " + kCrossObj + " -o " + path("a.seam") + " --report " + path("a.json") + " --gltf " +
                          path("no/such/dir/a.glb"));
    EXPECT_EQ(run.exit_code, 3) << run.output;
    EXPECT_FALSE(fs::exists(path("a.seam")));
    EXPECT_FALSE(fs::exists(path("a.json")));
    // A failed bake leaves an existing .glb and .gltf/.bin as they were.
    std::ofstream(path("keep.glb")) << "old";
    std::ofstream(path("keep.gltf")) << "old";
    std::ofstream(path("keep.bin")) << "old";
    std::ofstream(path("bad.obj")) << "v 0 0 nan\n";
    for (const char* out : {"keep.glb", "keep.gltf"}) {
        run = bake(kCrossPng + " " + path("bad.obj") + " -o " + path("b.seam") + " --gltf " + path(out));
        EXPECT_EQ(run.exit_code, 1) << run.output;
        EXPECT_EQ(read_text(path(out)), "old");
    }
    EXPECT_EQ(read_text(path("keep.bin")), "old");
    EXPECT_FALSE(fs::exists(path("b.seam")));
    // Bad usage: not a glTF name, or one that is another output.
    EXPECT_EQ(bake(kCrossPng + " " + kCrossObj + " -o " + path("c.seam") + " --gltf " + path("c.obj")).exit_code, 2);
    EXPECT_EQ(bake(kCrossPng + " " + kCrossObj + " -o " + path("c.bin") + " --gltf " + path("c.gltf")).exit_code, 2);
    EXPECT_EQ(bake(kCrossPng + " " + kCrossObj + " -o " + path("c.seam") + " --gltf " + path("c.glb") + " --gltf-ease nope").exit_code, 2);
    EXPECT_FALSE(fs::exists(path("c.seam")));
    // Success: every output at once, a .gltf with its .bin.
    run = bake(kCrossPng + " " + kCrossObj + " -o " + path("d.seam") + " --gltf " + path("d.gltf"));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(fs::exists(path("d.seam")) && fs::exists(path("d.gltf")) && fs::exists(path("d.bin")));
    for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

}  // namespace
