// gltf_accessors.cpp: checked accessor reads and EXT_meshopt_compression decoding (gltf_accessors.h).
// Every offset is compared with what remains rather than added to (no overflow), every read is a memcpy.
#include "io/gltf_accessors.h"

#include "io/input_error.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace seamless::bake {

namespace {

// A non-negative integer member of a JSON object of tinygltf's, or `fallback` when it is absent.
// Throws when present but not a non-negative integer.
size_t integer_member(const tinygltf::Value& object, const char* key, const std::string& path, const std::string& what,
                      long long fallback = -1) {
    if (!object.Has(key)) {
        if (fallback < 0) throw InputError(path, what + ": '" + key + "' is missing");
        return static_cast<size_t>(fallback);
    }
    const tinygltf::Value& value = object.Get(key);
    const double number = value.IsNumber() ? value.GetNumberAsDouble() : -1.0;
    if (!(number >= 0 && number <= 9.0e15 && number == std::floor(number)))
        throw InputError(path, what + ": '" + key + "' is not a non-negative integer");
    return static_cast<size_t>(number);
}

std::string string_member(const tinygltf::Value& object, const char* key, const std::string& fallback) {
    if (!object.Has(key) || !object.Get(key).IsString()) return fallback;
    return object.Get(key).Get<std::string>();
}

// Bytes `offset .. offset + length` of a block of `size` bytes, or false when they do not fit.
bool fits(size_t size, size_t offset, size_t length) { return offset <= size && length <= size - offset; }

template <typename T>
T load(const uint8_t* p) {
    T value;
    std::memcpy(&value, p, sizeof value);
    return value;
}

// One component as the glTF spec converts it ("Animations" and KHR_mesh_quantization: normalised signed
// values are max(c / (2^(b-1) - 1), -1), unsigned ones c / (2^b - 1)).
double component_value(const uint8_t* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double c = load<int8_t>(p);
            return normalized ? std::max(c / 127.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double c = load<uint8_t>(p);
            return normalized ? c / 255.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double c = load<int16_t>(p);
            return normalized ? std::max(c / 32767.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double c = load<uint16_t>(p);
            return normalized ? c / 65535.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            const double c = load<uint32_t>(p);
            return normalized ? c / 4294967295.0 : c;
        }
        default:
            return load<float>(p);  // FLOAT: the only other type the callers let through
    }
}

int component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
    }
}

bool is_index_type(int type) {
    return type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

}  // namespace

size_t meshopt_min_stream_bytes(const std::string& mode, size_t count, size_t stride) {
    if (mode == "TRIANGLES") return 1 + count / 3 + 16;
    if (mode == "INDICES") return 1 + count + 4;
    const size_t block = std::min<size_t>((8192 / stride) & ~size_t{15}, 256);  // stride <= 256: at least 32
    auto header_bytes = [](size_t vertices) { return ((vertices + 15) / 16 + 3) / 4; };
    const size_t full = count / block, rest = count % block;
    return 1 + std::max<size_t>(32, stride) + stride * (full * header_bytes(block) + (rest ? header_bytes(rest) : 0));
}

const tinygltf::Accessor& AccessorReader::accessor(int index, const std::string& what) const {
    if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size())
        throw InputError(path_, what + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                                    std::to_string(model_.accessors.size()) + ")");
    return model_.accessors[static_cast<size_t>(index)];
}

AccessorReader::Bytes AccessorReader::view_bytes(int index, const std::string& what) {
    if (index < 0 || static_cast<size_t>(index) >= model_.bufferViews.size())
        throw InputError(path_, what + ": buffer view " + std::to_string(index) + " does not exist (the file has " +
                                    std::to_string(model_.bufferViews.size()) + ")");
    const tinygltf::BufferView& view = model_.bufferViews[static_cast<size_t>(index)];
    const std::string name = what + ", buffer view " + std::to_string(index);
    const auto meshopt = view.extensions.find("EXT_meshopt_compression");
    if (meshopt != view.extensions.end()) {
        auto cached = decoded_.find(index);
        if (cached == decoded_.end()) cached = decoded_.emplace(index, decode_meshopt(index, meshopt->second, name)).first;
        return {cached->second.data(), cached->second.size()};
    }
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size())
        throw InputError(path_, name + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model_.buffers[static_cast<size_t>(view.buffer)].data;
    if (!fits(data.size(), view.byteOffset, view.byteLength))
        throw InputError(path_, name + ": bytes " + std::to_string(view.byteOffset) + " + " +
                                    std::to_string(view.byteLength) + " lie outside buffer " + std::to_string(view.buffer) +
                                    " (" + std::to_string(data.size()) + " bytes)");
    return {data.data() + view.byteOffset, view.byteLength};
}

std::vector<uint8_t> AccessorReader::decode_meshopt(int index, const tinygltf::Value& extension, const std::string& what) {
    const std::string name = what + " (EXT_meshopt_compression)";
    if (!extension.IsObject()) throw InputError(path_, name + ": the extension is not an object");
    const size_t buffer = integer_member(extension, "buffer", path_, name);
    const size_t offset = integer_member(extension, "byteOffset", path_, name, 0);
    const size_t length = integer_member(extension, "byteLength", path_, name);
    const size_t stride = integer_member(extension, "byteStride", path_, name);
    const size_t count = integer_member(extension, "count", path_, name);
    const std::string mode = string_member(extension, "mode", "");
    const std::string filter = string_member(extension, "filter", "NONE");
    if (buffer >= model_.buffers.size()) throw InputError(path_, name + ": buffer " + std::to_string(buffer) + " does not exist");
    const std::vector<unsigned char>& data = model_.buffers[buffer].data;
    if (!fits(data.size(), offset, length))
        throw InputError(path_, name + ": the compressed bytes lie outside buffer " + std::to_string(buffer));
    // Before the output is allocated: its size (the file's total was checked before parsing, gltf_mesh.cpp),
    // and whether the compressed bytes can hold it at all.
    if (stride == 0 || stride > 256 || count > kMaxAccessorElements || count * stride > kGltfMaxDataBytes)
        throw InputError(path_, name + ": " + std::to_string(count) + " elements of " + std::to_string(stride) +
                                    " bytes are out of range");
    const tinygltf::BufferView& view = model_.bufferViews[static_cast<size_t>(index)];
    if (count * stride != view.byteLength)
        throw InputError(path_, name + ": decodes to " + std::to_string(count * stride) +
                                    " bytes, the buffer view says " + std::to_string(view.byteLength));
    if ((mode == "ATTRIBUTES" || mode == "TRIANGLES" || mode == "INDICES") && length < meshopt_min_stream_bytes(mode, count, stride))
        throw InputError(path_, name + ": its " + std::to_string(length) + " compressed bytes cannot hold " +
                                    std::to_string(count) + " elements of " + std::to_string(stride) +
                                    " bytes (a meshoptimizer stream of them has at least " +
                                    std::to_string(meshopt_min_stream_bytes(mode, count, stride)) + ")");
    std::vector<uint8_t> out(count * stride);
    const unsigned char* source = data.data() + offset;
    int result = 0;
    if (mode == "ATTRIBUTES") {
        if (stride % 4 != 0) throw InputError(path_, name + ": ATTRIBUTES need a byteStride that is a multiple of 4");
        result = meshopt_decodeVertexBuffer(out.data(), count, stride, source, length);
        if (result == 0 && filter == "OCTAHEDRAL") {
            if (stride != 4 && stride != 8) throw InputError(path_, name + ": the OCTAHEDRAL filter needs byteStride 4 or 8");
            meshopt_decodeFilterOct(out.data(), count, stride);
        } else if (result == 0 && filter == "QUATERNION") {
            if (stride != 8) throw InputError(path_, name + ": the QUATERNION filter needs byteStride 8");
            meshopt_decodeFilterQuat(out.data(), count, stride);
        } else if (result == 0 && filter == "EXPONENTIAL") {
            meshopt_decodeFilterExp(out.data(), count, stride);
        } else if (filter != "NONE") {
            throw InputError(path_, name + ": unknown filter '" + filter + "'");
        }
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
        if (stride != 2 && stride != 4) throw InputError(path_, name + ": " + mode + " need byteStride 2 or 4");
        if (filter != "NONE") throw InputError(path_, name + ": " + mode + " take no filter");
        if (mode == "TRIANGLES") {
            if (count % 3 != 0) throw InputError(path_, name + ": TRIANGLES need a count that is a multiple of 3");
            result = meshopt_decodeIndexBuffer(out.data(), count, stride, source, length);
        } else {
            result = meshopt_decodeIndexSequence(out.data(), count, stride, source, length);
        }
    } else {
        throw InputError(path_, name + ": unknown mode '" + mode + "'");
    }
    if (result != 0)
        throw InputError(path_, name + ": the compressed data does not decode (meshoptimizer error " +
                                    std::to_string(result) + ")");
    return out;
}

template <typename T>
std::vector<T> AccessorReader::read(int index, int components, bool indices, size_t max_elements, const std::string& what) {
    const tinygltf::Accessor& a = accessor(index, what);
    const std::string name = what + ", accessor " + std::to_string(index);
    if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)) != components)
        throw InputError(path_, name + ": expected " + std::string(components == 1 ? "SCALAR" : "VEC" + std::to_string(components)) +
                                    " elements");
    const int size = component_size(a.componentType);
    if (size == 0 || (indices && !is_index_type(a.componentType)))
        throw InputError(path_, name + ": component type " + std::to_string(a.componentType) + " is not allowed here");
    const size_t cap = std::min(max_elements, kMaxAccessorElements);
    if (a.count > cap)
        throw InputError(path_, name + ": " + std::to_string(a.count) + " elements, at most " + std::to_string(cap) +
                                    " are supported");
    const size_t element = static_cast<size_t>(size) * static_cast<size_t>(components);
    const bool normalized = a.normalized && !indices;
    // The buffer view's range is checked before the output is allocated.
    Bytes view{nullptr, 0};
    size_t stride = element;
    if (a.bufferView >= 0 && a.count > 0) {
        view = view_bytes(a.bufferView, name);
        const size_t declared = model_.bufferViews[static_cast<size_t>(a.bufferView)].byteStride;
        stride = declared ? declared : element;
        if (stride < element || stride > 252)
            throw InputError(path_, name + ": byteStride " + std::to_string(stride) + " is outside [" +
                                        std::to_string(element) + ", 252]");
        // The last element ends at byteOffset + (count - 1) * stride + element (count <= 2^26.6, stride < 2^8).
        if (!fits(view.size, a.byteOffset, (a.count - 1) * stride + element))
            throw InputError(path_, name + ": " + std::to_string(a.count) + " elements from byte " +
                                        std::to_string(a.byteOffset) + " do not fit in its buffer view (" +
                                        std::to_string(view.size) + " bytes)");
    }
    std::vector<T> out(a.count * static_cast<size_t>(components), T{0});
    auto store = [&](size_t k, const uint8_t* p) {
        for (int c = 0; c < components; ++c) {
            const double v = component_value(p + static_cast<size_t>(c) * size, a.componentType, normalized);
            out[k * components + c] = static_cast<T>(v);
        }
    };
    if (view.data)
        for (size_t k = 0; k < a.count; ++k) store(k, view.data + a.byteOffset + k * stride);
    if (a.sparse.isSparse) {
        const size_t count = a.sparse.count < 0 ? SIZE_MAX : static_cast<size_t>(a.sparse.count);
        if (count > a.count) throw InputError(path_, name + ": more sparse values than elements");
        const int index_size = component_size(a.sparse.indices.componentType);
        if (!is_index_type(a.sparse.indices.componentType))
            throw InputError(path_, name + ": sparse indices must be unsigned integers");
        if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
            throw InputError(path_, name + ": a negative sparse byteOffset");
        const Bytes where = view_bytes(a.sparse.indices.bufferView, name + " sparse indices");
        const Bytes values = view_bytes(a.sparse.values.bufferView, name + " sparse values");
        const size_t where_offset = static_cast<size_t>(a.sparse.indices.byteOffset);
        const size_t values_offset = static_cast<size_t>(a.sparse.values.byteOffset);
        if (!fits(where.size, where_offset, count * static_cast<size_t>(index_size)) ||
            !fits(values.size, values_offset, count * element))
            throw InputError(path_, name + ": the sparse data does not fit in its buffer views");
        for (size_t s = 0; s < count; ++s) {
            const double target = component_value(where.data + where_offset + s * index_size, a.sparse.indices.componentType, false);
            if (!(target < static_cast<double>(a.count)))
                throw InputError(path_, name + ": sparse index " + std::to_string(static_cast<uint64_t>(target)) +
                                            " is outside its " + std::to_string(a.count) + " elements");
            store(static_cast<size_t>(target), values.data + values_offset + s * element);
        }
    }
    return out;
}

std::vector<double> AccessorReader::read_floats(int index, int components, const std::string& what,
                                                size_t max_elements) {
    return read<double>(index, components, false, max_elements, what);
}

std::vector<uint32_t> AccessorReader::read_indices(int index, const std::string& what) {
    return read<uint32_t>(index, 1, true, kMaxAccessorElements, what);
}

}  // namespace seamless::bake
