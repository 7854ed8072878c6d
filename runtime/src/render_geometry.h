// render_geometry.h: the GL-free half of seam_renderer_create (gles_renderer.cpp), in named steps that the
// tests call on their own: the rules an asset must meet to be drawn, the CPU-side building of the
// interleaved vertices and indices, the embedded image's size rules, the tint, and the cross-fade quad; and
// the viewer's position that seam_renderer_draw gives the shader.
#ifndef SEAMLESS_RENDER_GEOMETRY_H
#define SEAMLESS_RENDER_GEOMETRY_H

#include "seamless/seamless.h"

#include <cstdint>

namespace seam_runtime {

// Interleaved render vertex: flat xyz, target xyz, normal xyz, uv, key.
struct RenderVertex {
    float flat[3], target[3], normal[3], uv[2], key;
};
static_assert(sizeof(RenderVertex) == 48, "tightly packed");

// What the upload needs, decided from the asset before anything is allocated.
struct RenderPlan {
    bool smooth;               // SEAM_RENDER_SMOOTH_NORMALS: one render vertex per asset vertex, indexed
    bool wide_indices;         // 32-bit indices (smooth and more than 65,536 vertices)
    uint32_t render_vertices;  // asset vertices (smooth), or 3 per triangle (flat normals, not indexed)
    uint32_t index_count;      // 3 per triangle when smooth, else 0
    uint64_t vertex_bytes;     // render_vertices * sizeof(RenderVertex)
    uint64_t index_bytes;      // index_count * (2 or 4)
};

// The drawing rules: at least one triangle; a render vertex count and byte sizes that GL's GLsizei and
// GLsizeiptr hold; 32-bit indices only where `have_32_bit_indices` (GLES 3 or GL_OES_element_index_uint).
// SEAM_ERROR_INVALID_ARGUMENT (no triangles) or SEAM_ERROR_LIMIT with a message.
seam_result plan_render_geometry(const seam_info& info, bool smooth, bool have_32_bit_indices, RenderPlan* plan,
                                 seam_diagnostic* diagnostic);

// Fills plan.render_vertices vertices (and, with flat normals, source_vertex: the asset vertex of each render
// vertex; NULL when smooth). Normals are the target's: per triangle, or area-weighted per vertex, summed in
// normal_scratch (3 * vertex_count floats, smooth only); a zero one (no area) faces the viewer,
// seam_info.view's row 2. keys: NULL or vertex_count stagger keys, clamped to
// [0, 1] (NaN to 0, frame_rules.h) so that the shader only ever sees finite keys.
void build_render_vertices(const seam_asset* asset, const float* keys, const RenderPlan& plan, RenderVertex* vertices,
                           uint32_t* source_vertex, float* normal_scratch);

// Fills plan.index_count indices of 2 or 4 bytes (smooth only).
void build_render_indices(const seam_asset* asset, const RenderPlan& plan, void* indices);

// The embedded image's rules, checked from its header before it is decoded: it must be the size META says
// (image_width x image_height), fit the GL texture limit and have at most SEAM_MAX_IMAGE_PIXELS pixels.
// SEAM_ERROR_IMAGE with a message otherwise.
seam_result check_image_size(const seam_info& info, int header_width, int header_height, int max_texture_size,
                             seam_diagnostic* diagnostic);

// SEAM_RENDER_TINT_FROM_IMAGE: the area-weighted mean colour (RGB in [0, 1]) of the RGBA8 image at the
// triangles' UV centroids; false (rgb untouched) when no triangle has area in the image.
bool mean_image_colour(const seam_asset* asset, const unsigned char* rgba, int width, int height, float rgb[3]);

// SEAM_RENDER_CROSSFADE: the image's rectangle in mesh space, on the flat state's plane, as the camera's
// image fit places it: corners with UV (0, 0), (1, 0), (1, 1), (0, 1), in that order, 3 floats each.
void image_quad_corners(const seam_image_fit& fit, float corners[4][3]);

// SEAM_RENDER_CROSSFADE: the image quad's opacity at `progress`: 1 at 0, falling linearly to 0 at `span`
// (progress and span clamped to [0, 1]; NaN progress counts as 0; span 0 means kDefaultCrossfadeSpan).
float crossfade_opacity(float progress, float span);
constexpr float kDefaultCrossfadeSpan = 0.2f;

// Two-sided lighting (seam_renderer_draw): the viewer in mesh space as a homogeneous point (x, y, z, w),
// so that (x, y, z) - w p points towards it from mesh point p; the fragment shader turns a normal that faces
// away from it around. Perspective (the matrix's w row depends on the position): the eye, the point the
// matrix maps to clip x = y = w = 0, with w = 1. Orthographic (that row is (0, 0, 0, c)), or a matrix with no
// such point: w = 0 and (x, y, z) = camera.eye_dir.
void viewer_position(const seam_camera& camera, float viewer[4]);

}  // namespace seam_runtime

#endif
