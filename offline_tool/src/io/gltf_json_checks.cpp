// gltf_json_checks.cpp: see gltf_json_checks.h.
#include "io/gltf_json_checks.h"

#include "io/gltf_limits.h"
#include "io/input_error.h"

#include <functional>

namespace seamless::bake {

JsonShape check_json_shape(const char* text, size_t size, const std::string& path) {
    if (size > kGltfMaxJsonBytes)
        throw InputError(path, "its glTF JSON is " + std::to_string(size) + " bytes, above the " +
                                   std::to_string(kGltfMaxJsonBytes >> 20) +
                                   " MiB seamless-bake reads (keep binary data in a .bin file or a .glb's BIN chunk, "
                                   "not in data URIs)");
    size_t depth = 0, values = 1, members = 0;
    bool in_string = false, escaped = false;
    for (size_t k = 0; k < size; ++k) {
        const char c = text[k];
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
            continue;
        }
        switch (c) {
            case '"': in_string = true; break;
            case '[':
            case '{':
                if (++depth > kGltfMaxJsonDepth)
                    throw InputError(path, "its glTF JSON nests arrays and objects more than " +
                                               std::to_string(kGltfMaxJsonDepth) + " levels deep (at byte " +
                                               std::to_string(k) + "); glTF's own objects need 8, and seamless-bake "
                                               "reads at most " + std::to_string(kGltfMaxJsonDepth));
                ++values;
                break;
            case ']':
            case '}':
                if (depth > 0) --depth;
                break;
            case ',': ++values; break;
            case ':': ++members; break;
            default: break;
        }
        if (values > kGltfMaxJsonValues)
            throw InputError(path, "its glTF JSON holds more than " + std::to_string(kGltfMaxJsonValues) +
                                       " values (numbers, strings, arrays, objects), the most seamless-bake reads "
                                       "(docs/errors.md, \"Memory\")");
    }
    return {values, members};
}

namespace {

using nlohmann::json;

// `where.key`, or `key` at the top.
std::string join(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

// Walks the members the loader reads; `where` names the current object as a JavaScript path does.
class IntegerCheck {
public:
    explicit IntegerCheck(const std::string& path) : path_(path) {}

    // `object[key]`, when present, must be an integer from 0 to kGltfMaxInteger.
    void member(const json& object, const char* key, const std::string& where) const {
        if (!object.is_object()) return;
        const auto it = object.find(key);
        if (it != object.end()) value(*it, join(where, key));
    }
    // Every element of the array `object[key]`, when present.
    void elements(const json& object, const char* key, const std::string& where) const {
        each(object, key, where, [&](const json& element, const std::string& at) { value(element, at); });
    }
    // Every member of the object `object[key]` (attribute maps), when present.
    void members(const json& object, const char* key, const std::string& where) const {
        if (!object.is_object()) return;
        const auto it = object.find(key);
        if (it == object.end() || !it->is_object()) return;
        for (auto m = it->begin(); m != it->end(); ++m) value(*m, join(where, key) + "." + m.key());
    }
    // Calls `visit` with every element of the array `object[key]` and its name.
    void each(const json& object, const char* key, const std::string& where,
              const std::function<void(const json&, const std::string&)>& visit) const {
        if (!object.is_object()) return;
        const auto it = object.find(key);
        if (it == object.end() || !it->is_array()) return;
        for (size_t k = 0; k < it->size(); ++k) visit((*it)[k], join(where, key) + "[" + std::to_string(k) + "]");
    }
    // `object[key]` when it is an object, else null.
    static const json* child(const json& object, const char* key) {
        if (!object.is_object()) return nullptr;
        const auto it = object.find(key);
        return it != object.end() && it->is_object() ? &*it : nullptr;
    }
    // The extension `name` of `object`, when it has one that is an object.
    static const json* extension(const json& object, const char* name) {
        const json* extensions = child(object, "extensions");
        return extensions ? child(*extensions, name) : nullptr;
    }

private:
    void value(const json& v, const std::string& where) const {
        if (v.is_number_unsigned() && v.get<uint64_t>() <= kGltfMaxInteger) return;
        std::string text = v.dump(-1, ' ', false, json::error_handler_t::replace);
        if (text.size() > 40) text = text.substr(0, 37) + "...";
        throw InputError(path_, where + " is " + text + "; it must be an integer from 0 to " + std::to_string(kGltfMaxInteger));
    }
    const std::string& path_;
};

}  // namespace

size_t check_gltf_object_count(const json& doc, const std::string& path) {
    auto count = [](const json& object, const char* key) -> size_t {
        const auto it = object.find(key);
        return it != object.end() && it->is_array() ? it->size() : 0;
    };
    size_t objects = 0;
    for (const char* key : {"scenes", "nodes", "meshes", "accessors", "bufferViews", "buffers"}) objects += count(doc, key);
    const auto meshes = doc.find("meshes");
    if (meshes != doc.end() && meshes->is_array())
        for (const json& mesh : *meshes)
            if (mesh.is_object()) objects += count(mesh, "primitives");
    if (objects > kGltfMaxObjects)
        throw InputError(path, "its glTF JSON has " + std::to_string(objects) +
                                   " scenes, nodes, meshes, primitives, accessors, buffer views and buffers, more than the " +
                                   std::to_string(kGltfMaxObjects) + " seamless-bake reads (docs/errors.md, \"Memory\")");
    return objects;
}

void check_gltf_integers(const json& doc, const std::string& path) {
    const IntegerCheck check(path);
    check.member(doc, "scene", "");
    check.each(doc, "scenes", "", [&](const json& scene, const std::string& at) { check.elements(scene, "nodes", at); });
    check.each(doc, "nodes", "", [&](const json& node, const std::string& at) {
        check.member(node, "mesh", at);
        check.elements(node, "children", at);
    });
    check.each(doc, "meshes", "", [&](const json& mesh, const std::string& at) {
        check.each(mesh, "primitives", at, [&](const json& primitive, const std::string& p) {
            check.member(primitive, "indices", p);
            check.member(primitive, "mode", p);
            check.members(primitive, "attributes", p);
            if (const json* draco = IntegerCheck::extension(primitive, "KHR_draco_mesh_compression")) {
                const std::string d = p + ".extensions.KHR_draco_mesh_compression";
                check.member(*draco, "bufferView", d);
                check.members(*draco, "attributes", d);
            }
        });
    });
    check.each(doc, "accessors", "", [&](const json& accessor, const std::string& at) {
        for (const char* key : {"bufferView", "byteOffset", "componentType", "count"}) check.member(accessor, key, at);
        if (const json* sparse = IntegerCheck::child(accessor, "sparse")) {
            const std::string s = at + ".sparse";
            check.member(*sparse, "count", s);
            if (const json* indices = IntegerCheck::child(*sparse, "indices"))
                for (const char* key : {"bufferView", "byteOffset", "componentType"}) check.member(*indices, key, s + ".indices");
            if (const json* values = IntegerCheck::child(*sparse, "values"))
                for (const char* key : {"bufferView", "byteOffset"}) check.member(*values, key, s + ".values");
        }
    });
    check.each(doc, "bufferViews", "", [&](const json& view, const std::string& at) {
        for (const char* key : {"buffer", "byteOffset", "byteLength", "byteStride"}) check.member(view, key, at);
        if (const json* meshopt = IntegerCheck::extension(view, "EXT_meshopt_compression"))
            for (const char* key : {"buffer", "byteOffset", "byteLength", "byteStride", "count"})
                check.member(*meshopt, key, at + ".extensions.EXT_meshopt_compression");
    });
    check.each(doc, "buffers", "", [&](const json& buffer, const std::string& at) { check.member(buffer, "byteLength", at); });
}

}  // namespace seamless::bake
