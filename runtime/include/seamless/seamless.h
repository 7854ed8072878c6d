/* seamless.h: the seamless runtime's C API (C99; no STL, no exceptions across it).
 *
 * Loads a `.seam` transition file (docs/format.md) baked by seamless-bake and gives access to its
 * flat (t = 0) and target (t = 1) vertex positions, UVs, triangles and metadata.
 *
 * Contracts:
 * - Bad data is a result: every function that reads file bytes returns a seam_result and, when given a
 *   seam_diagnostic, a one-line message naming the section and the problem. The reader is safe for
 *   untrusted input.
 * - A caller's bug (a NULL required pointer) is an assert.
 * - A loaded seam_asset is immutable; any number of threads may read it at once. Free it once, after
 *   every user is done.
 */
#ifndef SEAMLESS_H
#define SEAMLESS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#define SEAM_API
#else
#define SEAM_API __attribute__((visibility("default")))
#endif

#define SEAM_FORMAT_VERSION_MAJOR 1
#define SEAM_FORMAT_VERSION_MINOR 0

typedef enum seam_result {
    SEAM_OK = 0,
    SEAM_ERROR_INVALID_ARGUMENT = -1,  /* an argument is unusable (e.g. a size of 0) */
    SEAM_ERROR_IO = -2,                /* the file could not be opened or read */
    SEAM_ERROR_OUT_OF_MEMORY = -3,     /* the allocator returned NULL */
    SEAM_ERROR_TRUNCATED = -4,         /* the data ends before the format says it does */
    SEAM_ERROR_BAD_MAGIC = -5,         /* not a .seam file */
    SEAM_ERROR_UNSUPPORTED_VERSION = -6, /* a major version this reader does not know */
    SEAM_ERROR_MALFORMED = -7,         /* sizes, flags or values contradict the format */
    SEAM_ERROR_CHECKSUM = -8,          /* the CRC-32 does not match: the file is damaged */
    SEAM_ERROR_LIMIT = -9,             /* a count exceeds the format's caps */
    SEAM_ERROR_MISSING_SECTION = -10,  /* a required section is absent */
    SEAM_ERROR_INDEX_OUT_OF_RANGE = -11, /* a triangle or assignment index points outside its array */
    SEAM_ERROR_IMAGE = -12,            /* the embedded image cannot be decoded */
    SEAM_ERROR_GL = -13                /* a GL call failed (rendering) */
} seam_result;

/* A short, static, human-readable name for a result ("truncated", "checksum mismatch", ...). */
SEAM_API const char* seam_result_string(seam_result result);

/* Where a failing call writes its one-line explanation. Optional everywhere. */
typedef struct seam_diagnostic {
    char message[256];
} seam_diagnostic;

/* Optional allocator; all-zero (or a NULL pointer to it) means malloc/free.
 * alloc must return memory aligned to at least 16 bytes. */
typedef struct seam_allocator {
    void* (*alloc)(void* user, size_t size);
    void (*free)(void* user, void* ptr);
    void* user;
} seam_allocator;

enum {
    /* Point into the caller's buffer instead of copying it, when the buffer is 4-byte aligned and the
     * positions are not quantised. The buffer must then outlive the asset and stay unchanged. */
    SEAM_LOAD_BORROW = 1u << 0
};

/* Options default when zero-initialised (or when the pointer is NULL). */
typedef struct seam_load_options {
    const seam_allocator* allocator;
    uint32_t flags; /* SEAM_LOAD_* */
} seam_load_options;

typedef struct seam_asset seam_asset;

typedef struct seam_info {
    uint16_t version_major, version_minor;
    uint32_t vertex_count, triangle_count, corner_count;
    uint32_t image_width, image_height;
    int quantized, has_image, has_stagger, flip_y, up_y, borrowed;
    double objective, f1, f2, w1, w2;
    uint64_t seed;
    char algorithm[17];
    char tool_version[17];
    float bounds_min[3], bounds_max[3]; /* box of flat and target positions together */
} seam_info;

/* Validates `data` (docs/format.md, "Validation") and, on SEAM_OK, stores a new asset in *out.
 * On failure *out is set to NULL and nothing is leaked. data and out must not be NULL. */
SEAM_API seam_result seam_asset_load_memory(const void* data, size_t size, const seam_load_options* options,
                                            seam_asset** out, seam_diagnostic* diagnostic);

/* Reads a whole file and loads it as above (never borrowed). The message names the path. */
SEAM_API seam_result seam_asset_load_file(const char* path, const seam_load_options* options, seam_asset** out,
                                          seam_diagnostic* diagnostic);

/* Frees an asset; NULL is allowed. */
SEAM_API void seam_asset_free(seam_asset* asset);

SEAM_API void seam_asset_get_info(const seam_asset* asset, seam_info* out);

/* Views into the asset, valid until seam_asset_free. Counts come from seam_info. */
SEAM_API const float* seam_asset_flat_positions(const seam_asset* asset);   /* vertex_count * 3 */
SEAM_API const float* seam_asset_target_positions(const seam_asset* asset); /* vertex_count * 3 */
SEAM_API const float* seam_asset_uvs(const seam_asset* asset);              /* vertex_count * 2 */
SEAM_API const uint32_t* seam_asset_indices(const seam_asset* asset);       /* triangle_count * 3 */
SEAM_API const uint32_t* seam_asset_assignment(const seam_asset* asset);    /* vertex_count */
SEAM_API const float* seam_asset_corners(const seam_asset* asset);          /* corner_count * 2 */
/* vertex_count keys in [0, 1], or NULL when the file has no STAG section. */
SEAM_API const float* seam_asset_stagger_keys(const seam_asset* asset);
/* The embedded encoded image (PNG/JPEG bytes) and its size, or NULL and 0. */
SEAM_API const void* seam_asset_image(const seam_asset* asset, size_t* size);

/* CRC-32 (zlib polynomial) of `size` bytes, continuing from `crc` (start with 0). Used by the format's
 * checksum; exposed so that writers compute the same value. */
SEAM_API uint32_t seam_crc32(uint32_t crc, const void* data, size_t size);

#ifdef __cplusplus
}
#endif

#endif /* SEAMLESS_H */
