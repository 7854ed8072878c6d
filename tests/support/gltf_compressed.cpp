// gltf_compressed.cpp: see gltf_compressed.h.
#include "gltf_compressed.h"

#include "gltf_builder.h"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <stdexcept>

namespace seamless::testing {

namespace {

// Float positions accessor over buffer view `view` (min and max, as the spec asks).
int position_accessor(GltfBuilder* b, int view, const std::vector<float>& xyz) {
    const int a = b->add_accessor(view, kFloat, xyz.size() / 3, "VEC3");
    std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
    for (size_t i = 0; i < xyz.size(); ++i) lo[i % 3] = std::min(lo[i % 3], xyz[i]), hi[i % 3] = std::max(hi[i % 3], xyz[i]);
    b->doc["accessors"][a]["min"] = lo;
    b->doc["accessors"][a]["max"] = hi;
    return a;
}

}  // namespace

std::vector<uint8_t> meshopt_glb(const std::vector<float>& xyz, const std::vector<uint32_t>& triangles, Damage damage) {
    const size_t count = xyz.size() / 3;
    std::vector<uint8_t> vertices(meshopt_encodeVertexBufferBound(count, 12));
    vertices.resize(meshopt_encodeVertexBuffer(vertices.data(), vertices.size(), xyz.data(), count, 12));
    std::vector<uint8_t> indices(meshopt_encodeIndexBufferBound(triangles.size(), count));
    indices.resize(meshopt_encodeIndexBuffer(indices.data(), indices.size(), triangles.data(), triangles.size()));
    if (damage == Damage::TruncatedStream) vertices.resize(vertices.size() / 2);
    GltfBuilder b;
    const int vv = b.view(vertices.data(), vertices.size()), iv = b.view(indices.data(), indices.size());
    const size_t vertex_offset = b.doc["bufferViews"][vv]["byteOffset"], index_offset = b.doc["bufferViews"][iv]["byteOffset"];
    // The views the accessors read lie in buffer 1, the fallback; their data is the decoded stream.
    b.doc["bufferViews"] = {
        {{"buffer", 1}, {"byteLength", count * 12}, {"byteStride", 12},
         {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", vertex_offset}, {"byteLength", vertices.size()},
                                                      {"byteStride", 12}, {"count", count}, {"mode", "ATTRIBUTES"}}}}}},
        {{"buffer", 1}, {"byteOffset", count * 12}, {"byteLength", triangles.size() * 4},
         {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", index_offset}, {"byteLength", indices.size()},
                                                      {"byteStride", 4}, {"count", triangles.size()}, {"mode", "TRIANGLES"}}}}}}};
    const int positions = position_accessor(&b, 0, xyz);
    b.scene({b.node(b.mesh(positions, b.add_accessor(1, kUnsignedInt, triangles.size(), "SCALAR")))});
    b.doc["extensionsUsed"] = {"EXT_meshopt_compression"};
    b.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    b.doc["buffers"] = {nullptr, {{"byteLength", count * 12 + triangles.size() * 4},
                                  {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}};
    return b.glb();
}

std::vector<uint8_t> draco_glb(const std::vector<float>& xyz, const std::vector<uint32_t>& triangles, int position_bits,
                               Damage damage) {
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(static_cast<int>(triangles.size() / 3));
    const int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    for (size_t f = 0; f < triangles.size() / 3; ++f)
        builder.SetAttributeValuesForFace(position, draco::FaceIndex(static_cast<uint32_t>(f)), &xyz[3 * triangles[3 * f]],
                                          &xyz[3 * triangles[3 * f + 1]], &xyz[3 * triangles[3 * f + 2]]);
    std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    if (!mesh) throw std::runtime_error("draco: the mesh does not build");
    draco::Encoder encoder;
    if (position_bits > 0) encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, position_bits);
    draco::EncoderBuffer encoded;
    const draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &encoded);
    if (!status.ok()) throw std::runtime_error("draco: " + status.error_msg_string());
    std::vector<uint8_t> stream(encoded.data(), encoded.data() + encoded.size());
    if (damage == Damage::TruncatedStream) stream.resize(stream.size() / 2);
    const int unique_id = static_cast<int>(mesh->attribute(mesh->GetNamedAttributeId(draco::GeometryAttribute::POSITION))->unique_id());

    GltfBuilder b;
    const int view = b.view(stream.data(), stream.size());
    // The accessors have no buffer view: their data is in the Draco stream (KHR_draco_mesh_compression).
    const int positions = b.add_accessor(-1, kFloat, mesh->num_points(), "VEC3");
    std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
    for (size_t i = 0; i < xyz.size(); ++i) lo[i % 3] = std::min(lo[i % 3], xyz[i]), hi[i % 3] = std::max(hi[i % 3], xyz[i]);
    b.doc["accessors"][positions]["min"] = lo;
    b.doc["accessors"][positions]["max"] = hi;
    const int indices = b.add_accessor(-1, kUnsignedInt, triangles.size(), "SCALAR");
    b.mesh(positions, indices, 4);
    b.doc["meshes"][0]["primitives"][0]["extensions"] = {
        {"KHR_draco_mesh_compression", {{"bufferView", view}, {"attributes", {{"POSITION", unique_id}}}}}};
    b.scene({b.node(0)});
    b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    return b.glb();
}

}  // namespace seamless::testing
