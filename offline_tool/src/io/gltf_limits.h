// gltf_limits.h: the limits of the glTF loader (gltf_mesh.cpp), in one place. Each bounds what a file can
// make the loader allocate, or how deep it can make a recursive parser go, before anything is allocated
// or parsed; docs/errors.md ("glTF input" and "Memory") states the same numbers.
#pragma once

#include <cstddef>
#include <cstdint>

namespace seamless::bake {

// The .gltf or .glb file, read whole: tinygltf takes lengths as unsigned int.
constexpr uint64_t kGltfMaxFileBytes = uint64_t{1} << 31;

// JSON nesting (arrays and objects inside each other) of the .gltf text or the GLB's JSON chunk, checked
// by a flat scan before any parser runs: nlohmann-json's dump and copies and tinygltf's conversion of
// `extras` and `extensions` recurse once per level, and 20,000 levels overflowed the stack. glTF 2.0's
// own objects nest 8 levels (the root, meshes, a mesh, primitives, a primitive, its extensions, the Draco
// extension, its attributes); 64 leaves room for the extras exporters write and is far from the stack's
// end.
constexpr size_t kGltfMaxJsonDepth = 64;

// JSON values (numbers, strings, arrays, objects; counted from the text as 1 + containers + commas),
// which the JSON parser holds at up to 80 bytes each besides their strings (measured, docs/errors.md
// "Memory"). 2^22 is 4.2 million: a scene of 200,000 nodes, each with a name and a matrix, has 3.8 million.
constexpr size_t kGltfMaxJsonValues = size_t{1} << 22;

// The objects tinygltf makes a struct of, whatever their JSON (an empty {} too): scenes, nodes, meshes,
// primitives, accessors, buffer views and buffers, together. Each costs it 0.3 to 0.6 KB (a node: 456
// bytes and its members), so 2^20 of them take at most about 600 MiB. (The others, such as materials at
// 2.1 KB each, are not given to tinygltf: gltf_mesh.cpp.)
constexpr size_t kGltfMaxObjects = size_t{1} << 20;

// The JSON text itself (a .gltf, or a GLB's JSON chunk), data URIs included: the loader holds it about
// three times while it parses (the text, the parsed document, tinygltf's copy). Larger binary data
// belongs in a .bin or a GLB's BIN chunk, as the glTF spec advises.
constexpr uint64_t kGltfMaxJsonBytes = uint64_t{512} << 20;

// Every integer of the glTF objects the loader reads (an index of another object, a count, an offset, a
// length, a stride, a mode or a component type) must be a whole number from 0 to this. tinygltf keeps
// them in an int (2^32 read as 0, 2^40 as 0, a negative index as "none"); and as no file or buffer the
// loader reads is larger than 2 GiB, no larger count, offset or length can be right.
constexpr uint64_t kGltfMaxInteger = 2147483647;

// The glTF's data beyond the file itself: its external buffer files and its decoded
// EXT_meshopt_compression views, together, from their declared sizes before any is read or decoded. The
// same 2 GiB as the largest GLB: a file cannot make the loader hold more by keeping its data outside or
// compressed.
constexpr uint64_t kGltfMaxDataBytes = uint64_t{1} << 31;

// At most this many elements per accessor (a .seam file holds at most 2^24 vertices and 2^25 triangles,
// which 3 * 2^25 unwelded, unindexed positions make): bounds what an accessor's reads allocate.
constexpr size_t kMaxAccessorElements = size_t{3} << 25;

}  // namespace seamless::bake
