// gltf_buffer.h: the binary side of the glTF export (gltf_writer.h): buffer 0 of a tinygltf model filled
// view by view, plain or compressed with EXT_meshopt_compression (meshoptimizer's encoders), and the
// serialised file put together (tinygltf writes the JSON; the buffers, the views' extensions and the GLB
// container are set here, since tinygltf 2.7 writes neither buffer nor buffer view extensions).
#pragma once

#include "io/tinygltf.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

constexpr int kGltfArrayBuffer = 34962, kGltfElementArrayBuffer = 34963;

enum class MeshoptMode { Attributes, Triangles };
enum class MeshoptFilter { None, Exponential };

class BufferBuilder {
public:
    explicit BufferBuilder(tinygltf::Model* model) : model_(model) { model_->buffers.resize(1); }

    // A view of buffer 0 holding `size` bytes of `data`, 4-byte aligned; `target` 0 for none.
    int view(const void* data, size_t size, int target);

    // A view whose data is `count` elements of `stride` bytes, stored in buffer 0 as an
    // EXT_meshopt_compression stream of `mode` (Triangles: 2- or 4-byte indices, `count` a multiple of 3;
    // Attributes: `stride` a multiple of 4 up to 256, given byteStride). The view itself lies in buffer 1,
    // the fallback that holds no data (written by finish_json). With MeshoptFilter::Exponential, `data` is
    // floats and is stored with `exponential_bits` bits of mantissa (meshopt_encodeFilterExp, one exponent
    // per element); what a decoder returns is `*decoded` when given.
    int meshopt_view(const void* data, size_t count, size_t stride, MeshoptMode mode, int target,
                     MeshoptFilter filter = MeshoptFilter::None, int exponential_bits = 0,
                     std::vector<float>* decoded = nullptr);

    // An accessor over `view` of `count` elements of `components` components of `component_type`;
    // `min`/`max` written when not empty.
    int accessor(int view, int component_type, bool normalized, size_t count, int components,
                 const std::vector<double>& min = {}, const std::vector<double>& max = {});

    // A float accessor of `components` per element over `values`, with min and max when asked.
    int floats(const std::vector<float>& values, int components, int target, bool bounds);

    // Triangle indices as UNSIGNED_SHORT when every index fits below 65535 (the reserved restart value),
    // else UNSIGNED_INT; compressed (TRIANGLES mode) with `meshopt`.
    int indices(const std::vector<uint32_t>& indices, size_t vertex_count, bool meshopt);

    bool compressed() const { return fallback_bytes_ > 0; }

    // Writes into `doc` (the model as tinygltf serialised it, buffer 0's bytes taken out) buffer 0 with
    // `byte_length` and `uri` (none: a GLB's BIN chunk), the fallback buffer and the views' extensions.
    void finish_json(nlohmann::json* doc, size_t byte_length, const std::string& uri) const;

private:
    tinygltf::Model* model_;
    size_t fallback_bytes_ = 0;
    std::vector<std::pair<int, nlohmann::json>> meshopt_views_;  // view index, its extension object
};

// A GLB (glTF 2.0, "Binary glTF Layout"): the JSON chunk (padded with spaces) and, when `bin` is not
// empty, the BIN chunk (padded with zeros).
std::vector<uint8_t> glb_container(std::string json, const std::vector<uint8_t>& bin);

}  // namespace seamless::bake
