// meshopt_codecs.h: meshoptimizer 0.18's vertex and index decoders (MIT; the sources of
// Debian's meshoptimizer 0.18 package, cmake/MeshoptimizerSource.cmake),
// compiled into the runtime under the names below by meshopt_codecs.cpp, so that they never clash with
// a libmeshoptimizer an application links too (docs/runtime.md, "The compact layout's decoder").
// Both are safe for untrusted streams: they read only [buffer, buffer + buffer_size), write only the
// destination's count * size bytes, allocate nothing, and return 0 on success, < 0 for a malformed stream.
#ifndef SEAMLESS_MESHOPT_CODECS_H
#define SEAMLESS_MESHOPT_CODECS_H

#include <cstddef>

extern "C" {
// vertex_size a multiple of 4, at most 256.
int seam_meshopt_decodeVertexBuffer(void* destination, size_t vertex_count, size_t vertex_size,
                                    const unsigned char* buffer, size_t buffer_size);
// index_count a multiple of 3; index_size 2 or 4.
int seam_meshopt_decodeIndexBuffer(void* destination, size_t index_count, size_t index_size,
                                   const unsigned char* buffer, size_t buffer_size);
}

#endif
