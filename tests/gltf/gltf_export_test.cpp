// The glTF export (--gltf, offline_tool/src/io/gltf_writer.h): every exported file of several cases
// passes the Khronos glTF-Validator with 0 errors and 0 warnings, and reads back (tinygltf) as the same
// transition as the .seam beside it: flat base, target - flat morph target, the .seam's UVs and
// triangles, the image, the eased weight animation, the objective in extras. Written atomically. The
// meshopt export (--gltf-compress meshopt) keeps every vertex, passes the validator as it is and with its
// views decoded, and holds both states within its stated bound of the float export (docs/gltf.md).
#include "gltf_builder.h"
#include "gltf_tools.h"
#include "io/gltf_accessors.h"
#include "io/gltf_buffer.h"
#include "io/gltf_mesh.h"
#include "io/gltf_quantized.h"
#include "io/gltf_writer.h"
#include "io/obj_mesh.h"
#include "io/tinygltf.h"
#include "prism_case.h"
#include "seamless/seamless.h"
#include "seamless_platform/easing_name.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstring>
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

// A meshopt export with every EXT_meshopt_compression view decoded by the baker's reader into a plain
// view of one buffer (the fallback buffer and the extension dropped), as `file`.decoded.glb: what the
// validator cannot look into (it does not decode the extension) it checks there, and tinygltf reads it.
std::string decoded_copy(const std::string& file) {
    const tinygltf::Model model = seamless::bake::load_gltf_model(file);
    seamless::bake::AccessorReader reader(model, file);
    const std::string bytes = read_text(file);
    const bool glb = bytes.rfind("glTF", 0) == 0;
    uint32_t json_length = 0;
    if (glb) std::memcpy(&json_length, bytes.data() + 12, 4);
    json doc = glb ? json::parse(bytes.substr(20, json_length)) : json::parse(bytes);
    std::vector<uint8_t> bin;
    for (size_t i = 0; i < doc["bufferViews"].size(); ++i) {
        const seamless::bake::AccessorReader::Bytes view = reader.view_bytes(static_cast<int>(i), "view");
        while (bin.size() % 4 != 0) bin.push_back(0);
        json& v = doc["bufferViews"][i];
        v["buffer"] = 0;
        v["byteOffset"] = bin.size();
        v.erase("extensions");
        bin.insert(bin.end(), view.data, view.data + view.size);
    }
    doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
    for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
        json kept = json::array();
        for (const json& name : doc[list])
            if (name != "EXT_meshopt_compression") kept.push_back(name);
        doc[list] = kept;
    }
    const std::vector<uint8_t> out = seamless::bake::glb_container(doc.dump(), bin);
    const std::string copy = file + ".decoded.glb";
    std::ofstream(copy, std::ios::binary).write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
    return copy;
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

// The validator reports every one of `files`, each with no error and no warning.
void expect_valid(const std::vector<std::string>& files) {
    const Validation v = validate(files);
    EXPECT_EQ(v.exit_code, 0) << v.output;
    ASSERT_EQ(v.reports.size(), files.size()) << v.output;
    for (const json& r : v.reports) {
        EXPECT_EQ(r["errors"], 0) << r.dump();
        EXPECT_EQ(r["warnings"], 0) << r.dump();
    }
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

// How closely an export must hold the .seam: a float export to float rounding (a quantised .seam's
// positions to its 16-bit grid), a meshopt export to its own grid and quantised normals and UVs.
struct Precision {
    double position = 0;        // per coordinate; 0: derived from the .seam's box as for a float export
    double uv = 0;              // 0: exactly the .seam's floats
    double normal = 0;          // 0: exactly the view's direction
    double target_normal = 1e-5;  // |flat normal + its morph delta| - 1
    bool rotated_triangles = false;  // the index codec may rotate a triangle's corners (winding kept)
};

// The bound a meshopt export keeps (docs/gltf.md): half a step of the grid over the largest side L of
// the box of both states, step = L / (2^bits - 1); computed here from the .seam, not by the writer.
Precision meshopt_precision(const std::string& seam_path, int bits) {
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_file(seam_path.c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
    seam_info info;
    seam_asset_get_info(asset, &info);
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const float* state : {seam_asset_flat_positions(asset), seam_asset_target_positions(asset)})
        for (size_t k = 0; k < size_t{info.vertex_count} * 3; ++k) {
            lo[k % 3] = std::min(lo[k % 3], double(state[k]));
            hi[k % 3] = std::max(hi[k % 3], double(state[k]));
        }
    seam_asset_free(asset);
    const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    Precision p;
    // Half a step, and the float arithmetic of origin + step * q (a few ulps of the box's coordinates).
    p.position = side / (std::ldexp(1.0, bits) - 1) / 2 + 4e-7 * std::max({side, std::fabs(lo[0]), std::fabs(lo[1]), std::fabs(lo[2])});
    p.uv = 0.5 / 65535 + 1e-7;
    p.normal = 0.5 / 32767 + 1e-7;
    // The exponential filter's 8-bit mantissa (one exponent a vertex): a delta component within 2 / 254.
    p.target_normal = std::sqrt(3.0) * 2 / 254;
    p.rotated_triangles = true;
    return p;
}

// Triangle k of `a` and of `b` are the same triangle, corners rotated at most (winding kept).
bool same_triangle(const uint32_t* a, const uint32_t* b) {
    for (int r = 0; r < 3; ++r)
        if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
    return false;
}

// What the file says against the .seam beside it and the bake's report.
void check_against_seam(const GltfExport* test, const std::string& gltf, const std::string& seam_path,
                        const std::string& report_path, const std::string& image_path, const std::string& ease,
                        double duration, bool quantized, const Precision& precision = Precision{}) {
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
    const double tolerance = precision.position > 0 ? precision.position : quantized ? extent / 65535.0 * 1.01 : extent * 1e-6;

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
    // The mesh node's translation and uniform scale (a meshopt export's dequantisation; none for floats).
    const tinygltf::Node& mesh_node = model.nodes.at(0);
    const double scale = mesh_node.scale.empty() ? 1.0 : mesh_node.scale[0];
    for (size_t k = 0; k < m * 3; ++k) {
        const double origin = mesh_node.translation.empty() ? 0.0 : mesh_node.translation[k % 3];
        ASSERT_NEAR(origin + scale * base[k], flat[k], tolerance) << "flat " << k;
        ASSERT_NEAR(origin + scale * (base[k] + delta[k]), target[k], tolerance) << "target " << k;
    }
    for (size_t k = 0; k < m * 2; ++k) {
        if (precision.uv > 0) ASSERT_NEAR(texcoord[k], uv[k], precision.uv) << "uv " << k;
        else ASSERT_EQ(static_cast<float>(texcoord[k]), uv[k]) << "uv " << k;
    }
    for (size_t t = 0; t < triangles.size(); t += 3) {
        if (precision.rotated_triangles) ASSERT_TRUE(same_triangle(&triangles[t], &indices[t])) << "triangle " << t / 3;
        else for (size_t k = t; k < t + 3; ++k) ASSERT_EQ(triangles[k], indices[k]) << "index " << k;
    }
    // The flat normal points along the view the bake used, towards the viewer (the report's direction).
    const json direction = json::parse(read_text(report_path))["view"]["direction"];
    const float up[3] = {direction[0].get<float>(), direction[1].get<float>(), direction[2].get<float>()};
    for (size_t i = 0; i < m; ++i) {
        double length = 0;
        for (int a = 0; a < 3; ++a) {
            if (precision.normal > 0) ASSERT_NEAR(normal[3 * i + a], up[a], precision.normal);
            else ASSERT_EQ(normal[3 * i + a], up[a]);
            length += std::pow(normal[3 * i + a] + normal_delta[3 * i + a], 2);
        }
        ASSERT_NEAR(std::sqrt(length), 1.0, precision.target_normal) << "target normal " << i;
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

void write_export(const seamless::bake::GltfTransition& t, const std::string& file) {
    const seamless::bake::GltfFiles out = seamless::bake::encode_gltf(t, file);
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(out.main.data()), static_cast<std::streamsize>(out.main.size()));
    if (!out.bin_path.empty())
        std::ofstream(out.bin_path, std::ios::binary).write(reinterpret_cast<const char*>(out.bin.data()), static_cast<std::streamsize>(out.bin.size()));
}

// An export as the baker's reader decodes it, in scene coordinates (the mesh node's transform applied).
struct DecodedExport {
    std::vector<double> flat, target, uv;
    std::vector<uint32_t> triangles;
};

DecodedExport decode_export(const std::string& file) {
    const tinygltf::Model model = seamless::bake::load_gltf_model(file);
    seamless::bake::AccessorReader reader(model, file);
    const tinygltf::Primitive& p = model.meshes.at(0).primitives.at(0);
    const tinygltf::Node& node = model.nodes.at(0);
    DecodedExport d;
    d.flat = reader.read_floats(p.attributes.at("POSITION"), 3, "POSITION");
    const std::vector<double> delta = reader.read_floats(p.targets.at(0).at("POSITION"), 3, "morph POSITION");
    d.uv = reader.read_floats(p.attributes.at("TEXCOORD_0"), 2, "TEXCOORD_0");
    if (p.indices >= 0) d.triangles = reader.read_indices(p.indices, "indices");
    d.target.resize(d.flat.size());
    const double scale = node.scale.empty() ? 1.0 : node.scale.at(0);
    for (size_t k = 0; k < d.flat.size(); ++k) {
        const double origin = node.translation.empty() ? 0.0 : node.translation.at(k % 3);
        d.target[k] = origin + scale * (d.flat[k] + delta.at(k));
        d.flat[k] = origin + scale * d.flat[k];
    }
    return d;
}

// Two triangles a cell of a columns x rows grid of vertices, row-major, wound alike.
std::vector<uint32_t> grid_triangles(int columns, int rows) {
    std::vector<uint32_t> indices;
    for (int y = 0; y + 1 < rows; ++y)
        for (int x = 0; x + 1 < columns; ++x) {
            const uint32_t a = static_cast<uint32_t>(y * columns + x), b = a + 1, c = a + columns, e = c + 1;
            indices.insert(indices.end(), {a, b, e, a, e, c});
        }
    return indices;
}

// A grid transition whose flat state puts each 2 x 2 block of vertices on one point (as the vertices
// matched to one corner are), with a target off any grid.
seamless::bake::SeamContents block_transition(int columns, int rows) {
    seamless::bake::SeamContents s;
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < columns; ++x) {
            const float fx = static_cast<float>(x / 2 * 2), fy = static_cast<float>(y / 2 * 2);
            s.flat.insert(s.flat.end(), {fx * 0.37f - 3.1f, fy * 0.37f + 1.7f, 0.25f});
            s.target.insert(s.target.end(), {x * 0.41f - 2.9f, y * 0.39f + 1.3f, 1.9f * std::sin(0.3f * x) * std::cos(0.2f * y)});
            s.uvs.insert(s.uvs.end(), {(fx + 0.5f) / columns, (fy + 0.5f) / rows});
            s.assignment.push_back(static_cast<uint32_t>((y / 2) * ((columns + 1) / 2) + x / 2));
        }
    s.indices = grid_triangles(columns, rows);
    s.corners = {0, 0, 1, 1};
    s.algorithm = "greedy";
    s.tool_version = "test";
    return s;
}

// The largest side of the box of both states, computed here (not by the writer).
double box_side(const seamless::bake::SeamContents& s) {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const std::vector<float>* state : {&s.flat, &s.target})
        for (size_t k = 0; k < state->size(); ++k) {
            lo[k % 3] = std::min(lo[k % 3], double((*state)[k]));
            hi[k % 3] = std::max(hi[k % 3], double((*state)[k]));
        }
    return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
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
        if (triangles) s.indices = grid_triangles(columns, rows);
        s.corners = {0, 0, 1, 1};
        s.algorithm = "greedy";
        s.tool_version = "test";
        seamless::bake::GltfTransition t;
        t.seam = &s;
        const std::string text = read_text(kCrossPng);
        t.image.assign(text.begin(), text.end());
        write_export(t, path(name));
        files.push_back(path(name));
        const tinygltf::Model model = load_model(path(name));
        const int index_accessor = model.meshes.at(0).primitives.at(0).indices;
        if (triangles) {
            EXPECT_EQ(model.accessors.at(index_accessor).componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
        } else {
            EXPECT_EQ(model.meshes[0].primitives[0].mode, TINYGLTF_MODE_POINTS);
        }
    }

    expect_valid(files);
}

TEST_F(GltfExport, MeshoptKeepsEveryVertexAndAgreesWithTheFloatExportWithinItsBound) {
    ASSERT_TRUE(node_module("gltf-validator"));
    const seamless::bake::SeamContents s = block_transition(60, 40);
    const size_t m = s.flat.size() / 3;
    seamless::bake::GltfTransition t;
    t.seam = &s;
    const std::string text = read_text(kCrossPng);
    t.image.assign(text.begin(), text.end());
    write_export(t, path("float.glb"));
    const DecodedExport plain = decode_export(path("float.glb"));
    const seamless::bake::Mesh plain_mesh = seamless::bake::load_gltf_mesh(path("float.glb"));
    std::vector<std::string> files = {path("float.glb")};
    std::map<int, double> error_at, bound_at;
    for (const auto& [bits, name] : std::vector<std::pair<int, std::string>>{{14, "meshopt14.glb"}, {8, "meshopt8.gltf"}}) {
        SCOPED_TRACE(name);
        t.compression = seamless::bake::GltfCompression::Meshopt;
        t.position_bits = bits;
        write_export(t, path(name));
        const DecodedExport q = decode_export(path(name));
        // Every vertex kept, none welded: the flat state's coincident vertices keep their own targets.
        ASSERT_EQ(q.flat.size(), m * 3);
        ASSERT_EQ(q.target.size(), m * 3);
        EXPECT_NE(q.target[0], q.target[3]);
        EXPECT_EQ(q.flat[0], q.flat[3]);
        // Both states within half a step of the grid over the box of both, step = L / (2^bits - 1).
        bound_at[bits] = box_side(s) / (std::ldexp(1.0, bits) - 1) / 2;
        double error = 0;
        for (size_t k = 0; k < m * 3; ++k)
            error = std::max({error, std::fabs(q.flat[k] - plain.flat[k]), std::fabs(q.target[k] - plain.target[k])});
        error_at[bits] = error;
        EXPECT_LE(error, bound_at[bits] * (1 + 1e-5)) << "bits " << bits;
        for (size_t k = 0; k < m * 2; ++k) ASSERT_NEAR(q.uv[k], plain.uv[k], 0.5 / 65535 + 1e-7) << "uv " << k;
        ASSERT_EQ(q.triangles.size(), plain.triangles.size());
        for (size_t k = 0; k < q.triangles.size(); k += 3) ASSERT_TRUE(same_triangle(&q.triangles[k], &plain.triangles[k])) << k / 3;
        // The baker reads its own file back as it reads the float one (welded the same, within the bound).
        const seamless::bake::Mesh mesh = seamless::bake::load_gltf_mesh(path(name));
        ASSERT_EQ(mesh.vertex_count(), plain_mesh.vertex_count());
        ASSERT_EQ(mesh.indices.size(), plain_mesh.indices.size());
        for (size_t k = 0; k < mesh.indices.size(); k += 3) ASSERT_TRUE(same_triangle(&mesh.indices[k], &plain_mesh.indices[k])) << k / 3;
        for (size_t k = 0; k < mesh.positions.size(); ++k)
            ASSERT_NEAR(mesh.positions[k], plain_mesh.positions[k], bound_at[bits] * (1 + 1e-5)) << k;
        files.push_back(path(name));
        files.push_back(decoded_copy(path(name)));
    }
    std::printf("largest coordinate error: %.3g at 14 bits (bound %.3g), %.3g at 8 bits (bound %.3g)\n", error_at[14],
                bound_at[14], error_at[8], bound_at[8]);
    // The grid decides the error: 8 bits move coordinates by more than the 14-bit bound allows.
    EXPECT_GT(error_at[8], bound_at[14]);
    expect_valid(files);
}

TEST_F(GltfExport, MeshoptExportsPassTheValidatorAndReadBackAsTheSeam) {
    ASSERT_TRUE(node_module("gltf-validator"));
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(256, 6, 0.55, 0.2), 256, 0.4,
                                                          dir_.string(), "star");
    const std::vector<Baked> cases = {
        bake_case("cross", kCrossPng, kCrossObj, ".glb", "linear", 1.0, "--gltf-compress meshopt"),
        bake_case("star", star.image_path, star.mesh_path, ".gltf", "ease-in-out", 0.5, "--gltf-compress meshopt --layout raw"),
        bake_case("cross_up", kCrossPng, kCrossObj, ".glb", "spring", 2.0, "--gltf-compress meshopt --gltf-position-bits 10 --up z"),
    };
    std::vector<std::string> files;
    for (const Baked& b : cases) {
        ASSERT_TRUE(fs::exists(b.gltf)) << b.gltf;
        const json doc = b.gltf.size() > 5 && b.gltf.substr(b.gltf.size() - 5) == ".gltf"
                             ? json::parse(read_text(b.gltf))
                             : [&] {
                                   const std::string bytes = read_text(b.gltf);
                                   uint32_t length = 0;
                                   std::memcpy(&length, bytes.data() + 12, 4);
                                   return json::parse(bytes.substr(20, length));
                               }();
        // Both extensions used and required; the fallback buffer holds no data; every view of the mesh and
        // none of the image compressed.
        for (const char* list : {"extensionsUsed", "extensionsRequired"})
            for (const char* name : {"KHR_mesh_quantization", "EXT_meshopt_compression"})
                EXPECT_NE(std::find(doc[list].begin(), doc[list].end(), name), doc[list].end()) << list << " " << name;
        ASSERT_EQ(doc["buffers"].size(), 2u);
        EXPECT_FALSE(doc["buffers"][1].contains("uri"));
        EXPECT_TRUE(doc["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"].get<bool>());
        const json& primitive = doc["meshes"][0]["primitives"][0];
        std::vector<int> mesh_accessors = {primitive["indices"].get<int>(), primitive["targets"][0]["POSITION"].get<int>(),
                                           primitive["targets"][0]["NORMAL"].get<int>()};
        for (const auto& [name, accessor] : primitive["attributes"].items()) mesh_accessors.push_back(accessor.get<int>());
        for (int a : mesh_accessors)
            EXPECT_TRUE(doc["bufferViews"][doc["accessors"][a]["bufferView"].get<int>()]["extensions"].contains("EXT_meshopt_compression"));
        EXPECT_FALSE(doc["bufferViews"][doc["images"][0]["bufferView"].get<int>()].contains("extensions"));
        const int bits = json::parse(read_text(b.report))["options"]["gltf_position_bits"].get<int>();
        EXPECT_EQ(bits, b.name == "cross_up" ? 10 : 14);
        const std::string copy = decoded_copy(b.gltf);
        files.push_back(b.gltf);
        files.push_back(copy);
        check_against_seam(this, copy, b.seam, b.report, b.image, b.ease, b.duration, false, meshopt_precision(b.seam, bits));
    }
    expect_valid(files);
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
    for (const char* compress : {"none", "meshopt"})
        for (const char* out : {"keep.glb", "keep.gltf"}) {
            run = bake(kCrossPng + " " + path("bad.obj") + " -o " + path("b.seam") + " --gltf " + path(out) +
                       " --gltf-compress " + compress);
            EXPECT_EQ(run.exit_code, 1) << run.output;
            EXPECT_EQ(read_text(path(out)), "old");
        }
    // A meshopt export to an unwritable path: exit 3, nothing written.
    run = bake(kCrossPng + " " + kCrossObj + " -o " + path("e.seam") + " --gltf " + path("no/such/dir/e.glb") +
               " --gltf-compress meshopt");
    EXPECT_EQ(run.exit_code, 3) << run.output;
    EXPECT_FALSE(fs::exists(path("e.seam")));
    EXPECT_EQ(read_text(path("keep.bin")), "old");
    EXPECT_FALSE(fs::exists(path("b.seam")));
    // Bad usage: not a glTF name, or one that is another output.
    EXPECT_EQ(bake(kCrossPng + " " + kCrossObj + " -o " + path("c.seam") + " --gltf " + path("c.obj")).exit_code, 2);
    EXPECT_EQ(bake(kCrossPng + " " + kCrossObj + " -o " + path("c.bin") + " --gltf " + path("c.gltf")).exit_code, 2);
    EXPECT_EQ(bake(kCrossPng + " " + kCrossObj + " -o " + path("c.seam") + " --gltf " + path("c.glb") + " --gltf-ease nope").exit_code, 2);
    EXPECT_EQ(bake(kCrossPng + " " + kCrossObj + " -o " + path("c.seam") + " --gltf " + path("c.glb") + " --gltf-compress zstd").exit_code, 2);
    for (const char* bits : {"7", "16"})
        EXPECT_EQ(bake(kCrossPng + " " + kCrossObj + " -o " + path("c.seam") + " --gltf " + path("c.glb") +
                       " --gltf-compress meshopt --gltf-position-bits " + bits).exit_code, 2);
    EXPECT_FALSE(fs::exists(path("c.seam")));
    // Success: every output at once, a .gltf with its .bin.
    run = bake(kCrossPng + " " + kCrossObj + " -o " + path("d.seam") + " --gltf " + path("d.gltf"));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(fs::exists(path("d.seam")) && fs::exists(path("d.gltf")) && fs::exists(path("d.bin")));
    for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

}  // namespace
