// gltf_draco.cpp: KHR_draco_mesh_compression through Draco's decoder (gltf_draco.h). Draco's own
// attribute maps are checked against its point count before they are followed.
#include "io/gltf_draco.h"

#include "io/input_error.h"
#include "seamless/seam_format.h"

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

namespace seamless::bake {

PrimitiveGeometry decode_draco_primitive(const tinygltf::Value& extension, AccessorReader& reader,
                                         const std::string& path, const std::string& what) {
    const std::string name = what + " (KHR_draco_mesh_compression)";
    if (!extension.IsObject() || !extension.Has("bufferView") || !extension.Get("bufferView").IsInt() ||
        !extension.Has("attributes") || !extension.Get("attributes").IsObject())
        throw InputError(path, name + ": the extension needs an integer 'bufferView' and an 'attributes' object");
    const tinygltf::Value& attributes = extension.Get("attributes");
    if (!attributes.Has("POSITION") || !attributes.Get("POSITION").IsInt())
        throw InputError(path, name + ": no POSITION attribute in the Draco stream");
    const int position_id = attributes.Get("POSITION").Get<int>();

    const AccessorReader::Bytes bytes = reader.view_bytes(extension.Get("bufferView").Get<int>(), name);
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes.data), bytes.size);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) throw InputError(path, name + ": the Draco stream does not decode: " + decoded.status().error_msg_string());
    const std::unique_ptr<draco::Mesh>& mesh = decoded.value();
    if (!mesh) throw InputError(path, name + ": the Draco stream holds no mesh");
    const draco::PointAttribute* attribute = position_id < 0 ? nullptr : mesh->GetAttributeByUniqueId(static_cast<uint32_t>(position_id));
    if (!attribute) throw InputError(path, name + ": the Draco stream has no attribute " + std::to_string(position_id));
    const size_t points = mesh->num_points();
    if (points > SEAM_MAX_VERTICES)
        throw InputError(path, name + ": " + std::to_string(points) + " vertices, at most " +
                                   std::to_string(SEAM_MAX_VERTICES) + " are supported");
    if (!attribute->is_mapping_identity() && attribute->indices_map_size() < points)
        throw InputError(path, name + ": the POSITION attribute maps fewer points than the mesh has");

    PrimitiveGeometry geometry;
    geometry.positions.resize(points * 3);
    for (size_t p = 0; p < points; ++p) {
        const draco::AttributeValueIndex value = attribute->mapped_index(draco::PointIndex(static_cast<uint32_t>(p)));
        float xyz[3];
        if (value.value() >= attribute->size() || !attribute->ConvertValue<float, 3>(value, xyz))
            throw InputError(path, name + ": POSITION of point " + std::to_string(p) + " cannot be read");
        for (int c = 0; c < 3; ++c) geometry.positions[p * 3 + c] = xyz[c];
    }
    const size_t faces = mesh->num_faces();
    if (faces > SEAM_MAX_TRIANGLES)
        throw InputError(path, name + ": " + std::to_string(faces) + " triangles, at most " +
                                   std::to_string(SEAM_MAX_TRIANGLES) + " are supported");
    geometry.triangles.reserve(faces * 3);
    for (size_t f = 0; f < faces; ++f) {
        const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(static_cast<uint32_t>(f)));
        for (int k = 0; k < 3; ++k) {
            const uint32_t index = face[k].value();
            if (index >= points)
                throw InputError(path, name + ": triangle " + std::to_string(f) + " refers to point " +
                                           std::to_string(index) + ", the stream has " + std::to_string(points));
            geometry.triangles.push_back(index);
        }
    }
    return geometry;
}

}  // namespace seamless::bake
