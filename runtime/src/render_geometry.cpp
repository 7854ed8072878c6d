// render_geometry.cpp: see render_geometry.h. No GL calls, no allocation.
#include "render_geometry.h"

#include "diagnostic.h"
#include "frame_rules.h"
#include "view_axes.h"

#include <cmath>
#include <cstddef>
#include <cstring>

namespace seam_runtime {

namespace {

// A zero-length v (a degenerate triangle) becomes `fallback`, the direction towards the viewer.
void normalize3(float v[3], const float fallback[3]) {
    const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 1e-20f) {
        v[0] /= len, v[1] /= len, v[2] /= len;
    } else {
        memcpy(v, fallback, sizeof(float) * 3);
    }
}

// Unnormalised face normal (twice the area) of target triangle (a, b, c).
void face_normal(const float* p, uint32_t a, uint32_t b, uint32_t c, float n[3]) {
    const float* pa = p + static_cast<size_t>(a) * 3;
    const float* pb = p + static_cast<size_t>(b) * 3;
    const float* pc = p + static_cast<size_t>(c) * 3;
    const float u[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    const float v[3] = {pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]};
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
}

void fill_vertex(RenderVertex* v, const float* flat, const float* target, const float* uvs, const float* keys, uint32_t i) {
    memcpy(v->flat, flat + static_cast<size_t>(i) * 3, sizeof v->flat);
    memcpy(v->target, target + static_cast<size_t>(i) * 3, sizeof v->target);
    memcpy(v->uv, uvs + static_cast<size_t>(i) * 2, sizeof v->uv);
    v->key = keys ? clamp_unit(keys[i]) : 0.0f;
}

}  // namespace

seam_result plan_render_geometry(const seam_info& info, bool smooth, bool have_32_bit_indices, RenderPlan* plan,
                                 seam_diagnostic* diagnostic) {
    memset(plan, 0, sizeof *plan);
    const uint64_t m = info.vertex_count, triangles = info.triangle_count;
    if (triangles == 0)
        return fail(diagnostic, SEAM_ERROR_INVALID_ARGUMENT, "renderer: the asset has no triangles (TRIS is empty)");
    // 64-bit sizes: 3 * 2^25 render vertices of 48 bytes stays far below 2^63.
    const uint64_t render_vertices = smooth ? m : 3 * triangles;
    const uint64_t vertex_bytes = render_vertices * sizeof(RenderVertex);
    if (render_vertices > 0x7fffffffull || vertex_bytes > static_cast<uint64_t>(PTRDIFF_MAX) || vertex_bytes > SIZE_MAX)
        return fail(diagnostic, SEAM_ERROR_LIMIT, "renderer: %llu render vertices exceed what GL can take",
                    static_cast<unsigned long long>(render_vertices));
    const bool wide = smooth && m > 65536;
    if (wide && !have_32_bit_indices)
        return fail(diagnostic, SEAM_ERROR_LIMIT,
                    "renderer: %u vertices need 32-bit indices (GLES 3 or GL_OES_element_index_uint)", info.vertex_count);
    plan->smooth = smooth;
    plan->wide_indices = wide;
    plan->render_vertices = static_cast<uint32_t>(render_vertices);
    plan->index_count = smooth ? static_cast<uint32_t>(3 * triangles) : 0;
    plan->vertex_bytes = vertex_bytes;
    plan->index_bytes = static_cast<uint64_t>(plan->index_count) * (wide ? 4 : 2);
    return SEAM_OK;
}

void build_render_vertices(const seam_asset* asset, const float* keys, const RenderPlan& plan, RenderVertex* vertices,
                           uint32_t* source_vertex, float* normal_scratch) {
    seam_info info;
    seam_asset_get_info(asset, &info);
    const float* flat = seam_asset_flat_positions(asset);
    const float* target = seam_asset_target_positions(asset);
    const float* uvs = seam_asset_uvs(asset);
    const uint32_t* indices = seam_asset_indices(asset);
    const uint32_t m = info.vertex_count, triangles = info.triangle_count;
    const float towards_viewer[3] = {static_cast<float>(info.view[2][0]), static_cast<float>(info.view[2][1]),
                                     static_cast<float>(info.view[2][2])};
    if (plan.smooth) {
        memset(normal_scratch, 0, sizeof(float) * 3 * static_cast<size_t>(m));
        for (uint32_t t = 0; t < triangles; ++t) {
            float n[3];
            face_normal(target, indices[t * 3], indices[t * 3 + 1], indices[t * 3 + 2], n);
            for (int k = 0; k < 3; ++k)
                for (int a = 0; a < 3; ++a) normal_scratch[static_cast<size_t>(indices[t * 3 + k]) * 3 + a] += n[a];
        }
        for (uint32_t i = 0; i < m; ++i) {
            fill_vertex(&vertices[i], flat, target, uvs, keys, i);
            memcpy(vertices[i].normal, normal_scratch + static_cast<size_t>(i) * 3, sizeof vertices[i].normal);
            normalize3(vertices[i].normal, towards_viewer);
        }
        return;
    }
    for (uint32_t t = 0; t < triangles; ++t) {
        float n[3];
        face_normal(target, indices[t * 3], indices[t * 3 + 1], indices[t * 3 + 2], n);
        normalize3(n, towards_viewer);
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = indices[t * 3 + k];
            RenderVertex* v = &vertices[static_cast<size_t>(t) * 3 + k];
            fill_vertex(v, flat, target, uvs, keys, i);
            memcpy(v->normal, n, sizeof v->normal);
            source_vertex[static_cast<size_t>(t) * 3 + k] = i;
        }
    }
}

void build_render_indices(const seam_asset* asset, const RenderPlan& plan, void* out) {
    const uint32_t* indices = seam_asset_indices(asset);
    if (plan.wide_indices) {
        memcpy(out, indices, static_cast<size_t>(plan.index_bytes));
        return;
    }
    uint16_t* narrow = static_cast<uint16_t*>(out);
    for (uint32_t i = 0; i < plan.index_count; ++i) narrow[i] = static_cast<uint16_t>(indices[i]);
}

seam_result check_image_size(const seam_info& info, int header_width, int header_height, int max_texture_size,
                             seam_diagnostic* diagnostic) {
    if (header_width < 1 || header_height < 1 || static_cast<uint32_t>(header_width) != info.image_width ||
        static_cast<uint32_t>(header_height) != info.image_height)
        return fail(diagnostic, SEAM_ERROR_IMAGE, "IMAG section: the image is %dx%d but META says %ux%u", header_width,
                    header_height, info.image_width, info.image_height);
    if (header_width > max_texture_size || header_height > max_texture_size)
        return fail(diagnostic, SEAM_ERROR_IMAGE, "IMAG section: %dx%d exceeds GL_MAX_TEXTURE_SIZE %d", header_width,
                    header_height, max_texture_size);
    const unsigned long long pixels =
        static_cast<unsigned long long>(header_width) * static_cast<unsigned long long>(header_height);
    if (pixels > SEAM_MAX_IMAGE_PIXELS)
        return fail(diagnostic, SEAM_ERROR_IMAGE,
                    "IMAG section: %dx%d is %llu pixels, above the renderer's limit of %u (SEAM_MAX_IMAGE_PIXELS)",
                    header_width, header_height, pixels, SEAM_MAX_IMAGE_PIXELS);
    return SEAM_OK;
}

bool mean_image_colour(const seam_asset* asset, const unsigned char* rgba, int w, int h, float rgb[3]) {
    seam_info info;
    seam_asset_get_info(asset, &info);
    const float* uvs = seam_asset_uvs(asset);
    const uint32_t* indices = seam_asset_indices(asset);
    // At the UV centroids: inside the shape, away from the anti-aliased outline; triangles degenerate in the
    // image weigh nothing.
    double sum[3] = {0, 0, 0}, weight = 0;
    for (uint32_t t = 0; t < info.triangle_count; ++t) {
        const float* a = uvs + static_cast<size_t>(indices[t * 3]) * 2;
        const float* b = uvs + static_cast<size_t>(indices[t * 3 + 1]) * 2;
        const float* c = uvs + static_cast<size_t>(indices[t * 3 + 2]) * 2;
        const double area = std::fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) * 0.5;
        if (!(area > 0)) continue;
        int x = static_cast<int>((a[0] + b[0] + c[0]) / 3.0f * static_cast<float>(w));
        int y = static_cast<int>((a[1] + b[1] + c[1]) / 3.0f * static_cast<float>(h));
        x = x < 0 ? 0 : (x >= w ? w - 1 : x);
        y = y < 0 ? 0 : (y >= h ? h - 1 : y);
        const unsigned char* texel = rgba + (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4;
        for (int k = 0; k < 3; ++k) sum[k] += area * texel[k];
        weight += area;
    }
    if (!(weight > 0)) return false;
    for (int k = 0; k < 3; ++k) rgb[k] = static_cast<float>(sum[k] / (255.0 * weight));
    return true;
}

void image_quad_corners(const seam_image_fit& fit, float corners[4][3]) {
    // Invert pixel = to_pixels * (u, v, 1) at the image's corners (UV x size).
    const double a = fit.to_pixels[0][0], b = fit.to_pixels[0][1], c = fit.to_pixels[0][2];
    const double d = fit.to_pixels[1][0], e = fit.to_pixels[1][1], f = fit.to_pixels[1][2];
    const double det = a * e - b * d;
    const double w = fit.image_width, h = fit.image_height;
    const double pixels[4][2] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    for (int k = 0; k < 4; ++k) {
        const double px = pixels[k][0] - c, py = pixels[k][1] - f;
        const double along[3] = {det != 0 ? (e * px - b * py) / det : 0, det != 0 ? (a * py - d * px) / det : 0,
                                 fit.flat_height};  // u, v, h
        double p[3];
        axes_combine(fit.axes, along, 3, p);
        for (int j = 0; j < 3; ++j) corners[k][j] = static_cast<float>(p[j]);
    }
}

float crossfade_opacity(float progress, float span) {
    const float s = span > 0.0f ? clamp_unit(span) : kDefaultCrossfadeSpan;
    return 1.0f - clamp_unit(clamp_unit(progress) / s);
}

void viewer_position(const seam_camera& camera, float viewer[4]) {
    const float* m = camera.view_projection;  // column-major: row r, column c at m[c * 4 + r]
    const int rows[3] = {0, 1, 3};             // clip x, y, w
    double eye[4];                             // the null vector of those rows: signed 3x3 minors
    double largest = 0;
    for (int skip = 0; skip < 4; ++skip) {
        double a[3][3];
        for (int r = 0; r < 3; ++r)
            for (int c = 0, k = 0; c < 4; ++c)
                if (c != skip) a[r][k++] = m[c * 4 + rows[r]];
        const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
        eye[skip] = skip & 1 ? -det : det;
        largest = std::fmax(largest, std::fabs(eye[skip]));
    }
    const bool perspective = m[3] != 0 || m[7] != 0 || m[11] != 0;
    if (perspective && std::fabs(eye[3]) > 1e-9 * largest) {
        for (int i = 0; i < 3; ++i) viewer[i] = static_cast<float>(eye[i] / eye[3]);
        viewer[3] = 1;
    } else {
        memcpy(viewer, camera.eye_dir, sizeof camera.eye_dir);
        viewer[3] = 0;
    }
}

}  // namespace seam_runtime
