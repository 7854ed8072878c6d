// gltf_json_checks.h: the checks of a glTF's JSON made before tinygltf parses it (limits: gltf_limits.h).
// Its shape from the text alone, before any parser runs; then, on the document nlohmann-json parsed,
// every integer the loader reads, which tinygltf would silently truncate to an int or drop when negative.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace seamless::bake {

// Throws InputError naming `path` when the JSON text `text` (`size` bytes) is larger than
// kGltfMaxJsonBytes, nests arrays and objects deeper than kGltfMaxJsonDepth or holds more than
// kGltfMaxJsonValues values. One pass over the bytes, no recursion, no allocation; the text need not be
// valid JSON (the parser then says what is wrong with it).
// Returns what it counted: the values (1 + containers + commas: at least the values there are) and the
// object members (colons outside strings), for the memory prediction (memory_budget.h).
struct JsonShape {
    size_t values = 0, members = 0;
};
JsonShape check_json_shape(const char* text, size_t size, const std::string& path);

// Throws InputError naming `path` when `doc` has more than kGltfMaxObjects scenes, nodes, meshes,
// primitives, accessors, buffer views and buffers together.
// Returns their number.
size_t check_gltf_object_count(const nlohmann::json& doc, const std::string& path);

// Throws InputError naming `path` and the member (`accessors[3].sparse.count is 1099511627776`) when an
// integer of the objects the loader reads (scenes, nodes, meshes and primitives with their Draco
// extension, accessors with their sparse parts, buffer views with their meshopt extension, buffers) is
// not a whole number from 0 to kGltfMaxInteger. Members that are absent are left to the loader.
void check_gltf_integers(const nlohmann::json& doc, const std::string& path);

}  // namespace seamless::bake
