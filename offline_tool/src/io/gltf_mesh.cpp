// gltf_mesh.cpp: glTF input (gltf_mesh.h). This file reads the file and checks its container and JSON
// (gltf_json_checks.h) before tinygltf parses it, hands tinygltf only what it may safely parse, checks
// what tinygltf leaves unchecked, walks the default scene, and welds each placed primitive.
#include "io/gltf_mesh.h"

#include "io/gltf_accessors.h"
#include "io/gltf_draco.h"
#include "io/gltf_files.h"
#include "io/gltf_json_checks.h"
#include "io/gltf_limits.h"
#include "io/input_error.h"
#include "seamless/seam_format.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <functional>
#include <unordered_map>

namespace seamless::bake {

namespace {

constexpr size_t kMaxPlacements = size_t{1} << 20;  // node visits: a node graph cannot multiply past this

// The required extensions a file may name: those decoded here, and those that concern only what the
// baker does not read (materials, textures, lights). Any other required extension is refused.
bool extension_supported(const std::string& name) {
    static const char* const kSupported[] = {"KHR_mesh_quantization", "EXT_meshopt_compression",
                                             "KHR_draco_mesh_compression", "KHR_texture_transform",
                                             "KHR_texture_basisu", "EXT_texture_webp", "EXT_texture_avif",
                                             "KHR_lights_punctual"};
    for (const char* supported : kSupported)
        if (name == supported) return true;
    return name.rfind("KHR_materials_", 0) == 0;
}

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    return text;
}

// tinygltf is given no file access: the loader reads the files a glTF names itself (gltf_files.h) and
// hands tinygltf their bytes.
tinygltf::FsCallbacks no_file_access() {
    tinygltf::FsCallbacks fs{};
    fs.FileExists = [](const std::string&, void*) { return false; };
    fs.ExpandFilePath = [](const std::string& file, void*) { return file; };
    fs.ReadWholeFile = [](std::vector<unsigned char>*, std::string* error, const std::string& file, void*) {
        if (error) *error += "'" + file + "' is not read through tinygltf\n";
        return false;
    };
    fs.WriteWholeFile = [](std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
        if (error) *error += "writing is not allowed while loading\n";
        return false;
    };
    return fs;
}

// A one-byte buffer, for tinygltf to parse in place of data it must not load itself.
constexpr const char* kPlaceholderUri = "data:application/octet-stream;base64,AA==";

using nlohmann::json;

// `object[key]` as an unsigned integer (check_gltf_integers made every one the loader reads an integer
// in [0, kGltfMaxInteger]), or 0 when absent.
uint64_t unsigned_member(const json& object, const char* key) {
    const auto it = object.find(key);
    return it != object.end() && it->is_number_unsigned() ? it->get<uint64_t>() : 0;
}

// The buffer `buffer` is an EXT_meshopt_compression fallback: no loader needs its bytes (its views are
// decoded from the compressed buffer).
bool is_meshopt_fallback(const json& buffer) {
    const auto ext = buffer.find("extensions");
    if (ext == buffer.end() || !ext->is_object()) return false;
    const auto meshopt = ext->find("EXT_meshopt_compression");
    return meshopt != ext->end() && meshopt->is_object() && meshopt->value("fallback", false) == true;
}

// Removes from `doc` what the loader does not read and tinygltf would still convert or load: the objects
// of materials, textures, samplers, images, animations, skins and cameras (each costs tinygltf 0.3 to 2 KB
// however small its JSON; it would decode images in data URIs, and point into buffer views it does not
// check for images in them), every `extras`, and every `extensions` but those of buffers, buffer views
// and primitives (tinygltf makes a 152-byte Value of each of their JSON values). Returns whether anything
// was removed. Recurses once per JSON level (check_json_shape bounded them).
bool drop_what_is_not_read(json* doc) {
    bool changed = false;
    for (const char* unread : {"materials", "textures", "samplers", "images", "animations", "skins", "cameras"})
        changed |= doc->erase(unread) > 0;
    std::function<void(json&, bool)> walk = [&](json& value, bool keeps_extensions) {
        if (value.is_array()) {
            for (json& element : value) walk(element, false);
            return;
        }
        if (!value.is_object()) return;
        changed |= value.erase("extras") > 0;
        if (!keeps_extensions) changed |= value.erase("extensions") > 0;
        for (auto member = value.begin(); member != value.end(); ++member) {
            const bool read = member.key() == "buffers" || member.key() == "bufferViews" || member.key() == "primitives";
            if (member->is_array() && read)
                for (json& element : *member) walk(element, true);
            else
                walk(*member, false);
        }
    };
    walk(*doc, false);
    return changed;
}

// What prepare_for_tinygltf did.
struct Prepared {
    bool changed = false;                                                // the document was changed
    std::vector<std::pair<size_t, std::vector<unsigned char>>> buffers;  // external buffers read, by index
    uint64_t external_bytes = 0, decoded_bytes = 0;                     // as declared, checked
};

// Changes the parsed document `doc` of `path` so that tinygltf 2.7 (Debian 12) reads no file, allocates
// for no size that was not checked, and accepts what valid files hold by design (docs/gltf.md):
// - external buffers: their declared sizes and those of the EXT_meshopt_compression views are checked
//   against kGltfMaxDataBytes before anything is read; each file is then found (gltf_files.h), sized,
//   read here and replaced by a one-byte data URI (the bytes are put into the model after parsing);
// - an EXT_meshopt_compression fallback buffer (no uri and no data, which tinygltf refuses) gets a
//   one-byte data URI too (its views are decoded from the compressed data instead, gltf_accessors.cpp);
// - what the loader does not read is dropped (drop_what_is_not_read);
// - `indices` are dropped from KHR_draco_mesh_compression primitives (their accessor has no buffer view,
//   which tinygltf refuses; the Draco stream holds the triangles).
// `side_files` receives the files read.
Prepared prepare_for_tinygltf(json* doc, const std::string& path, std::vector<std::string>* side_files) {
    Prepared prepared;
    struct External {
        size_t index;
        std::string uri;
        uint64_t bytes;
    };
    std::vector<External> external;
    uint64_t external_bytes = 0, decoded_bytes = 0;
    if (doc->contains("buffers") && (*doc)["buffers"].is_array()) {
        json& buffers = (*doc)["buffers"];
        for (size_t k = 0; k < buffers.size(); ++k) {
            json& buffer = buffers[k];
            if (!buffer.is_object()) continue;
            if (is_meshopt_fallback(buffer)) {
                buffer["uri"] = kPlaceholderUri;
                buffer["byteLength"] = 1;
                prepared.changed = true;
                continue;
            }
            const auto uri = buffer.find("uri");
            if (uri == buffer.end() || !uri->is_string() || uri->get_ref<const std::string&>().empty()) continue;
            const std::string& text = uri->get_ref<const std::string&>();
            const std::string what = "buffers[" + std::to_string(k) + "]";
            if (text.rfind("data:", 0) == 0) {
                if (!tinygltf::IsDataURI(text))
                    throw InputError(path, what + ": its data URI is not base64 data of type application/octet-stream or "
                                                  "application/gltf-buffer");
                continue;  // decoded by tinygltf, from the file's own bytes
            }
            if (!buffer.contains("byteLength")) throw InputError(path, what + ": 'byteLength' is missing");
            external.push_back({k, text, unsigned_member(buffer, "byteLength")});
            external_bytes += external.back().bytes;
        }
    }
    if (doc->contains("bufferViews") && (*doc)["bufferViews"].is_array())
        for (const json& view : (*doc)["bufferViews"]) {
            if (!view.is_object() || !view.contains("extensions") || !view["extensions"].is_object()) continue;
            const auto meshopt = view["extensions"].find("EXT_meshopt_compression");
            if (meshopt != view["extensions"].end() && meshopt->is_object())
                // Each term at most just above the limit, so that no sum of them wraps.
                decoded_bytes += std::min(unsigned_member(*meshopt, "count") * unsigned_member(*meshopt, "byteStride"),
                                          kGltfMaxDataBytes + 1);
        }
    if (external_bytes + decoded_bytes > kGltfMaxDataBytes)
        throw InputError(path, "its external buffers (" + std::to_string(external_bytes) +
                                   " bytes) and decoded EXT_meshopt_compression views (" + std::to_string(decoded_bytes) +
                                   " bytes) come to more than the " + std::to_string(kGltfMaxDataBytes) +
                                   " bytes (2 GiB) of glTF data seamless-bake reads (docs/errors.md, \"Memory\")");
    prepared.external_bytes = external_bytes;
    prepared.decoded_bytes = decoded_bytes;
    for (const External& e : external) {
        const std::string what = "buffers[" + std::to_string(e.index) + "]";
        const std::string file = resolve_buffer_uri(path, e.uri, what);
        prepared.buffers.emplace_back(e.index, read_buffer_file(path, file, e.bytes, what));
        side_files->push_back(file);
        json& buffer = (*doc)["buffers"][e.index];
        buffer["uri"] = kPlaceholderUri;
        buffer["byteLength"] = 1;
        prepared.changed = true;
    }
    if (drop_what_is_not_read(doc)) prepared.changed = true;
    if (doc->contains("meshes") && (*doc)["meshes"].is_array()) {
        for (json& mesh : (*doc)["meshes"]) {
            if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
            for (json& primitive : mesh["primitives"]) {
                if (!primitive.is_object() || !primitive.contains("extensions") || !primitive["extensions"].is_object() ||
                    !primitive["extensions"].contains("KHR_draco_mesh_compression") || !primitive.contains("indices"))
                    continue;
                primitive.erase("indices");
                prepared.changed = true;
            }
        }
    }
    return prepared;
}

uint32_t read_u32(const unsigned char* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;  // GLB is little-endian, as is every platform the baker runs on
}

void append_u32(std::vector<unsigned char>* out, uint32_t v) {
    const unsigned char* p = reinterpret_cast<const unsigned char*>(&v);
    out->insert(out->end(), p, p + 4);
}

// The GLB container of `bytes` (glTF 2.0, "Binary glTF Layout"): checks its 12-byte header (version 2, a
// length within the file) and its first chunk (JSON, within that length) and returns the GLB's length;
// `json_length` receives the JSON chunk's (it starts at byte 20). Throws InputError naming `path`.
size_t glb_json_chunk(const std::vector<unsigned char>& bytes, const std::string& path, size_t* json_length) {
    const std::string unreadable = "not a readable glTF binary (.glb) file: ";
    if (bytes.size() < 12)
        throw InputError(path, unreadable + "the file has " + std::to_string(bytes.size()) + " bytes, a GLB header 12");
    const uint32_t version = read_u32(&bytes[4]);
    if (version != 2)
        throw InputError(path, "its GLB header says version " + std::to_string(version) +
                                   "; seamless-bake reads glTF 2.0 binaries (GLB version 2)");
    const size_t total = read_u32(&bytes[8]);
    if (total > bytes.size())
        throw InputError(path, unreadable + "its header says " + std::to_string(total) + " bytes, the file has " +
                                   std::to_string(bytes.size()) + ": truncated?");
    if (total < 20) throw InputError(path, unreadable + "its header says " + std::to_string(total) + " bytes, too few for a JSON chunk");
    if (read_u32(&bytes[16]) != 0x4E4F534Au) throw InputError(path, unreadable + "its first chunk is not JSON");
    *json_length = read_u32(&bytes[12]);
    if (*json_length > total - 20)
        throw InputError(path, unreadable + "its JSON chunk of " + std::to_string(*json_length) + " bytes runs past the " +
                                   std::to_string(total) + " bytes of the GLB");
    // The BIN chunk, checked here whole: tinygltf 2.7 bounds its length without its 8-byte header and so
    // reads up to 8 bytes past the file (a fuzz finding, errors.md row G3b).
    const size_t bin_header = 20 + *json_length;
    if (bin_header < total) {
        if (total - bin_header < 8)
            throw InputError(path, unreadable + "after its JSON chunk " + std::to_string(total - bin_header) +
                                       " bytes are left, too few for a chunk's 8-byte header");
        const size_t bin_length = read_u32(&bytes[bin_header]);
        if (bin_length > total - bin_header - 8)
            throw InputError(path, unreadable + "its second chunk of " + std::to_string(bin_length) + " bytes runs past the " +
                                       std::to_string(total) + " bytes of the GLB");
    }
    return total;
}

// The GLB `bytes` (of `total` bytes, its JSON chunk of `json_length`) with the JSON chunk replaced by
// `json` and the rest kept.
std::vector<unsigned char> replace_glb_json(const std::vector<unsigned char>& bytes, size_t total, size_t json_length,
                                            std::string json) {
    while (json.size() % 4 != 0) json.push_back(' ');
    const size_t rest = 20 + json_length;
    std::vector<unsigned char> out(bytes.begin(), bytes.begin() + 8);
    append_u32(&out, static_cast<uint32_t>(20 + json.size() + (total - rest)));
    append_u32(&out, static_cast<uint32_t>(json.size()));
    append_u32(&out, 0x4E4F534Au);
    out.insert(out.end(), json.begin(), json.end());
    out.insert(out.end(), bytes.begin() + static_cast<std::ptrdiff_t>(rest), bytes.begin() + static_cast<std::ptrdiff_t>(total));
    return out;
}

// `side_files` receives the other files the model was read from, `load_size` the sizes that bound what
// loading it takes. Every check that bounds what the file can make the loader allocate or recurse into
// runs before the parser it protects (gltf_limits.h).
tinygltf::Model parse_gltf(const std::string& path, std::vector<std::string>* side_files, MeshLoadSize* load_size) {
    std::vector<unsigned char> bytes = read_mesh_file(path, kGltfMaxFileBytes);
    load_size->file_bytes = bytes.size();
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    const std::string unreadable = std::string("not a readable glTF ") + (binary ? "binary (.glb)" : "JSON") + " file: ";
    size_t glb_length = 0, json_length = bytes.size();
    if (binary) glb_length = glb_json_chunk(bytes, path, &json_length);
    const char* text = reinterpret_cast<const char*>(bytes.data()) + (binary ? 20 : 0);
    load_size->json_bytes = json_length;
    const JsonShape shape = check_json_shape(text, json_length, path);
    load_size->json_values = shape.values;
    load_size->json_members = shape.members;
    Prepared prepared;
    {
        json doc;
        try {
            doc = json::parse(text, text + json_length);
        } catch (const json::exception& e) {
            throw InputError(path, unreadable + e.what());
        }
        if (!doc.is_object()) throw InputError(path, unreadable + "its JSON is not an object");
        load_size->objects = check_gltf_object_count(doc, path);
        check_gltf_integers(doc, path);
        prepared = prepare_for_tinygltf(&doc, path, side_files);
        load_size->external_bytes = prepared.external_bytes;
        load_size->decoded_bytes = prepared.decoded_bytes;
        if (prepared.changed) {
            std::string adapted = doc.dump(-1, ' ', false, json::error_handler_t::replace);
            doc = json();
            bytes = binary ? replace_glb_json(bytes, glb_length, json_length, std::move(adapted))
                           : std::vector<unsigned char>(adapted.begin(), adapted.end());
        }
    }
    if (bytes.size() > kGltfMaxFileBytes) throw InputError(path, "its JSON, prepared for tinygltf, makes it larger than 2 GiB");

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(no_file_access());
    loader.SetImageLoader([](tinygltf::Image*, int, std::string*, std::string*, int, int, const unsigned char*, int,
                             void*) { return true; },  // images are not part of the geometry
                          nullptr);
    tinygltf::Model model;
    std::string warning, error;
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(),
                                                         static_cast<unsigned int>(bytes.size()), "")
                           : loader.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                                        static_cast<unsigned int>(bytes.size()), "");
    if (!ok) throw InputError(path, unreadable + (error.empty() ? std::string("parse error") : one_line(error)));
    for (auto& [index, data] : prepared.buffers)
        if (index < model.buffers.size()) model.buffers[index].data = std::move(data);
    // glTF 1.0 parses here too but means other things (its meshes, techniques and buffers differ).
    if (model.asset.version.rfind("2.", 0) != 0)
        throw InputError(path, "asset.version is '" + model.asset.version + "': seamless-bake reads glTF 2.0 (convert the file)");
    for (const std::string& name : model.extensionsRequired)
        if (!extension_supported(name))
            throw InputError(path, "the file requires the glTF extension " + name + ", which seamless-bake does not support");
    return model;
}

using Mat4 = std::array<double, 16>;  // column-major, as glTF stores it

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 r{};
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
            r[col * 4 + row] = s;
        }
    return r;
}

// The node's local transform: its matrix, or T * R * S.
Mat4 local_transform(const tinygltf::Node& node, int index, const std::string& path) {
    const std::string name = "node " + std::to_string(index);
    auto finite = [&](const std::vector<double>& values, size_t size, const char* what) {
        if (!values.empty() && values.size() != size)
            throw InputError(path, name + ": '" + what + "' needs " + std::to_string(size) + " numbers");
        for (double v : values)
            if (!std::isfinite(v)) throw InputError(path, name + ": '" + what + "' has a non-finite number");
    };
    finite(node.matrix, 16, "matrix");
    finite(node.translation, 3, "translation");
    finite(node.rotation, 4, "rotation");
    finite(node.scale, 3, "scale");
    if (!node.matrix.empty()) {
        Mat4 m;
        std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
        return m;
    }
    Mat4 t = identity(), r = identity(), s = identity();
    if (!node.translation.empty())
        for (int k = 0; k < 3; ++k) t[12 + k] = node.translation[k];
    if (!node.scale.empty())
        for (int k = 0; k < 3; ++k) s[k * 5] = node.scale[k];
    if (!node.rotation.empty()) {
        double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
        const double norm = std::sqrt(x * x + y * y + z * z + w * w);
        if (norm > 0) x /= norm, y /= norm, z /= norm, w /= norm;
        else w = 1;
        r = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),     0,
             2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),     0,
             2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y), 0,
             0,                       0,                       0,                       1};
    }
    return multiply(t, multiply(r, s));
}

struct Placement {
    int node;
    Mat4 world;
};

// The nodes of the default scene that carry a mesh, depth first in file order, with their world transforms.
std::vector<Placement> placements(const tinygltf::Model& model, const std::string& path) {
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (static_cast<size_t>(scene) >= model.scenes.size())
            throw InputError(path, "the default scene " + std::to_string(scene) + " does not exist");
        roots = model.scenes[static_cast<size_t>(scene)].nodes;
    } else {
        std::vector<bool> is_child(model.nodes.size(), false);
        for (const tinygltf::Node& node : model.nodes)
            for (int child : node.children)
                if (child >= 0 && static_cast<size_t>(child) < model.nodes.size()) is_child[static_cast<size_t>(child)] = true;
        for (size_t k = 0; k < model.nodes.size(); ++k)
            if (!is_child[k]) roots.push_back(static_cast<int>(k));
    }
    struct Visit {
        int node;
        Mat4 parent;
        size_t depth;
    };
    std::vector<Visit> stack;
    for (auto root = roots.rbegin(); root != roots.rend(); ++root) stack.push_back({*root, identity(), 0});
    std::vector<Placement> out;
    size_t visits = 0;
    while (!stack.empty()) {
        const Visit visit = stack.back();
        stack.pop_back();
        if (visit.node < 0 || static_cast<size_t>(visit.node) >= model.nodes.size())
            throw InputError(path, "node " + std::to_string(visit.node) + " does not exist (the file has " +
                                       std::to_string(model.nodes.size()) + ")");
        if (visit.depth > model.nodes.size()) throw InputError(path, "the node hierarchy has a cycle");
        if (++visits > kMaxPlacements)
            throw InputError(path, "the scene places more than " + std::to_string(kMaxPlacements) + " nodes");
        const tinygltf::Node& node = model.nodes[static_cast<size_t>(visit.node)];
        const Mat4 world = multiply(visit.parent, local_transform(node, visit.node, path));
        if (node.mesh >= 0) out.push_back({visit.node, world});
        for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
            stack.push_back({*child, world, visit.depth + 1});
    }
    return out;
}

// Triangles from a TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN index sequence (glTF 2.0, 3.7.2.1).
std::vector<uint32_t> triangles_of(int mode, const std::vector<uint32_t>& v) {
    std::vector<uint32_t> out;
    const size_t n = v.size();
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < n; ++i) out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (size_t i = 0; i + 2 < n; ++i) out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
    } else {
        out.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n - n % 3));
    }
    return out;
}

struct PositionKey {
    double x, y, z;
    bool operator==(const PositionKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        uint64_t bits[3];
        std::memcpy(&bits[0], &k.x, 8);
        std::memcpy(&bits[1], &k.y, 8);
        std::memcpy(&bits[2], &k.z, 8);
        return std::hash<uint64_t>()(bits[0] ^ (bits[1] * 0x9E3779B97F4A7C15ull) ^ (bits[2] * 0xC2B2AE3D27D4EB4Full));
    }
};

// Appends one placed primitive to `mesh`: vertices referenced by its triangles, each position welded
// into its first equal, transformed by `world`; triangles renumbered, collapsed ones dropped.
void append_primitive(Mesh* mesh, const PrimitiveGeometry& g, const Mat4& world, const std::string& what,
                      const std::string& path) {
    const size_t count = g.positions.size() / 3;
    std::vector<bool> used(count, false);
    for (uint32_t index : g.triangles) used[index] = true;
    const size_t base = mesh->vertex_count();
    std::vector<uint32_t> remap(count, 0);
    std::unordered_map<PositionKey, uint32_t, PositionHash> first;
    for (size_t k = 0; k < count; ++k) {
        if (!used[k]) {
            ++mesh->unused_vertices;
            continue;
        }
        const double x = g.positions[3 * k], y = g.positions[3 * k + 1], z = g.positions[3 * k + 2];
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
            throw InputError(path, what + ": position " + std::to_string(k) + " is not finite");
        // + 0.0 makes -0 and +0 one key; they are the same point.
        const auto [it, inserted] = first.emplace(PositionKey{x + 0.0, y + 0.0, z + 0.0},
                                                   static_cast<uint32_t>(mesh->vertex_count() - base));
        remap[k] = it->second;
        if (!inserted) {
            ++mesh->welded_vertices;
            continue;
        }
        if (mesh->vertex_count() >= SEAM_MAX_VERTICES)
            throw InputError(path, "more than " + std::to_string(SEAM_MAX_VERTICES) + " vertices after welding; at most " +
                                       std::to_string(SEAM_MAX_VERTICES) + " are supported");
        for (int row = 0; row < 3; ++row) {
            const double v = world[row] * x + world[4 + row] * y + world[8 + row] * z + world[12 + row];
            if (!std::isfinite(v) || std::fabs(v) > kLargestCoordinate)
                throw InputError(path, what + ": the node transform makes position " + std::to_string(k) + " non-finite or " +
                                           kLargestCoordinateText);
            mesh->positions.push_back(v);
        }
    }
    for (size_t t = 0; t + 2 < g.triangles.size(); t += 3) {
        const uint32_t a = remap[g.triangles[t]], b = remap[g.triangles[t + 1]], c = remap[g.triangles[t + 2]];
        if (a == b || b == c || a == c) continue;  // no area: welded into a line or a point
        if (mesh->triangle_count() >= SEAM_MAX_TRIANGLES)
            throw InputError(path, "more than " + std::to_string(SEAM_MAX_TRIANGLES) + " triangles");
        mesh->indices.insert(mesh->indices.end(), {static_cast<uint32_t>(base + a), static_cast<uint32_t>(base + b),
                                                   static_cast<uint32_t>(base + c)});
    }
}

// The geometry of one primitive, from its Draco stream or its accessors, indices checked.
PrimitiveGeometry primitive_geometry(const tinygltf::Primitive& primitive, int mode, AccessorReader& reader,
                                     const std::string& what, const std::string& path) {
    const auto draco = primitive.extensions.find("KHR_draco_mesh_compression");
    if (draco != primitive.extensions.end()) return decode_draco_primitive(draco->second, reader, path, what);
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) throw InputError(path, what + ": no POSITION attribute");
    PrimitiveGeometry g;
    g.positions = reader.read_floats(position->second, 3, what + " POSITION", SEAM_MAX_VERTICES);
    const size_t count = g.positions.size() / 3;
    std::vector<uint32_t> sequence;
    if (primitive.indices >= 0) {
        sequence = reader.read_indices(primitive.indices, what + " indices");
        for (size_t k = 0; k < sequence.size(); ++k)
            if (sequence[k] >= count)
                throw InputError(path, what + ": index " + std::to_string(k) + " is " + std::to_string(sequence[k]) +
                                           ", outside its " + std::to_string(count) + " vertices");
    } else {
        sequence.resize(count);
        for (size_t k = 0; k < count; ++k) sequence[k] = static_cast<uint32_t>(k);
    }
    // glTF 2.0 (3.7.2.1): a TRIANGLES primitive's count is a multiple of 3; a remainder would be dropped unseen.
    if (mode == TINYGLTF_MODE_TRIANGLES && sequence.size() % 3 != 0)
        throw InputError(path, what + ": TRIANGLES with " + std::to_string(sequence.size()) + (primitive.indices >= 0 ? " indices" : " vertices") +
                                   ", not a multiple of 3");
    g.triangles = triangles_of(mode, sequence);
    return g;
}

Mesh load_checked(const std::string& path) {
    std::vector<std::string> side_files;
    MeshLoadSize load_size;
    const tinygltf::Model model = parse_gltf(path, &side_files, &load_size);
    AccessorReader reader(model, path);
    Mesh mesh;
    mesh.side_files = std::move(side_files);
    mesh.load_size = load_size;
    size_t triangle_primitives = 0, other_primitives = 0;
    for (const Placement& placement : placements(model, path)) {
        const int mesh_index = model.nodes[static_cast<size_t>(placement.node)].mesh;
        if (static_cast<size_t>(mesh_index) >= model.meshes.size())
            throw InputError(path, "node " + std::to_string(placement.node) + " places mesh " + std::to_string(mesh_index) +
                                       ", which does not exist");
        const tinygltf::Mesh& gltf_mesh = model.meshes[static_cast<size_t>(mesh_index)];
        for (size_t p = 0; p < gltf_mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = gltf_mesh.primitives[p];
            const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
            if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
                ++other_primitives;
                continue;
            }
            ++triangle_primitives;
            const std::string what = "mesh " + std::to_string(mesh_index) +
                                     (gltf_mesh.name.empty() ? "" : " ('" + gltf_mesh.name + "')") + " primitive " +
                                     std::to_string(p);
            const PrimitiveGeometry geometry = primitive_geometry(primitive, mode, reader, what, path);
            mesh.load_size.positions_read += geometry.positions.size() / 3;
            mesh.load_size.indices_read += geometry.triangles.size();
            append_primitive(&mesh, geometry, placement.world, what, path);
        }
    }
    if (triangle_primitives == 0)
        throw InputError(path, other_primitives > 0 ? "no triangle primitive: the default scene has points and lines only"
                                                    : "the default scene places no mesh");
    if (mesh.triangle_count() == 0) throw InputError(path, "no triangles: every triangle primitive is empty or degenerate");
    mesh.load_size.vertices = mesh.vertex_count();
    return mesh;
}

}  // namespace

tinygltf::Model load_gltf_model(const std::string& path) {
    std::vector<std::string> side_files;
    MeshLoadSize load_size;
    return parse_gltf(path, &side_files, &load_size);
}

Mesh load_gltf_mesh(const std::string& path) {
    try {
        Mesh mesh = load_checked(path);
#ifdef __GLIBC__
        // The loader's many small blocks (JSON values, tinygltf's structs) go back to the system, so that
        // the bake's peak is the larger of the loader's and the rest's, not their sum (memory_budget.h).
        malloc_trim(0);
#endif
        return mesh;
    } catch (const InputError&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;  // the machine's limit, not the file's: the CLI's exit code 5
    } catch (const std::exception& e) {  // a library's own exception on malformed data
        throw InputError(path, std::string("not a readable glTF file: ") + e.what());
    }
}

}  // namespace seamless::bake
