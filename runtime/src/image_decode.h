/* image_decode.h: decodes the IMAG section's PNG/JPEG bytes to RGBA8 (stb_image, in stb_image_impl.c). */
#ifndef SEAMLESS_IMAGE_DECODE_H
#define SEAMLESS_IMAGE_DECODE_H

#include "seamless/seamless.h"

#include <stdlib.h>

#ifdef __cplusplus
extern "C" {
#endif

/* width * height * 4 bytes, rows top first; NULL when the bytes do not decode or exceed 16384 pixels a
 * side. Memory from `allocator` (NULL = malloc); free with seam_free_image and the same allocator. */
/* The width and height from the bytes' header, decoding nothing (so a size can be checked before any pixel
 * is allocated); 0 when the header is not PNG/JPEG, is cut short, or exceeds 16384 pixels a side. */
int seam_image_dimensions(const void* bytes, size_t size, const seam_allocator* allocator, int* width, int* height);

unsigned char* seam_decode_image_rgba(const void* bytes, size_t size, const seam_allocator* allocator, int* width,
                                      int* height);
void seam_free_image(unsigned char* pixels, const seam_allocator* allocator);

#ifdef __cplusplus
}
#endif

#endif
