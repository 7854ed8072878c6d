// gltf_writer.cpp: the glTF export (gltf_writer.h), as a tinygltf model serialised by tinygltf's writer.
#include "io/gltf_writer.h"

#include "io/gltf_buffer.h"
#include "io/gltf_quantized.h"
#include "io/input_error.h"
#include "io/tinygltf.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace seamless::bake {

namespace {

constexpr int kLinear = 9729, kClampToEdge = 33071;

// Keys per second of an eased weight animation, and the bounds on their count (linear needs two).
constexpr double kKeysPerSecond = 60;
constexpr int kMinIntervals = 30, kMaxIntervals = 6000;

// The target's box in view coordinates (R p): x0 x1 y0 y1 z0 z1.
struct ViewBox {
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    double extent() const {  // the box's largest side, 1 for a point
        const double e = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
        return e > 0 ? e : 1.0;
    }
};

ViewBox target_view_box(const SeamContents& s) {
    ViewBox box;
    for (size_t i = 0; i + 2 < s.target.size(); i += 3)
        for (int r = 0; r < 3; ++r) {
            const double v = s.view[3 * r] * s.target[i] + s.view[3 * r + 1] * s.target[i + 1] + s.view[3 * r + 2] * s.target[i + 2];
            box.lo[r] = i == 0 ? v : std::min(box.lo[r], v);
            box.hi[r] = i == 0 ? v : std::max(box.hi[r], v);
        }
    return box;
}

// An orthographic camera that frames the target seen along the view with a 5 % margin.
tinygltf::Camera view_camera(const SeamContents& s) {
    const ViewBox box = target_view_box(s);
    const double e = box.extent();
    tinygltf::Camera camera;
    camera.name = "seamless view";
    camera.type = "orthographic";
    camera.orthographic.xmag = std::max(0.5 * (box.hi[0] - box.lo[0]), 1e-3 * e) * 1.05;
    camera.orthographic.ymag = std::max(0.5 * (box.hi[1] - box.lo[1]), 1e-3 * e) * 1.05;
    camera.orthographic.znear = 0.5 * e;  // the camera sits e in front of the target's nearest point
    camera.orthographic.zfar = 1.5 * e + (box.hi[2] - box.lo[2]);
    return camera;
}

// The camera node: glTF cameras look along their local -Z with +Y up, so the node's rotation takes local
// axes X, Y, Z to R's rows (the matrix R^T), and it sits in front of the target's middle.
void place_view_camera(const SeamContents& s, tinygltf::Node* node) {
    const ViewBox box = target_view_box(s);
    const double in_view[3] = {0.5 * (box.lo[0] + box.hi[0]), 0.5 * (box.lo[1] + box.hi[1]), box.hi[2] + box.extent()};
    node->translation.assign(3, 0.0);
    for (int a = 0; a < 3; ++a)
        for (int r = 0; r < 3; ++r) node->translation[static_cast<size_t>(a)] += s.view[3 * r + a] * in_view[r];
    // The quaternion of M = R^T (M[a][r] = R[r][a]), by the largest of its four squares.
    const auto M = [&](int a, int r) { return s.view[3 * r + a]; };
    const double trace = M(0, 0) + M(1, 1) + M(2, 2);
    double q[4];  // x y z w
    if (trace > 0) {
        const double t = std::sqrt(trace + 1) * 2;
        q[3] = 0.25 * t, q[0] = (M(2, 1) - M(1, 2)) / t, q[1] = (M(0, 2) - M(2, 0)) / t, q[2] = (M(1, 0) - M(0, 1)) / t;
    } else if (M(0, 0) > M(1, 1) && M(0, 0) > M(2, 2)) {
        const double t = std::sqrt(1 + M(0, 0) - M(1, 1) - M(2, 2)) * 2;
        q[3] = (M(2, 1) - M(1, 2)) / t, q[0] = 0.25 * t, q[1] = (M(0, 1) + M(1, 0)) / t, q[2] = (M(0, 2) + M(2, 0)) / t;
    } else if (M(1, 1) > M(2, 2)) {
        const double t = std::sqrt(1 + M(1, 1) - M(0, 0) - M(2, 2)) * 2;
        q[3] = (M(0, 2) - M(2, 0)) / t, q[0] = (M(0, 1) + M(1, 0)) / t, q[1] = 0.25 * t, q[2] = (M(1, 2) + M(2, 1)) / t;
    } else {
        const double t = std::sqrt(1 + M(2, 2) - M(0, 0) - M(1, 1)) * 2;
        q[3] = (M(1, 0) - M(0, 1)) / t, q[0] = (M(0, 2) + M(2, 0)) / t, q[1] = (M(1, 2) + M(2, 1)) / t, q[2] = 0.25 * t;
    }
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    node->rotation = {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm};
}

// Area-weighted vertex normals of the target state; `fallback` for a vertex no triangle with area touches.
std::vector<float> target_normals(const SeamContents& s, const float fallback[3]) {
    const size_t m = s.target.size() / 3;
    std::vector<double> sum(m * 3, 0.0);
    for (size_t t = 0; t + 2 < s.indices.size(); t += 3) {
        const float* a = &s.target[3 * static_cast<size_t>(s.indices[t])];
        const float* b = &s.target[3 * static_cast<size_t>(s.indices[t + 1])];
        const float* c = &s.target[3 * static_cast<size_t>(s.indices[t + 2])];
        const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
        const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
        const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        for (int k = 0; k < 3; ++k)
            for (int axis = 0; axis < 3; ++axis) sum[3 * static_cast<size_t>(s.indices[t + k]) + axis] += n[axis];
    }
    std::vector<float> out(m * 3);
    for (size_t i = 0; i < m; ++i) {
        const double* n = &sum[3 * i];
        const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int axis = 0; axis < 3; ++axis)
            out[3 * i + axis] = length > 0 && std::isfinite(length) ? static_cast<float>(n[axis] / length) : fallback[axis];
    }
    return out;
}

// `name` as a URI reference: unreserved characters as they are, every other byte percent-encoded.
std::string uri_encode(const std::string& name) {
    static const char* kHex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : name) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
            out.push_back(static_cast<char>(c));
        } else {
            out.push_back('%');
            out.push_back(kHex[c >> 4]);
            out.push_back(kHex[c & 15]);
        }
    }
    return out;
}

tinygltf::Value number(double v) { return tinygltf::Value(v); }

// The geometry as floats: POSITION = flat, NORMAL = the flat normal, TEXCOORD_0, the morph target
// (target - flat, target normal - flat normal) and the triangles.
void add_float_geometry(const SeamContents& s, const GltfNormals& normals, BufferBuilder* buffer, tinygltf::Primitive* p) {
    const size_t m = s.flat.size() / 3;
    std::vector<float> flat_normals(m * 3), position_delta(m * 3), normal_delta(m * 3);
    for (size_t i = 0; i < m; ++i)
        for (int axis = 0; axis < 3; ++axis) {
            flat_normals[3 * i + axis] = normals.flat[axis];
            position_delta[3 * i + axis] = s.target[3 * i + axis] - s.flat[3 * i + axis];
            normal_delta[3 * i + axis] = normals.target[3 * i + axis] - normals.flat[axis];
        }
    p->attributes["POSITION"] = buffer->floats(s.flat, 3, kGltfArrayBuffer, true);
    p->attributes["NORMAL"] = buffer->floats(flat_normals, 3, kGltfArrayBuffer, false);
    p->attributes["TEXCOORD_0"] = buffer->floats(s.uvs, 2, kGltfArrayBuffer, false);
    std::map<std::string, int> target;
    target["POSITION"] = buffer->floats(position_delta, 3, kGltfArrayBuffer, true);
    target["NORMAL"] = buffer->floats(normal_delta, 3, kGltfArrayBuffer, false);
    p->targets.push_back(target);
    if (!s.indices.empty()) p->indices = buffer->indices(s.indices, m, false);
}

// The mesh's extras: targetNames and the objective, the search and the view (gltf_writer.h).
tinygltf::Value mesh_extras(const GltfTransition& transition) {
    const SeamContents& s = *transition.seam;
    tinygltf::Value::Object seamless;
    seamless["objective"] = number(s.objective);
    seamless["f1"] = number(s.f1);
    seamless["f2"] = number(s.f2);
    seamless["w1"] = number(s.w1);
    seamless["w2"] = number(s.w2);
    seamless["w3"] = number(transition.w3);
    seamless["f3"] = number(transition.f3);
    seamless["searched"] = number(transition.searched);
    seamless["algorithm"] = tinygltf::Value(s.algorithm);
    seamless["seed"] = number(static_cast<double>(s.seed));
    seamless["flip_y"] = tinygltf::Value(s.flip_y);
    if (const int axis = legacy_axis_of(s.view); axis >= 0) {
        seamless["up"] = tinygltf::Value(std::string(axis == 0 ? "x" : axis == 1 ? "y" : "z"));
    } else {
        tinygltf::Value::Array view;
        for (double v : s.view) view.push_back(number(v));
        seamless["view"] = tinygltf::Value(view);
    }
    seamless["image_width"] = number(s.image_width);
    seamless["image_height"] = number(s.image_height);
    seamless["corner_count"] = number(static_cast<double>(s.corners.size() / 2));
    seamless["easing"] = tinygltf::Value(transition.easing_name);
    seamless["duration"] = number(transition.duration_seconds);
    seamless["tool_version"] = tinygltf::Value(s.tool_version);
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(std::string("target"))});
    extras["seamless"] = tinygltf::Value(seamless);
    return tinygltf::Value(extras);
}

// The mesh and its node (node 0), and the scene with the view camera (node 1) when asked.
void add_mesh_and_scene(const GltfTransition& transition, BufferBuilder* buffer, tinygltf::Model* model) {
    const SeamContents& s = *transition.seam;
    GltfNormals normals;
    // The flat state lies in the view's image plane; its normal points at the viewer (R's row 2).
    for (int a = 0; a < 3; ++a) normals.flat[a] = static_cast<float>(s.view[6 + a]);
    normals.target = target_normals(s, normals.flat);
    tinygltf::Primitive primitive;
    tinygltf::Node node;
    node.name = "seamless";
    node.mesh = 0;
    if (transition.compression == GltfCompression::Meshopt)
        add_quantized_geometry(s, normals, transition.position_bits, buffer, &primitive, &node);
    else
        add_float_geometry(s, normals, buffer, &primitive);
    primitive.mode = s.indices.empty() ? TINYGLTF_MODE_POINTS : TINYGLTF_MODE_TRIANGLES;  // vertices only: nothing to fill
    primitive.material = 0;
    tinygltf::Mesh mesh;
    mesh.name = "seamless";
    mesh.primitives.push_back(primitive);
    mesh.weights = {0.0};
    mesh.extras = mesh_extras(transition);
    model->meshes.push_back(mesh);
    model->nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    if (transition.view_camera) {
        model->cameras.push_back(view_camera(s));
        tinygltf::Node camera;
        camera.name = "seamless view";
        camera.camera = 0;
        place_view_camera(s, &camera);
        model->nodes.push_back(camera);
        scene.nodes.push_back(1);
    }
    model->scenes.push_back(scene);
    model->defaultScene = 0;
}

// The image: an unlit, double-sided base colour texture sampled as the runtime samples it.
void add_material(const GltfTransition& transition, BufferBuilder* buffer, tinygltf::Model* model) {
    tinygltf::Image image;
    image.mimeType = transition.image_mime;
    image.bufferView = buffer->view(transition.image.data(), transition.image.size(), 0);
    model->images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.magFilter = kLinear;
    sampler.minFilter = kLinear;
    sampler.wrapS = kClampToEdge;
    sampler.wrapT = kClampToEdge;
    model->samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.source = 0;
    texture.sampler = 0;
    model->textures.push_back(texture);
    tinygltf::Material material;
    material.name = "image";
    material.pbrMetallicRoughness.baseColorTexture.index = 0;
    material.pbrMetallicRoughness.metallicFactor = 0.0;  // what a viewer without KHR_materials_unlit shows
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    material.doubleSided = true;  // the flat state shows the image whichever way a triangle faces
    material.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object{});
    model->materials.push_back(material);
}

// The morph weight from 0 to 1: the easing sampled at kKeysPerSecond, interpolated linearly between.
void add_animation(const GltfTransition& transition, BufferBuilder* buffer, tinygltf::Model* model) {
    const bool linear = transition.easing.kind == SEAM_EASING_LINEAR;
    const int intervals =
        linear ? 1
               : std::clamp(static_cast<int>(std::ceil(kKeysPerSecond * transition.duration_seconds)), kMinIntervals, kMaxIntervals);
    std::vector<float> times, weights;
    for (int k = 0; k <= intervals; ++k) {
        const float x = static_cast<float>(k) / static_cast<float>(intervals);
        times.push_back(k == intervals ? static_cast<float>(transition.duration_seconds)
                                       : static_cast<float>(transition.duration_seconds * k / intervals));
        weights.push_back(seam_ease(&transition.easing, x));
    }
    tinygltf::AnimationSampler animation_sampler;
    animation_sampler.input = buffer->floats(times, 1, 0, true);
    animation_sampler.output = buffer->floats(weights, 1, 0, false);
    animation_sampler.interpolation = "LINEAR";
    tinygltf::AnimationChannel channel;
    channel.sampler = 0;
    channel.target_node = 0;
    channel.target_path = "weights";
    tinygltf::Animation animation;
    animation.name = "transition";
    animation.samplers.push_back(animation_sampler);
    animation.channels.push_back(channel);
    model->animations.push_back(animation);
}

// The file(s): tinygltf serialises the JSON (buffer 0's bytes taken out), the buffers and the views'
// extensions are written into it (BufferBuilder::finish_json), then a GLB gets buffer 0 as its BIN chunk
// and a .gltf names the .bin beside it.
GltfFiles serialise(tinygltf::Model* model, const BufferBuilder& buffer, const std::string& path) {
    GltfFiles files;
    files.bin = std::move(model->buffers[0].data);
    model->buffers[0].data.clear();
    std::ostringstream out;
    tinygltf::TinyGLTF().WriteGltfSceneToStream(model, out, false, false);
    nlohmann::json doc = nlohmann::json::parse(out.str());
    if (!is_gltf_json_path(path)) {
        buffer.finish_json(&doc, files.bin.size(), "");
        files.main = glb_container(doc.dump(), files.bin);
        files.bin.clear();
        return files;
    }
    const std::filesystem::path bin = std::filesystem::path(path).replace_extension(".bin");
    files.bin_path = bin.string();
    buffer.finish_json(&doc, files.bin.size(), uri_encode(bin.filename().string()));
    const std::string text = doc.dump(2) + "\n";
    files.main.assign(text.begin(), text.end());
    return files;
}

}  // namespace

bool is_gltf_json_path(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension == ".gltf";
}

GltfFiles encode_gltf(const GltfTransition& transition, const std::string& path) {
    assert(transition.seam && transition.duration_seconds > 0);
    const SeamContents& s = *transition.seam;
    assert(!s.flat.empty() && s.target.size() == s.flat.size() && s.uvs.size() * 3 == s.flat.size() * 2 &&
           s.indices.size() % 3 == 0);

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "seamless-bake " + s.tool_version;
    BufferBuilder buffer(&model);
    add_mesh_and_scene(transition, &buffer, &model);
    add_material(transition, &buffer, &model);
    add_animation(transition, &buffer, &model);
    model.extensionsUsed.push_back("KHR_materials_unlit");
    if (transition.compression == GltfCompression::Meshopt) {
        // Neither is optional: the quantised attributes need KHR_mesh_quantization, and the fallback
        // buffer holds no data.
        for (const char* name : {"KHR_mesh_quantization", "EXT_meshopt_compression"}) {
            model.extensionsUsed.push_back(name);
            model.extensionsRequired.push_back(name);
        }
    }
    return serialise(&model, buffer, path);
}

}  // namespace seamless::bake
