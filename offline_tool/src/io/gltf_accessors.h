// gltf_accessors.h: reads glTF accessors of a parsed tinygltf model with every index, length and stride
// checked (tinygltf leaves most of that to its caller), and decodes EXT_meshopt_compression buffer views
// through meshoptimizer on first use. Part of the glTF loader (gltf_mesh.cpp); bad data throws InputError
// naming the file and the object.
#pragma once

#include "io/gltf_limits.h"
#include "io/tinygltf.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace seamless::bake {

// The fewest bytes an EXT_meshopt_compression stream of `count` elements of `stride` bytes in `mode`
// ("ATTRIBUTES", "TRIANGLES", "INDICES") can have, from meshoptimizer 0.18's decoders (vertex codec
// version 0, the one EXT_meshopt_compression uses): a shorter stream does not decode, so its output is
// not allocated to find that out. TRIANGLES: a header byte, a code byte per triangle, 16 bytes of codes;
// INDICES: a header byte, a byte per index, 4 bytes; ATTRIBUTES: a header byte, a tail of max(32, stride)
// bytes, and per block of vertices (256, fewer for strides above 32), per byte of the stride, a 2-bit
// group header for every 16 vertices, rounded up to whole bytes (a group of zero deltas takes no more).
// `stride` must be 1 to 256.
size_t meshopt_min_stream_bytes(const std::string& mode, size_t count, size_t stride);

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
