// gltf_mesh.cpp: glTF input (gltf_mesh.h). tinygltf parses the file and loads its buffers; this file
// checks what tinygltf leaves unchecked, walks the default scene, and welds each placed primitive.
#include "io/gltf_mesh.h"

#include "io/gltf_accessors.h"
#include "io/gltf_draco.h"
#include "io/input_error.h"
#include "seamless/seam_format.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unordered_map>

namespace seamless::bake {

namespace {

constexpr size_t kMaxFileBytes = size_t{1} << 31;   // tinygltf takes lengths as unsigned int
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

// Reads `file` whole, or returns false with `error` set.
bool read_whole_file(const std::string& file, std::vector<unsigned char>* out, std::string* error) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        *error = "cannot open '" + file + "'";
        return false;
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0 || static_cast<uint64_t>(size) > kMaxFileBytes) {
        *error = "'" + file + "' is not a regular file of at most 2 GiB";
        return false;
    }
    in.seekg(0);
    out->resize(static_cast<size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), size)) {
        *error = "cannot read '" + file + "'";
        return false;
    }
    return true;
}

// tinygltf's file access: no path expansion, no writing, the same size cap as the main file; each file
// read is added to `read`.
tinygltf::FsCallbacks file_callbacks(std::vector<std::string>* read) {
    tinygltf::FsCallbacks fs{};
    fs.user_data = read;
    fs.FileExists = [](const std::string& file, void*) { return std::filesystem::is_regular_file(file); };
    fs.ExpandFilePath = [](const std::string& file, void*) { return file; };
    fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* error, const std::string& file, void* read) {
        static_cast<std::vector<std::string>*>(read)->push_back(file);
        std::string message;
        const bool ok = read_whole_file(file, out, &message);
        if (!ok && error) *error += message + "\n";
        return ok;
    };
    fs.WriteWholeFile = [](std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
        if (error) *error += "writing is not allowed while loading\n";
        return false;
    };
    return fs;
}

// tinygltf 2.7 (Debian 12) refuses two things valid files hold: an EXT_meshopt_compression fallback
// buffer (no uri and no data, by design) and a KHR_draco_mesh_compression primitive's index accessor
// (no buffer view, by design). This gives each such buffer a one-byte data URI (its views are decoded
// from the compressed data instead, gltf_accessors.cpp) and drops `indices` from Draco primitives (the
// Draco stream holds the triangles). Returns false when the text needs no change or is not JSON
// (tinygltf then says what is wrong with it).
bool adapt_for_tinygltf(std::string* text) {
    nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return false;
    bool changed = false;
    if (doc.contains("buffers") && doc["buffers"].is_array()) {
        for (nlohmann::json& buffer : doc["buffers"]) {
            if (!buffer.is_object() || buffer.contains("uri")) continue;
            const nlohmann::json* ext = buffer.contains("extensions") ? &buffer["extensions"] : nullptr;
            if (!ext || !ext->is_object() || !ext->contains("EXT_meshopt_compression")) continue;
            const nlohmann::json& meshopt = (*ext)["EXT_meshopt_compression"];
            if (!meshopt.is_object() || !meshopt.contains("fallback") || meshopt["fallback"] != true) continue;
            buffer["uri"] = "data:application/octet-stream;base64,AA==";
            buffer["byteLength"] = 1;
            changed = true;
        }
    }
    if (doc.contains("meshes") && doc["meshes"].is_array()) {
        for (nlohmann::json& mesh : doc["meshes"]) {
            if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
            for (nlohmann::json& primitive : mesh["primitives"]) {
                if (!primitive.is_object() || !primitive.contains("extensions") || !primitive["extensions"].is_object() ||
                    !primitive["extensions"].contains("KHR_draco_mesh_compression") || !primitive.contains("indices"))
                    continue;
                primitive.erase("indices");
                changed = true;
            }
        }
    }
    if (changed) *text = doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return changed;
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

// The GLB with its JSON chunk passed through adapt_for_tinygltf; false when it needs no change or its
// container is malformed (tinygltf then says how).
bool adapt_glb(std::vector<unsigned char>* bytes) {
    const std::vector<unsigned char>& in = *bytes;
    if (in.size() < 20) return false;
    const size_t total = read_u32(&in[8]), json_length = read_u32(&in[12]);
    if (total > in.size() || total < 20 || json_length > total - 20 || read_u32(&in[16]) != 0x4E4F534Au) return false;
    std::string json(reinterpret_cast<const char*>(&in[20]), json_length);
    if (!adapt_for_tinygltf(&json)) return false;
    while (json.size() % 4 != 0) json.push_back(' ');
    const size_t rest = 20 + json_length;
    std::vector<unsigned char> out(in.begin(), in.begin() + 8);
    append_u32(&out, static_cast<uint32_t>(20 + json.size() + (total - rest)));
    append_u32(&out, static_cast<uint32_t>(json.size()));
    append_u32(&out, 0x4E4F534Au);
    out.insert(out.end(), json.begin(), json.end());
    out.insert(out.end(), in.begin() + static_cast<std::ptrdiff_t>(rest), in.begin() + static_cast<std::ptrdiff_t>(total));
    *bytes = std::move(out);
    return true;
}

// `side_files` receives the other files the model was read from.
tinygltf::Model parse_gltf(const std::string& path, std::vector<std::string>* side_files) {
    std::vector<unsigned char> bytes;
    std::string error;
    if (!read_whole_file(path, &bytes, &error)) throw InputError(path, "cannot read the mesh file (" + error + ")");
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (binary) {
        adapt_glb(&bytes);
    } else {
        std::string text(bytes.begin(), bytes.end());
        if (adapt_for_tinygltf(&text)) bytes.assign(text.begin(), text.end());
    }
    if (bytes.size() > kMaxFileBytes) throw InputError(path, "larger than 2 GiB");

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(file_callbacks(side_files));
    loader.SetImageLoader([](tinygltf::Image*, int, std::string*, std::string*, int, int, const unsigned char*, int,
                             void*) { return true; },  // images are not part of the geometry
                          nullptr);
    std::string base_dir = std::filesystem::path(path).parent_path().string();
    if (base_dir.empty()) base_dir = ".";
    tinygltf::Model model;
    std::string warning;
    error.clear();
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(),
                                                         static_cast<unsigned int>(bytes.size()), base_dir)
                           : loader.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                                        static_cast<unsigned int>(bytes.size()), base_dir);
    if (!ok) {
        // A file it refers to (a buffer) that cannot be read is not the glTF's own syntax.
        if (error.find("File not found") != std::string::npos || error.find("Failed to load external") != std::string::npos)
            throw InputError(path, "a file the glTF refers to cannot be read: " + one_line(error));
        throw InputError(path, std::string("not a readable glTF ") + (binary ? "binary (.glb)" : "JSON") +
                                   " file: " + (error.empty() ? std::string("parse error") : one_line(error)));
    }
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
    const tinygltf::Model model = parse_gltf(path, &side_files);
    AccessorReader reader(model, path);
    Mesh mesh;
    mesh.side_files = std::move(side_files);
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
            append_primitive(&mesh, primitive_geometry(primitive, mode, reader, what, path), placement.world, what, path);
        }
    }
    if (triangle_primitives == 0)
        throw InputError(path, other_primitives > 0 ? "no triangle primitive: the default scene has points and lines only"
                                                    : "the default scene places no mesh");
    if (mesh.triangle_count() == 0) throw InputError(path, "no triangles: every triangle primitive is empty or degenerate");
    return mesh;
}

}  // namespace

Mesh load_gltf_mesh(const std::string& path) {
    try {
        return load_checked(path);
    } catch (const InputError&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw InputError(path, "not enough memory to load the glTF file");
    } catch (const std::exception& e) {  // a library's own exception on malformed data
        throw InputError(path, std::string("not a readable glTF file: ") + e.what());
    }
}

}  // namespace seamless::bake
