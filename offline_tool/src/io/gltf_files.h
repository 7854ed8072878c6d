// gltf_files.h: the glTF loader's file access. The loader reads the .gltf/.glb file and the files its
// buffers name itself (tinygltf is given no file access): regular files only, sized with fstat before
// they are read (a FIFO never blocks it), and a buffer's file only inside the glTF's own folder.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

// The bytes of the regular file `path`, at most `max_bytes` of them (checked from fstat before reading).
// Throws InputError naming `path`: "cannot read the mesh file: …" when it cannot be opened or read, is
// not a regular file, or is larger than `max_bytes`.
std::vector<unsigned char> read_mesh_file(const std::string& path, uint64_t max_bytes);

// The file the relative URI reference `uri` of a buffer (`what`: "buffers[2]") of the glTF `gltf_path`
// names: its canonical path, a regular file inside the canonical folder of `gltf_path`. The URI is
// percent-decoded first (RFC 3986: `%2e%2e` is `..`, `+` is a plus). Throws InputError naming `gltf_path`,
// `what` and the URI when it has a scheme (`file:`, `http:`), has a malformed escape or a NUL, is an
// absolute path, leaves the folder through `..`, names nothing (the working directory is never looked
// in), or leads outside the folder through a symbolic link.
std::string resolve_buffer_uri(const std::string& gltf_path, const std::string& uri, const std::string& what);

// The `byte_length` bytes of the buffer file `file` (from resolve_buffer_uri). Throws InputError naming
// `gltf_path`, `what` and the file when it is not a regular file or its size (fstat, before any read) is
// not `byte_length`.
std::vector<unsigned char> read_buffer_file(const std::string& gltf_path, const std::string& file, uint64_t byte_length,
                                            const std::string& what);

}  // namespace seamless::bake
