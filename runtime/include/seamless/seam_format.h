/* seam_format.h: the constants of the .seam format (docs/format.md), shared by the runtime's reader and
 * the offline tool's writer so that both speak the same layout. C99. */
#ifndef SEAMLESS_SEAM_FORMAT_H
#define SEAMLESS_SEAM_FORMAT_H

#include <stdint.h>

#define SEAM_FOURCC(a, b, c, d) \
    ((uint32_t)(uint8_t)(a) | ((uint32_t)(uint8_t)(b) << 8) | ((uint32_t)(uint8_t)(c) << 16) | ((uint32_t)(uint8_t)(d) << 24))

enum {
    SEAM_HEADER_SIZE = 40,
    SEAM_SECTION_HEADER_SIZE = 8,
    SEAM_META_SIZE = 96,
    SEAM_NAME_FIELD_SIZE = 16,

    /* header field offsets */
    SEAM_OFFSET_MAGIC = 0,
    SEAM_OFFSET_VERSION_MAJOR = 4,
    SEAM_OFFSET_VERSION_MINOR = 6,
    SEAM_OFFSET_HEADER_SIZE = 8,
    SEAM_OFFSET_FILE_SIZE = 12,
    SEAM_OFFSET_VERTEX_COUNT = 16,
    SEAM_OFFSET_TRIANGLE_COUNT = 20,
    SEAM_OFFSET_CORNER_COUNT = 24,
    SEAM_OFFSET_FLAGS = 28,
    SEAM_OFFSET_SECTION_COUNT = 32,
    SEAM_OFFSET_CHECKSUM = 36
};

/* caps against malicious inputs */
#define SEAM_MAX_VERTICES (1u << 24)
#define SEAM_MAX_TRIANGLES (1u << 25)
#define SEAM_MAX_CORNERS (1u << 16)
#define SEAM_MAX_SECTIONS 1024u

/* header flags */
#define SEAM_FLAG_QUANTIZED (1u << 0)
#define SEAM_FLAG_HAS_IMAGE (1u << 1)
#define SEAM_KNOWN_FLAGS (SEAM_FLAG_QUANTIZED | SEAM_FLAG_HAS_IMAGE)

/* META options bits */
#define SEAM_META_FLIP_Y (1u << 0)
#define SEAM_META_UP_Y (1u << 1)
#define SEAM_META_UP_X (1u << 2) /* never with SEAM_META_UP_Y; neither: Z */

#define SEAM_TAG_FLAT SEAM_FOURCC('F', 'L', 'A', 'T')
#define SEAM_TAG_TRGT SEAM_FOURCC('T', 'R', 'G', 'T')
#define SEAM_TAG_QPOS SEAM_FOURCC('Q', 'P', 'O', 'S')
#define SEAM_TAG_UV00 SEAM_FOURCC('U', 'V', '0', '0')
#define SEAM_TAG_TRIS SEAM_FOURCC('T', 'R', 'I', 'S')
#define SEAM_TAG_ASGN SEAM_FOURCC('A', 'S', 'G', 'N')
#define SEAM_TAG_CORN SEAM_FOURCC('C', 'O', 'R', 'N')
#define SEAM_TAG_META SEAM_FOURCC('M', 'E', 'T', 'A')
#define SEAM_TAG_IMAG SEAM_FOURCC('I', 'M', 'A', 'G')
#define SEAM_TAG_STAG SEAM_FOURCC('S', 'T', 'A', 'G')

#endif /* SEAMLESS_SEAM_FORMAT_H */
