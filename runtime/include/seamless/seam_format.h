/* seam_format.h: the constants of the .seam format (docs/format.md) and its rules about the view, shared by
 * the runtime's reader and the offline tool's writer so that both speak the same layout. C99. */
#ifndef SEAMLESS_SEAM_FORMAT_H
#define SEAMLESS_SEAM_FORMAT_H

#include <float.h>
#include <stdint.h>

#define SEAM_FOURCC(a, b, c, d) \
    ((uint32_t)(uint8_t)(a) | ((uint32_t)(uint8_t)(b) << 8) | ((uint32_t)(uint8_t)(c) << 16) | ((uint32_t)(uint8_t)(d) << 24))

enum {
    SEAM_HEADER_SIZE = 40,
    SEAM_SECTION_HEADER_SIZE = 8,
    SEAM_META_SIZE = 96,
    SEAM_VIEW_SIZE = 72, /* f64[3][3] */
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
/* The largest .seam file: file_size is a u32. At the caps above, the 40-byte header and the sections the
 * counts size (FLAT, TRGT, UV00, TRIS, ASGN, CORN, STAG, META, VIEW, with their section headers) make
 * 1,074,266,392 bytes; IMAG, unknown sections and longer headers are bounded by file_size alone
 * (docs/runtime.md, "Assets"). */
#define SEAM_MAX_FILE_SIZE 0xFFFFFFFFu

/* header flags */
#define SEAM_FLAG_QUANTIZED (1u << 0)
#define SEAM_FLAG_HAS_IMAGE (1u << 1)
#define SEAM_FLAG_COMPACT (1u << 2) /* 1.2: CVTX + CIDX + FMAP instead of FLAT/TRGT/QPOS, UV00, TRIS, ASGN */
#define SEAM_KNOWN_FLAGS (SEAM_FLAG_QUANTIZED | SEAM_FLAG_HAS_IMAGE | SEAM_FLAG_COMPACT)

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
#define SEAM_TAG_VIEW SEAM_FOURCC('V', 'I', 'E', 'W') /* 1.1 */
#define SEAM_TAG_CVTX SEAM_FOURCC('C', 'V', 'T', 'X') /* 1.2, compact: target positions + assignment */
#define SEAM_TAG_CIDX SEAM_FOURCC('C', 'I', 'D', 'X') /* 1.2, compact: triangles */
#define SEAM_TAG_FMAP SEAM_FOURCC('F', 'M', 'A', 'P') /* 1.2, compact: the flat mapping */

/* The compact layout (docs/format.md, "The compact layout"). */
enum {
    SEAM_CVTX_HEADER_SIZE = 16,  /* f32 origin[3], f32 step; then the vertex stream */
    SEAM_CVTX_VERTEX_SIZE = 8,   /* u16 q[3], u16 corner: one decoded vertex of the stream */
    SEAM_FMAP_SIZE = 72          /* f64 origin[3], f64 x_axis[3], f64 y_axis[3] */
};

/* ---- The view (docs/format.md, VIEW): R, mesh -> view coordinates (view = R p), row-major; its rows are
 * unit vectors in mesh coordinates: screen-right, screen-up, towards the viewer. */

/* The rotations of META's three legacy views, indexed by axis (0 x, 1 y, 2 z, as seam_info.up_axis):
 * x: view = (y, z, x); y: view = (x, -z, y); z: the identity. */
static const double seam_legacy_views[3][3][3] = {
    {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

/* How far each entry of R R^T may be from the identity's for VIEW to be a rotation. */
#define SEAM_VIEW_TOLERANCE 1e-6

/* VIEW's rule: 0 when r (R) is a rotation: every entry finite, every |(R R^T - I)_ij| <= SEAM_VIEW_TOLERANCE,
 * det R > 0. Else 1: entry r[i][j] is *value, not finite, *at = 3 i + j; 2: (R R^T - I)_ij is *value,
 * *at = 3 i + j; 3: det R is *value, <= 0 (a mirror), *at = -1. at and value may be NULL. */
static inline int seam_view_problem(const double r[3][3], int* at, double* value) {
    int i, j, problem = 0, where = -1;
    double v = 0;
    for (i = 0; i < 3 && !problem; ++i) {
        for (j = 0; j < 3 && !problem; ++j) {
            if (!(r[i][j] >= -DBL_MAX && r[i][j] <= DBL_MAX)) {
                problem = 1;
                where = 3 * i + j;
                v = r[i][j];
            }
        }
    }
    for (i = 0; i < 3 && !problem; ++i) {
        for (j = 0; j < 3 && !problem; ++j) {
            const double d = r[i][0] * r[j][0] + r[i][1] * r[j][1] + r[i][2] * r[j][2] - (i == j ? 1.0 : 0.0);
            if (!(d >= -SEAM_VIEW_TOLERANCE && d <= SEAM_VIEW_TOLERANCE)) {
                problem = 2;
                where = 3 * i + j;
                v = d;
            }
        }
    }
    if (!problem) {
        v = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
            r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        if (!(v > 0)) problem = 3;
    }
    if (at) *at = where;
    if (value) *value = v;
    return problem;
}

/* The legacy axis nearest to a direction, as META's view bits name R's row 2 in a file with VIEW: the mesh
 * axis a with the largest |dir[a]|, ties to z, then y. */
static inline int seam_nearest_axis(const double dir[3]) {
    int best = 2, a;
    for (a = 1; a >= 0; --a)
        if ((dir[a] < 0 ? -dir[a] : dir[a]) > (dir[best] < 0 ? -dir[best] : dir[best])) best = a;
    return best;
}

#endif /* SEAMLESS_SEAM_FORMAT_H */
