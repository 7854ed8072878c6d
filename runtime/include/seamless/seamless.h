/* seamless.h: the seamless runtime's C API (C99; no STL, no exceptions across it).
 *
 * Loads a `.seam` transition file (docs/format.md) baked by seamless-bake and gives access to its
 * flat (t = 0) and target (t = 1) vertex positions, UVs, triangles and metadata; plays it (easing, a
 * per-widget player, stagger), interpolates it on the CPU, frames it with a camera, and draws it with GLES
 * (seam_renderer_*, in the separate seamless_runtime_gles library). The embedding guide is docs/runtime.md.
 *
 * Contracts:
 * - Bad data is a result: every function that reads file bytes returns a seam_result and, when given a
 *   seam_diagnostic, a one-line message naming the section and the problem. The reader is safe for
 *   untrusted input.
 * - A NULL required pointer (a caller's bug) is no crash, in any build (NDEBUG or not): a function that
 *   returns a seam_result returns SEAM_ERROR_INVALID_ARGUMENT (with "FUNCTION: ARGUMENT is NULL" where it
 *   takes a seam_diagnostic) and writes nothing else; the others do nothing, or return the safe value stated
 *   at each (NULL, 0, an all-zero struct, linear easing). Numbers filled into structs by hand are clamped
 *   where they are used (seam_frame, seam_easing, seam_player).
 * - A loaded seam_asset is immutable; any number of threads may read it at once. Free it once, after
 *   every user is done.
 * - Memory comes from the seam_allocator given at load / creation, and only there: playing, interpolating
 *   and drawing a frame allocate nothing. Output buffers are the caller's; their sizes are stated.
 */
#ifndef SEAMLESS_H
#define SEAMLESS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Marks the exported functions. Define SEAM_API before including this header to override it (e.g. empty,
 * or a dllexport/dllimport pair); by default the shared libraries, built with hidden visibility, export
 * exactly these functions. */
#ifndef SEAM_API
#if defined(__GNUC__) || defined(__clang__)
#define SEAM_API __attribute__((visibility("default")))
#else
#define SEAM_API
#endif
#endif

/* The library's version (semantic versioning; the shared libraries' SONAME carries the major number). The
 * build reads it from here. SEAM_VERSION is major * 10000 + minor * 100 + patch. */
#define SEAM_VERSION_MAJOR 0
#define SEAM_VERSION_MINOR 1
#define SEAM_VERSION_PATCH 0
#define SEAM_VERSION (SEAM_VERSION_MAJOR * 10000 + SEAM_VERSION_MINOR * 100 + SEAM_VERSION_PATCH)

/* The .seam format version this runtime implements (docs/format.md); it reads any minor of this major. */
#define SEAM_FORMAT_VERSION_MAJOR 1
#define SEAM_FORMAT_VERSION_MINOR 2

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

/* SEAM_VERSION of the library actually linked (which may differ from the header's with a shared library). */
SEAM_API uint32_t seam_version(void);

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
    int up_axis; /* META's view axis, 0 x, 1 y (up_y), 2 z: the axis the mesh was seen along, or in a file with
                    VIEW the one nearest to view[2] */
    /* The view R, mesh -> view coordinates (view = R p): rows screen-right, screen-up and towards the viewer,
     * unit vectors in mesh coordinates. VIEW's R (has_view), else seam_legacy_views[up_axis] (seam_format.h).
     * The camera fit, stagger by height and the renderer use it. */
    double view[3][3];
    int has_view; /* the file has a VIEW section (format 1.1) */
    double objective, f1, f2, w1, w2;
    uint64_t seed;
    char algorithm[17];
    char tool_version[17];
    float bounds_min[3], bounds_max[3]; /* box of flat and target positions together */
} seam_info;

/* Validates `data` (docs/format.md, "Validation") and, on SEAM_OK, stores a new asset in *out.
 * On failure *out is set to NULL and nothing is leaked. data NULL (also with size 0) or out NULL:
 * SEAM_ERROR_INVALID_ARGUMENT. */
SEAM_API seam_result seam_asset_load_memory(const void* data, size_t size, const seam_load_options* options,
                                            seam_asset** out, seam_diagnostic* diagnostic);

/* Reads a whole file and loads it as above (never borrowed). The message names the path. Regular files only
 * (a FIFO, device or directory is SEAM_ERROR_IO, and opening never blocks); the size comes from fstat: above
 * SEAM_MAX_FILE_SIZE (seam_format.h) is SEAM_ERROR_LIMIT, and the 40-byte header is checked against it
 * (docs/format.md, steps 1-3) before the rest is read, so a file that is not the .seam its header describes
 * costs 40 bytes of reading. path or out NULL: SEAM_ERROR_INVALID_ARGUMENT. */
SEAM_API seam_result seam_asset_load_file(const char* path, const seam_load_options* options, seam_asset** out,
                                          seam_diagnostic* diagnostic);

/* Frees an asset; NULL is allowed. */
SEAM_API void seam_asset_free(seam_asset* asset);

/* asset NULL: *out all zero. */
SEAM_API void seam_asset_get_info(const seam_asset* asset, seam_info* out);

/* Views into the asset, valid until seam_asset_free. Counts come from seam_info. asset NULL: NULL. */
SEAM_API const float* seam_asset_flat_positions(const seam_asset* asset);   /* vertex_count * 3 */
SEAM_API const float* seam_asset_target_positions(const seam_asset* asset); /* vertex_count * 3 */
SEAM_API const float* seam_asset_uvs(const seam_asset* asset);              /* vertex_count * 2 */
SEAM_API const uint32_t* seam_asset_indices(const seam_asset* asset);       /* triangle_count * 3 */
SEAM_API const uint32_t* seam_asset_assignment(const seam_asset* asset);    /* vertex_count */
SEAM_API const float* seam_asset_corners(const seam_asset* asset);          /* corner_count * 2 */
/* vertex_count keys in [0, 1], or NULL when the file has no STAG section. */
SEAM_API const float* seam_asset_stagger_keys(const seam_asset* asset);
/* The embedded encoded image (PNG/JPEG bytes) and its size, or NULL and 0 (also for asset NULL). */
SEAM_API const void* seam_asset_image(const seam_asset* asset, size_t* size);

/* CRC-32 (zlib polynomial) of `size` bytes, continuing from `crc` (start with 0). Used by the format's
 * checksum; exposed so that writers compute the same value. data NULL counts as no bytes: crc. */
SEAM_API uint32_t seam_crc32(uint32_t crc, const void* data, size_t size);


/* ===================================================================================================
 * Playback (GL-free, in seamless_runtime). Everything below works on caller-owned plain structs: no
 * allocation, no locks; one player per widget, used by one thread at a time.
 * =================================================================================================== */

/* The parameters of each kind and their ranges. seam_ease, the CPU path and the renderer clamp a seam_easing
 * filled by hand into them, whatever its bits: an unknown kind counts as linear; NaN counts as the value
 * given in brackets. */
typedef enum seam_easing_kind {
    SEAM_EASING_LINEAR = 0,       /* y = x (the zero-initialised easing) */
    SEAM_EASING_SMOOTHSTEP = 1,   /* y = x^2 (3 - 2x) */
    SEAM_EASING_CUBIC_BEZIER = 2, /* CSS cubic-bezier(params[0..3] = x1, y1, x2, y2): x1, x2 in [0, 1] (NaN 0),
                                     y1, y2 in [-8, 8] (NaN 0) */
    SEAM_EASING_SPRING = 3        /* damped spring: params[0] damping ratio in [0.05, 1] (1 = critical; NaN 1),
                                     params[1] angular frequency in radians per unit of progress, [1, 1000]
                                     (NaN 1); may overshoot 1 */
} seam_easing_kind;

typedef struct seam_easing {
    int32_t kind; /* seam_easing_kind */
    float params[4];
} seam_easing;

typedef enum seam_easing_preset {
    SEAM_EASE = 0,         /* cubic-bezier(0.25, 0.1, 0.25, 1) */
    SEAM_EASE_IN = 1,      /* cubic-bezier(0.42, 0, 1, 1) */
    SEAM_EASE_OUT = 2,     /* cubic-bezier(0, 0, 0.58, 1) */
    SEAM_EASE_IN_OUT = 3   /* cubic-bezier(0.42, 0, 0.58, 1) */
} seam_easing_preset;

SEAM_API seam_easing seam_easing_linear(void);
SEAM_API seam_easing seam_easing_smoothstep(void);
/* The parameters clamped to seam_easing_kind's ranges (x1 and x2 to [0, 1]: CSS's rule that the curve be a
 * function of x). */
SEAM_API seam_easing seam_easing_cubic_bezier(float x1, float y1, float x2, float y2);
/* An unknown preset gives linear. */
SEAM_API seam_easing seam_easing_from_preset(seam_easing_preset preset);
/* damping_ratio clamped to [0.05, 1], angular_frequency to [1, 1000] (NaN: 1 and 1). */
SEAM_API seam_easing seam_easing_spring(float damping_ratio, float angular_frequency);

/* The eased value of progress x (clamped to [0, 1]; NaN counts as 0, +inf as 1). ease(0) = 0 and ease(1) = 1 exactly for every kind.
 * For any bits in *easing (clamped as seam_easing_kind says) and any x, a finite value in [-8, 8] (a bezier
 * stays within the hull of 0, y1, y2 and 1; the spring within (-1, 3)). easing NULL: linear.
 * Cubic-bezier solves x(s) = x by Newton's method (8 steps) falling back to bisection (24 steps), the same
 * fixed-iteration algorithm the GLES vertex shader runs, so the CPU and GPU paths agree. */
SEAM_API float seam_ease(const seam_easing* easing, float x);

/* What one frame draws: global progress, stagger amount and easing. A player produces it; it can also be
 * filled by hand. Vertex i with stagger key k_i (see seam_stagger_keys) moves at local progress
 *   local_i = clamp((progress - stagger * k_i) / (1 - stagger), 0, 1),   t_i = ease(local_i)
 * and sits at flat_i * (1 - t_i) + target_i * t_i. stagger = 0 (or no keys) moves every vertex together. */
typedef struct seam_frame {
    float progress; /* [0, 1]; clamped, NaN and -inf count as 0, +inf as 1 */
    float stagger;  /* [0, 0.95]: the fraction of the duration over which vertex starts are spread; clamped, NaN
                       and -inf count as 0 (no stagger), +inf as 0.95 */
    seam_easing easing;
} seam_frame;

/* t_i of a vertex with stagger key `key` (0 when there are no keys). frame NULL: 0. */
SEAM_API float seam_frame_vertex_t(const seam_frame* frame, float key);

enum { SEAM_FORWARD = 1, SEAM_REVERSE = -1, SEAM_PAUSED = 0 };

/* A player: a caller-owned plain struct (put it in the widget). Read the fields freely; change them only
 * through the functions below. */
typedef struct seam_player {
    seam_easing easing;
    float duration;    /* seconds, > 0 */
    float progress;    /* [0, 1]: 0 = flat (image), 1 = target (mesh) */
    float stagger;     /* see seam_frame */
    int32_t direction; /* SEAM_FORWARD, SEAM_REVERSE or SEAM_PAUSED */
} seam_player;

/* easing NULL means linear. Starts paused at progress 0. A duration that is not > 0 (0, negative, NaN) takes
 * no time: the first seam_player_advance arrives. player NULL: nothing (as for every seam_player_* below;
 * seam_player_advance and seam_player_value then return 0, seam_player_frame the zero frame). */
SEAM_API void seam_player_init(seam_player* player, float duration_seconds, const seam_easing* easing);
/* Sets the stagger amount, clamped to [0, 0.95] (NaN gives 0). */
SEAM_API void seam_player_set_stagger(seam_player* player, float stagger);
/* Starts moving towards 1 (SEAM_FORWARD) or 0 (SEAM_REVERSE), from wherever the player is: reversing
 * mid-way continues from the current point, so the drawn shape does not jump. SEAM_PAUSED, or any other
 * value, stops. */
SEAM_API void seam_player_play(seam_player* player, int32_t direction);
/* Jumps to `progress` (clamped to [0, 1]; NaN gives 0); the direction is kept. */
SEAM_API void seam_player_seek(seam_player* player, float progress);
/* Moves by dt seconds (dt < 0 is treated as 0) in the current direction, stopping at the end. Returns 1
 * while the player is still moving after this step, 0 once it has reached the end of its direction (it
 * then pauses) or when it is paused. O(1); no allocation. */
SEAM_API int seam_player_advance(seam_player* player, float dt);
/* The eased value ease(progress), i.e. t of an unstaggered vertex. */
SEAM_API float seam_player_value(const seam_player* player);
SEAM_API seam_frame seam_player_frame(const seam_player* player);

/* ===================================================================================================
 * Stagger keys and the CPU path (GL-free, in seamless_runtime).
 * =================================================================================================== */

typedef enum seam_stagger_source {
    SEAM_STAGGER_HEIGHT = 1,   /* the target height towards the viewer (seam_info.view[2] . p), low rises first */
    SEAM_STAGGER_DISTANCE = 2, /* the target position's distance from seam_stagger_desc.point, near first */
    SEAM_STAGGER_FILE = 3      /* the file's STAG section (seam_asset_stagger_keys) */
} seam_stagger_source;

typedef struct seam_stagger_desc {
    int32_t source;   /* seam_stagger_source */
    float point[3];   /* SEAM_STAGGER_DISTANCE: mesh coordinates */
    int32_t invert;   /* nonzero: key = 1 - key (high first / far first) */
} seam_stagger_desc;

/* Writes vertex_count keys in [0, 1] into out_keys (caller-owned, vertex_count floats), normalised over
 * the asset (the smallest value gets 0, the largest 1; all 0 when every value is equal). Compute them once
 * per asset; they are what seam_interpolate and seam_renderer_create take. SEAM_ERROR_MISSING_SECTION
 * for SEAM_STAGGER_FILE on a file without STAG; SEAM_ERROR_INVALID_ARGUMENT for an unknown source, or asset,
 * desc or out_keys NULL. */
SEAM_API seam_result seam_stagger_keys(const seam_asset* asset, const seam_stagger_desc* desc, float* out_keys,
                                       seam_diagnostic* diagnostic);

/* The CPU path: writes vertex_count * 3 floats (x y z per vertex) into out_xyz for `frame`. keys: NULL
 * or vertex_count stagger keys. Without stagger the loop is one multiply-add pair per float over
 * contiguous arrays (vectorised by the compiler); with stagger it evaluates the easing per vertex.
 * No allocation. out_xyz must not overlap the asset. asset, frame or out_xyz NULL: nothing is written. */
SEAM_API void seam_interpolate(const seam_asset* asset, const seam_frame* frame, const float* keys, float* out_xyz);

/* The inner loop on raw arrays: out[i] = flat[i] * (1 - t) + target[i] * t for i < float_count. Any pointer
 * NULL: nothing is written. */
SEAM_API void seam_mix_positions(const float* flat, const float* target, size_t float_count, float t, float* out);

/* ===================================================================================================
 * Camera (GL-free, in seamless_runtime). Matrices are column-major float[16], as glUniformMatrix4fv
 * takes them; they map mesh coordinates to clip space.
 * =================================================================================================== */

/* How the image lies in mesh space: fitted once per asset from the flat positions and their UVs
 * (least squares, O(vertex_count)). The image's u, v and the height h are coordinates along axes[0..2]:
 * in a file with VIEW the rows of seam_info.view; in a file without, the unit mesh axes axis_u, axis_v and
 * axis_h, axis_h the one along which the flat state is thinnest (ties to seam_info.up_axis). */
typedef struct seam_image_fit {
    int32_t axis_u, axis_v, axis_h;  /* mesh axes: axes[0..2] without VIEW; with VIEW the nearest ones
                                        (axis_h as META's bits, axis_u the nearer of the other two to axes[0]) */
    double axes[3][3];               /* unit vectors in mesh space: u, v (the image plane) and h */
    double to_pixels[2][3];          /* pixel = to_pixels * (axes[0] . p, axes[1] . p, 1) */
    double pixels_per_unit;          /* sqrt |det| of the 2x2 part */
    double flat_height;              /* mean axes[2] . p of the flat positions */
    float bounds_min[3], bounds_max[3];
    uint32_t image_width, image_height;
} seam_image_fit;

/* asset or out NULL: SEAM_ERROR_INVALID_ARGUMENT. */
SEAM_API seam_result seam_image_fit_compute(const seam_asset* asset, seam_image_fit* out, seam_diagnostic* diagnostic);

typedef struct seam_camera_desc {
    float tilt;        /* radians about the image's horizontal axis; 0 = straight on, > 0 moves the eye towards the
                          image's top edge (the faces that face up in the image show, raised parts move down) */
    float zoom;        /* 1 (or 0) = the image fills the viewport; < 1 shows more */
    float aspect;      /* viewport width / height; 0 = the image's aspect */
    int32_t perspective; /* nonzero: perspective projection of vertical field of view fov_y, equal to the
                            orthographic one in the image plane (so t = 0 still shows the image) */
    float fov_y;       /* radians, perspective only; 0 = 0.6 */
} seam_camera_desc;

typedef struct seam_camera {
    float view_projection[16]; /* column-major, mesh -> clip */
    float light_dir[3];        /* unit, mesh space, towards the light (a key light left of the viewer) */
    float eye_dir[3];          /* unit, mesh space, towards the viewer */
} seam_camera;

/* O(1). UV00 holds texture coordinates (docs/format.md: texel k spans [k, k + 1] / size; the baker writes
 * a corner at OpenCV pixel-centre x as (x + 0.5) / W). With tilt 0, zoom 1, no perspective and the image's
 * aspect, a flat vertex with UV (u, v) lands exactly on clip (2 u - 1, 1 - 2 v), where the renderer samples
 * the texture at UV: the t = 0 frame is the image, pixel for pixel. With tilt 0 the eye looks along
 * -fit->axes[2] and clip x, y follow (axes[0] . p, axes[1] . p) through fit->to_pixels (for a file with VIEW:
 * the mesh seen along R, upright as R says). The depth range covers the mesh's bounds with a margin for
 * spring overshoot. desc NULL = all defaults. fit NULL: *out is the identity camera (view_projection the
 * identity, light_dir and eye_dir +z); out NULL: nothing. */
SEAM_API void seam_camera_make(const seam_image_fit* fit, const seam_camera_desc* desc, seam_camera* out);

/* O(1), no allocation. The largest zoom at which all 8 corners of the box [box_min, box_max] (mesh space;
 * both NULL: fit->bounds, the box of the flat and target positions together) project inside clip
 * [-1, 1] x [-1, 1] for seam_camera_make with desc (its tilt, aspect, perspective and fov_y; desc->zoom is
 * ignored; NULL = all defaults). Clip x and y scale with the zoom and w does not depend on it, so a corner
 * reaches the edge at the returned zoom. Capped at 65536 (a box at the view's centre, a point or a flat
 * box included, fits at any zoom); 1 for a non-finite box. A result < 1 widens the view. The camera's
 * centre stays the image's centre: the box is fitted about it, not re-centred. A box beyond fit->bounds
 * may leave the camera's depth range (seam_camera_make covers fit->bounds). To frame the mesh as it ends
 * (t = 1), pass the box of seam_asset_target_positions. fit NULL, or only one of box_min and box_max NULL: 1. */
SEAM_API float seam_camera_fit_zoom(const seam_image_fit* fit, const seam_camera_desc* desc, const float box_min[3],
                                    const float box_max[3]);

/* O(1), no allocation. The same box framed centred rather than about the image's centre: *zoom is the largest
 * zoom at which the box fits inside clip [-1, 1] x [-1, 1] once the camera at that zoom is moved by
 * seam_camera_pan(camera, pan[0], pan[1]), which puts the box's middle (in clip x and y) at the centre; it is
 * never below seam_camera_fit_zoom's. A non-finite box, or one reaching behind the eye, or fit NULL (or one
 * box pointer): zoom 1, pan 0. zoom or pan NULL: nothing is written. */
SEAM_API void seam_camera_fit_centred(const seam_image_fit* fit, const seam_camera_desc* desc, const float box_min[3],
                                      const float box_max[3], float* zoom, float pan[2]);

/* O(1). Moves camera's picture by (x, y) in normalised device coordinates: what drew at (u, v) draws at
 * (u + x, v + y), orthographic or perspective (an off-axis shift: depth, light and eye stay). camera NULL:
 * nothing. */
SEAM_API void seam_camera_pan(seam_camera* camera, float x, float y);

/* ===================================================================================================
 * GLES renderer (in seamless_runtime_gles: links libGLESv2; GLES 2.0 baseline, GLES 3 features when the
 * context has them). Every seam_renderer_* call needs the same current GL context on the calling thread.
 * GL state contract: see docs/runtime.md ("GL state").
 * =================================================================================================== */

enum {
    SEAM_RENDER_SMOOTH_NORMALS = 1u << 0, /* area-weighted vertex normals (default: flat per triangle) */
    SEAM_RENDER_NO_TEXTURE = 1u << 1,     /* ignore IMAG: the flat state uses base_color */
    SEAM_RENDER_NO_STATE_RESTORE = 1u << 2, /* skip the glGet queries and the restore (the host resets state) */
    SEAM_RENDER_FORCE_GLES2 = 1u << 3,      /* use the GLES 2.0 path even in a GLES 3 context (tests, old devices) */
    SEAM_RENDER_TINT_FROM_IMAGE = 1u << 4,  /* base colour = mean image colour inside the shape (needs IMAG) */
    SEAM_RENDER_ALPHA_BLEND = 1u << 5,      /* blend by the image's alpha (straight alpha: SRC_ALPHA,
                                               ONE_MINUS_SRC_ALPHA) for images with transparent edges */
    SEAM_RENDER_CROSSFADE = 1u << 6         /* an exact first frame: at progress 0 the embedded image is drawn as a
                                               quad over its rectangle, alone, so t = 0 is the image pixel for pixel
                                               whatever the matching; the quad fades out linearly over the first
                                               crossfade_span of progress while the mesh shows under it. Needs
                                               IMAG (without a texture the flag does nothing) */
};

typedef struct seam_renderer_options {
    const seam_allocator* allocator; /* for the renderer's own memory (creation only) */
    uint32_t flags;                  /* SEAM_RENDER_* */
    const float* stagger_keys;       /* NULL or vertex_count keys, uploaded at creation (copied) */
    float base_color[4];             /* lit mesh colour; all zero = (0.8, 0.8, 0.82, 1) */
    float ambient;                   /* [0, 1]; 0 = 0.25 */
    float crossfade_span;            /* SEAM_RENDER_CROSSFADE: progress at which the image has faded out, (0, 1];
                                        0 = 0.2 */
} seam_renderer_options;

typedef struct seam_renderer seam_renderer;

/* The most pixels an IMAG image may have for the renderer to decode it (4096 x 4096; 64 MiB as the RGBA8
 * texture): checked from the image's header, with META's size and GL_MAX_TEXTURE_SIZE, before any pixel is
 * allocated, so decoding and uploading it take at most about 16 bytes a pixel of it (docs/runtime.md,
 * "Memory"). */
#define SEAM_MAX_IMAGE_PIXELS 16777216u

/* Uploads the asset (positions, UVs, normals, keys clamped to [0, 1], indices; the IMAG image decoded with
 * stb_image as a texture) and compiles the program. The asset may be freed afterwards. The image's size is
 * read from its header before anything is decoded: SEAM_ERROR_IMAGE if it is not META's image_width x
 * image_height, has more than SEAM_MAX_IMAGE_PIXELS pixels, exceeds GL_MAX_TEXTURE_SIZE, or does not decode;
 * SEAM_ERROR_INVALID_ARGUMENT for an asset without triangles, or asset or out NULL; SEAM_ERROR_LIMIT for more
 * vertices than GL can take; SEAM_ERROR_GL with the info log if a shader fails, or if a GL call of its own fails
 * (errors the host left pending are cleared first, not reported as the renderer's). */
SEAM_API seam_result seam_renderer_create(const seam_asset* asset, const seam_renderer_options* options,
                                          seam_renderer** out, seam_diagnostic* diagnostic);

/* The IMAG image decoded by the host (a browser's or the platform's image decoder, from the bytes
 * seam_asset_image gives): width * height RGBA8 texels, straight (not premultiplied) alpha, rows top first,
 * no padding between them. */
typedef struct seam_image_pixels {
    const uint8_t* rgba;
    uint32_t width, height;
} seam_image_pixels;

/* seam_renderer_create, with the texture uploaded from `pixels` (read during the call, not kept) instead of
 * IMAG decoded by stb_image. pixels NULL: exactly seam_renderer_create. Their size is checked as a decoded
 * image's header is: SEAM_ERROR_IMAGE if it is not META's image_width x image_height, has more than
 * SEAM_MAX_IMAGE_PIXELS pixels or exceeds GL_MAX_TEXTURE_SIZE. With SEAM_RENDER_NO_TEXTURE they are ignored.
 * SEAM_ERROR_INVALID_ARGUMENT for pixels->rgba NULL or an asset without IMAG; otherwise as seam_renderer_create.
 * A runtime built with SEAM_NO_IMAGE_DECODER defined (the web build: stb_image left out) decodes nothing:
 * there, creating a textured renderer of an asset with IMAG needs this call, and seam_renderer_create
 * returns SEAM_ERROR_IMAGE for it (SEAM_RENDER_NO_TEXTURE still works). */
SEAM_API seam_result seam_renderer_create_with_pixels(const seam_asset* asset, const seam_renderer_options* options,
                                                      const seam_image_pixels* pixels, seam_renderer** out,
                                                      seam_diagnostic* diagnostic);
/* Deletes the GL objects and frees the renderer; NULL is allowed. */
SEAM_API void seam_renderer_destroy(seam_renderer* renderer);
/* Draws one frame into the bound framebuffer and viewport (depth test on; the caller clears). Per frame:
 * a few uniforms and one draw call (two during a SEAM_RENDER_CROSSFADE fade), no per-vertex CPU work, no
 * allocation. A NaN or infinite progress or stagger gives the frame seam_frame promises for its clamp. Returns SEAM_OK; it does not
 * call glGetError (a synchronisation point on some drivers): check errors in the host's own debug path.
 * renderer, frame or camera NULL: SEAM_ERROR_INVALID_ARGUMENT, nothing drawn. */
SEAM_API seam_result seam_renderer_draw(seam_renderer* renderer, const seam_frame* frame, const seam_camera* camera);
/* GLES 3 only, with a complete framebuffer bound (SEAM_ERROR_GL otherwise): runs the vertex stage with transform feedback and writes the
 * positions it computes for `frame` into out_xyz (vertex_count * 3 floats, per asset vertex; in flat-normal
 * mode a vertex used by no triangle is left unwritten). For tests and debugging; allocates a GL buffer.
 * renderer, frame or out_xyz NULL: SEAM_ERROR_INVALID_ARGUMENT. */
SEAM_API seam_result seam_renderer_capture_positions(seam_renderer* renderer, const seam_frame* frame, float* out_xyz);
/* 3 when the renderer uses GLES 3 features (VAO, 32-bit indices, transform feedback), else 2; 0 for NULL. */
SEAM_API int seam_renderer_gles_version(const seam_renderer* renderer);
/* The lit mesh's colour, RGBA in [0, 1]: base_color (or its default), or with SEAM_RENDER_TINT_FROM_IMAGE
 * the image's mean inside the shape. A host can pick a background that contrasts with it. renderer NULL:
 * (0, 0, 0, 0); out_rgba NULL: nothing. */
SEAM_API void seam_renderer_mesh_color(const seam_renderer* renderer, float out_rgba[4]);

#ifdef __cplusplus
}
#endif

#endif /* SEAMLESS_H */
