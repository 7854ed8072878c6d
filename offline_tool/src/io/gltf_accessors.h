// gltf_accessors.h: reads glTF accessors of a parsed tinygltf model with every index, length and stride
// checked (tinygltf leaves most of that to its caller), and decodes EXT_meshopt_compression buffer views
// through meshoptimizer on first use. Part of the glTF loader (gltf_mesh.cpp); bad data throws InputError
// naming the file and the object.
#pragma once

#include "io/tinygltf.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace seamless::bake {

// At most this many elements per accessor and bytes per decoded view: bounds the memory a file can ask
// for before its data is checked (a .seam file holds at most 2^24 vertices and 2^25 triangles).
constexpr size_t kMaxAccessorElements = size_t{3} << 25;
constexpr size_t kMaxDecodedViewBytes = size_t{1} << 31;

class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, const std::string& path) : model_(model), path_(path) {}

    struct Bytes {
        const uint8_t* data;
        size_t size;
    };
    // The bytes of buffer view `view`: a checked range of its buffer, or its EXT_meshopt_compression data
    // decoded. `what` names the user of the view in messages.
    Bytes view_bytes(int view, const std::string& what);

    // The elements of accessor `accessor` as doubles, `components` per element (3 for POSITION); integer
    // components are converted as the glTF spec says (normalised or not, KHR_mesh_quantization), sparse
    // substitutions applied, an accessor without a buffer view reads as zeros. More than `max_elements`
    // elements is an error, found before any memory is taken for them.
    std::vector<double> read_floats(int accessor, int components, const std::string& what,
                                    size_t max_elements = kMaxAccessorElements);

    // A SCALAR accessor of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (primitive indices).
    std::vector<uint32_t> read_indices(int accessor, const std::string& what);

    // The accessor itself, its index checked.
    const tinygltf::Accessor& accessor(int accessor, const std::string& what) const;

private:
    template <typename T>
    std::vector<T> read(int accessor, int components, bool indices, size_t max_elements, const std::string& what);
    std::vector<uint8_t> decode_meshopt(int view, const tinygltf::Value& extension, const std::string& what);

    const tinygltf::Model& model_;
    std::string path_;
    std::map<int, std::vector<uint8_t>> decoded_;  // EXT_meshopt_compression views, by index
};

}  // namespace seamless::bake
