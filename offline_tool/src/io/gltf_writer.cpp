// gltf_writer.cpp: the glTF export (gltf_writer.h), as a tinygltf model serialised by tinygltf's writer.
#include "io/gltf_writer.h"

#include "io/input_error.h"
#include "io/tinygltf.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace seamless::bake {

namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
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

// Buffer 0 of `model`, filled view by view, each view 4-byte aligned.
class BufferBuilder {
public:
    explicit BufferBuilder(tinygltf::Model* model) : model_(model) { model_->buffers.resize(1); }

    int view(const void* data, size_t size, int target) {
        std::vector<unsigned char>& bytes = model_->buffers[0].data;
        while (bytes.size() % 4 != 0) bytes.push_back(0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = bytes.size();
        v.byteLength = size;
        v.target = target;
        const unsigned char* p = static_cast<const unsigned char*>(data);
        bytes.insert(bytes.end(), p, p + size);
        model_->bufferViews.push_back(v);
        return static_cast<int>(model_->bufferViews.size() - 1);
    }

    // A float accessor of `components` per element over `values`, with min and max when asked.
    int floats(const std::vector<float>& values, int components, int target, bool bounds) {
        const size_t count = values.size() / static_cast<size_t>(components);
        tinygltf::Accessor a;
        a.bufferView = view(values.data(), values.size() * sizeof(float), target);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.count = count;
        a.type = components == 1 ? TINYGLTF_TYPE_SCALAR : components == 2 ? TINYGLTF_TYPE_VEC2 : TINYGLTF_TYPE_VEC3;
        if (bounds && count > 0) {
            a.minValues.assign(static_cast<size_t>(components), INFINITY);
            a.maxValues.assign(static_cast<size_t>(components), -INFINITY);
            for (size_t k = 0; k < count; ++k)
                for (int c = 0; c < components; ++c) {
                    const double v = values[k * components + c];
                    a.minValues[c] = std::min(a.minValues[c], v);
                    a.maxValues[c] = std::max(a.maxValues[c], v);
                }
        }
        return accessor(a);
    }

    // Triangle indices as UNSIGNED_SHORT when every index fits below 65535 (the reserved restart value),
    // else UNSIGNED_INT.
    int indices(const std::vector<uint32_t>& indices, size_t vertex_count) {
        tinygltf::Accessor a;
        a.count = indices.size();
        a.type = TINYGLTF_TYPE_SCALAR;
        if (vertex_count <= 65535) {
            std::vector<uint16_t> narrow(indices.begin(), indices.end());
            a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
            a.bufferView = view(narrow.data(), narrow.size() * 2, kElementArrayBuffer);
        } else {
            a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
            a.bufferView = view(indices.data(), indices.size() * 4, kElementArrayBuffer);
        }
        return accessor(a);
    }

private:
    int accessor(const tinygltf::Accessor& a) {
        model_->accessors.push_back(a);
        return static_cast<int>(model_->accessors.size() - 1);
    }

    tinygltf::Model* model_;
};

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

// The image as glTF takes it: PNG and JPEG as they are, anything else re-encoded as PNG.
void gltf_image(const std::vector<uint8_t>& file, std::vector<uint8_t>* bytes, std::string* mime) {
    static const uint8_t kPng[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (file.size() >= 8 && std::memcmp(file.data(), kPng, 8) == 0) {
        *bytes = file;
        *mime = "image/png";
        return;
    }
    if (file.size() >= 3 && file[0] == 0xFF && file[1] == 0xD8 && file[2] == 0xFF) {
        *bytes = file;
        *mime = "image/jpeg";
        return;
    }
    const cv::Mat decoded = cv::imdecode(file, cv::IMREAD_UNCHANGED);
    if (decoded.empty() || !cv::imencode(".png", decoded, *bytes))
        throw InputError("", "the image cannot be re-encoded as PNG for the glTF output");
    *mime = "image/png";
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

}  // namespace

bool is_gltf_json_path(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension == ".gltf";
}

GltfFiles encode_gltf(const GltfTransition& transition, const std::string& path) {
    assert(transition.seam && transition.duration_seconds > 0);
    const SeamContents& s = *transition.seam;
    const size_t m = s.flat.size() / 3;
    assert(s.target.size() == m * 3 && s.uvs.size() == m * 2 && s.indices.size() % 3 == 0);

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "seamless-bake " + s.tool_version;
    BufferBuilder buffer(&model);

    // The flat state lies in the view's image plane; its normal points at the viewer (R's row 2).
    const float flat_normal[3] = {static_cast<float>(s.view[6]), static_cast<float>(s.view[7]), static_cast<float>(s.view[8])};
    std::vector<float> normals(m * 3), position_delta(m * 3), normal_delta(m * 3);
    const std::vector<float> target_n = target_normals(s, flat_normal);
    for (size_t i = 0; i < m; ++i)
        for (int axis = 0; axis < 3; ++axis) {
            normals[3 * i + axis] = flat_normal[axis];
            position_delta[3 * i + axis] = s.target[3 * i + axis] - s.flat[3 * i + axis];
            normal_delta[3 * i + axis] = target_n[3 * i + axis] - flat_normal[axis];
        }

    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = buffer.floats(s.flat, 3, kArrayBuffer, true);
    primitive.attributes["NORMAL"] = buffer.floats(normals, 3, kArrayBuffer, false);
    primitive.attributes["TEXCOORD_0"] = buffer.floats(s.uvs, 2, kArrayBuffer, false);
    std::map<std::string, int> target;
    target["POSITION"] = buffer.floats(position_delta, 3, kArrayBuffer, true);
    target["NORMAL"] = buffer.floats(normal_delta, 3, kArrayBuffer, false);
    primitive.targets.push_back(target);
    if (s.indices.empty()) primitive.mode = TINYGLTF_MODE_POINTS;  // vertices only: nothing to fill
    else primitive.indices = buffer.indices(s.indices, m);
    primitive.material = 0;

    tinygltf::Mesh mesh;
    mesh.name = "seamless";
    mesh.primitives.push_back(primitive);
    mesh.weights = {0.0};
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
    mesh.extras = tinygltf::Value(extras);
    model.meshes.push_back(mesh);

    tinygltf::Node node;
    node.name = "seamless";
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    if (transition.view_camera) {
        model.cameras.push_back(view_camera(s));
        tinygltf::Node camera;
        camera.name = "seamless view";
        camera.camera = 0;
        place_view_camera(s, &camera);
        model.nodes.push_back(camera);
        scene.nodes.push_back(1);
    }
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    // The image: an unlit, double-sided base colour texture sampled as the runtime samples it.
    tinygltf::Image image;
    std::vector<uint8_t> image_bytes;
    gltf_image(transition.image, &image_bytes, &image.mimeType);
    image.bufferView = buffer.view(image_bytes.data(), image_bytes.size(), 0);
    model.images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.magFilter = kLinear;
    sampler.minFilter = kLinear;
    sampler.wrapS = kClampToEdge;
    sampler.wrapT = kClampToEdge;
    model.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.source = 0;
    texture.sampler = 0;
    model.textures.push_back(texture);
    tinygltf::Material material;
    material.name = "image";
    material.pbrMetallicRoughness.baseColorTexture.index = 0;
    material.pbrMetallicRoughness.metallicFactor = 0.0;  // what a viewer without KHR_materials_unlit shows
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    material.doubleSided = true;  // the flat state shows the image whichever way a triangle faces
    material.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object{});
    model.materials.push_back(material);
    model.extensionsUsed.push_back("KHR_materials_unlit");

    // The morph weight from 0 to 1: the easing sampled at kKeysPerSecond, interpolated linearly between.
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
    animation_sampler.input = buffer.floats(times, 1, 0, true);
    animation_sampler.output = buffer.floats(weights, 1, 0, false);
    animation_sampler.interpolation = "LINEAR";
    tinygltf::AnimationChannel channel;
    channel.sampler = 0;
    channel.target_node = 0;
    channel.target_path = "weights";
    tinygltf::Animation animation;
    animation.name = "transition";
    animation.samplers.push_back(animation_sampler);
    animation.channels.push_back(channel);
    model.animations.push_back(animation);

    tinygltf::TinyGLTF writer;
    GltfFiles files;
    std::ostringstream out;
    if (!is_gltf_json_path(path)) {
        writer.WriteGltfSceneToStream(&model, out, false, true);
    } else {
        // tinygltf embeds a buffer as a data URI when it writes to a stream; the buffer goes to the .bin
        // instead, and the JSON names it.
        files.bin = std::move(model.buffers[0].data);
        model.buffers[0].data.clear();
        writer.WriteGltfSceneToStream(&model, out, false, false);
        nlohmann::json doc = nlohmann::json::parse(out.str());
        const std::filesystem::path bin = std::filesystem::path(path).replace_extension(".bin");
        files.bin_path = bin.string();
        doc["buffers"][0] = {{"byteLength", files.bin.size()}, {"uri", uri_encode(bin.filename().string())}};
        out.str(doc.dump(2) + "\n");
    }
    const std::string text = out.str();
    files.main.assign(text.begin(), text.end());
    return files;
}

}  // namespace seamless::bake
