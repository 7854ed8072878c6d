// camera.cpp: the image fit and the camera helper of seamless.h. Double precision inside; O(vertex_count)
// for the fit (once per asset), O(1) for a camera.
#include "seamless/seamless.h"
#include "seamless/seam_format.h"
#include "diagnostic.h"
#include "view_axes.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace {

struct Mat4 {
    double m[4][4];  // row-major while composing
};

Mat4 identity() {
    Mat4 r;
    memset(&r, 0, sizeof r);
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1.0;
    return r;
}

Mat4 mul(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

void apply(const Mat4& a, const double p[3], double out[4]) {
    for (int i = 0; i < 4; ++i) out[i] = a.m[i][0] * p[0] + a.m[i][1] * p[1] + a.m[i][2] * p[2] + a.m[i][3];
}

// Solves the 3x3 system a x = b by Cramer's rule; false when singular.
bool solve3(const double a[3][3], const double b[3], double x[3]) {
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    double scale = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) scale = fmax(scale, fabs(a[i][j]));
    if (!(fabs(det) > 1e-12 * scale * scale * scale)) return false;
    for (int c = 0; c < 3; ++c) {
        double m[3][3];
        memcpy(m, a, sizeof m);
        for (int r = 0; r < 3; ++r) m[r][c] = b[r];
        x[c] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) /
               det;
    }
    return true;
}

// Corner k (0..7; bit a picks the maximum along axis a) of the fit's bounds.
void bounds_corner(const seam_image_fit* fit, int k, double p[3]) {
    for (int a = 0; a < 3; ++a) p[a] = (k >> a) & 1 ? fit->bounds_max[a] : fit->bounds_min[a];
}

// The camera of seam_camera_make in double: view_projection (row-major) and the tilt's cosine and sine.
struct CameraFrame {
    Mat4 view_projection;
    double cos_tilt, sin_tilt;
};

CameraFrame camera_frame(const seam_image_fit* fit, const seam_camera_desc& d) {
    const double W = fit->image_width, H = fit->image_height;
    const double zoom = d.zoom > 0 ? d.zoom : 1.0;
    const double image_aspect = W / H, aspect = d.aspect > 0 ? d.aspect : image_aspect;
    const double ax = aspect > image_aspect ? image_aspect / aspect : 1.0;
    const double ay = aspect > image_aspect ? 1.0 : aspect / image_aspect;
    const double ppu = fit->pixels_per_unit;

    // mesh -> pixel space (X right, Y down, Z = height in pixels towards the viewer): the fit's to_pixels of
    // the coordinates along axes[0] and axes[1], and ppu times the one along axes[2] from the flat height.
    Mat4 to_pixels;
    memset(&to_pixels, 0, sizeof to_pixels);
    for (int r = 0; r < 2; ++r) {
        seam_runtime::axes_combine(fit->axes, fit->to_pixels[r], 2, to_pixels.m[r]);
        to_pixels.m[r][3] = fit->to_pixels[r][2];
    }
    for (int j = 0; j < 3; ++j) to_pixels.m[2][j] = ppu * fit->axes[2][j];
    to_pixels.m[2][3] = -ppu * fit->flat_height;
    to_pixels.m[3][3] = 1;

    Mat4 centre = identity();
    // UV x size are texture coordinates in pixels (texel k spans [k, k + 1], docs/format.md UV00), so
    // the image's pixel space maps onto the viewport with no half-pixel shift.
    centre.m[0][3] = -W / 2;
    centre.m[1][3] = -H / 2;  // the rotation axis lies in the image plane (flat height), so that a
                                   // perspective view matches the orthographic one there
    const double c = cos(d.tilt), s = sin(d.tilt);
    Mat4 rotate = identity();
    rotate.m[1][1] = c, rotate.m[1][2] = s;
    rotate.m[2][1] = -s, rotate.m[2][2] = c;
    const Mat4 view = mul(rotate, mul(centre, to_pixels));

    // Depth extent of the bounds after the rotation, with a margin for spring overshoot.
    double zr = 0;
    for (int k = 0; k < 8; ++k) {
        double p[3], q[4];
        bounds_corner(fit, k, p);
        apply(view, p, q);
        zr = fmax(zr, fabs(q[2]));
    }
    zr = fmax(zr * 1.5 + 1.0, 1.0);

    Mat4 proj;
    memset(&proj, 0, sizeof proj);
    proj.m[0][0] = 2.0 / W * zoom * ax;
    proj.m[1][1] = -2.0 / H * zoom * ay;
    if (!d.perspective) {
        proj.m[2][2] = -1.0 / zr;
        proj.m[3][3] = 1.0;
    } else {
        const double fov = d.fov_y > 0 ? d.fov_y : 0.6;
        // Distance so that the image plane (Z' = 0 untilted) appears as in the orthographic view.
        double D = (H / 2) / tan(fov / 2);
        if (D < zr * 1.05) D = zr * 1.05;
        const double n = D - zr, f = D + zr;
        // w = (D - Z') / D; z_clip = ((f + n) / (f - n) * (D - Z') - 2 f n / (f - n)) / D
        proj.m[3][2] = -1.0 / D;
        proj.m[3][3] = 1.0;
        proj.m[2][2] = -(f + n) / (f - n) / D;
        proj.m[2][3] = ((f + n) / (f - n) * D - 2 * f * n / (f - n)) / D;
    }
    return {mul(proj, view), c, s};
}

// seam_camera_fit_zoom's result for bounds that no zoom would push out of the viewport.
constexpr double kMaxFitZoom = 65536;

// The normalised device x, y range [lo, hi] of the 8 corners of the box (both NULL: fit->bounds) under
// seam_camera_make's camera for desc at zoom 1; false for a non-finite box or one at or behind the eye.
// Clip x and y scale with the zoom and w does not depend on it, so at zoom z the range is z [lo, hi].
bool box_at_zoom_one(const seam_image_fit* fit, const seam_camera_desc* desc, const float box_min[3], const float box_max[3],
                     double lo[2], double hi[2]) {
    if (!fit || !box_min != !box_max) return false;  // a caller's bug: no box to fit
    seam_image_fit box = *fit;  // the corners below are box's bounds
    if (box_min) {
        memcpy(box.bounds_min, box_min, sizeof box.bounds_min);
        memcpy(box.bounds_max, box_max, sizeof box.bounds_max);
    }
    seam_camera_desc d;
    memset(&d, 0, sizeof d);
    if (desc) d = *desc;
    d.zoom = 1;
    const Mat4 vp = camera_frame(fit, d).view_projection;
    for (int k = 0; k < 8; ++k) {
        double p[3], q[4];
        bounds_corner(&box, k, p);
        apply(vp, p, q);
        if (!(q[3] > 0)) return false;  // at or behind the eye (a box beyond fit->bounds), or not finite
        const double xy[2] = {q[0] / q[3], q[1] / q[3]};
        for (int a = 0; a < 2; ++a) {
            if (!(fabs(xy[a]) <= DBL_MAX)) return false;  // non-finite bounds (not a seam_image_fit_compute fit)
            lo[a] = k == 0 ? xy[a] : fmin(lo[a], xy[a]);
            hi[a] = k == 0 ? xy[a] : fmax(hi[a], xy[a]);
        }
    }
    return true;
}

// The largest zoom at which `reach` (a normalised coordinate at zoom 1) stays within 1, kMaxFitZoom for
// (nearly) none.
float zoom_for_reach(double reach) {
    if (!(reach * kMaxFitZoom > 1)) return static_cast<float>(kMaxFitZoom);
    float zoom = static_cast<float>(1 / reach);
    if (static_cast<double>(zoom) * reach > 1) zoom = nextafterf(zoom, 0.0f);  // rounded up: step inside
    return zoom;
}

// The fit's axes. With VIEW: R's rows. Without: unit mesh axes, the height the one along which the flat
// state is thinnest (it is planar), ties to the baker's up axis. In double: a float extent of a mesh near
// FLT_MAX overflows.
void choose_fit_axes(const seam_info& info, const float* flat, seam_image_fit* out) {
    if (info.has_view) {
        memcpy(out->axes, info.view, sizeof out->axes);
        const int h = seam_nearest_axis(info.view[2]), a = h == 0 ? 1 : 0, b = h == 2 ? 1 : 2;
        out->axis_h = h;
        out->axis_u = fabs(info.view[0][b]) > fabs(info.view[0][a]) ? b : a;
        out->axis_v = out->axis_u == a ? b : a;
        return;
    }
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = flat[a];
    for (uint32_t i = 0; i < info.vertex_count; ++i)
        for (int a = 0; a < 3; ++a) {
            lo[a] = fmin(lo[a], flat[i * 3 + a]);
            hi[a] = fmax(hi[a], flat[i * 3 + a]);
        }
    int h = info.up_axis;
    for (int a = 0; a < 3; ++a)
        if (hi[a] - lo[a] < hi[h] - lo[h]) h = a;
    out->axis_h = h;
    out->axis_u = h == 0 ? 1 : 0;
    out->axis_v = h == 2 ? 1 : 2;
    out->axes[0][out->axis_u] = out->axes[1][out->axis_v] = out->axes[2][h] = 1.0;
}

// out->to_pixels: least squares pixel = A (u, v, 1) over the vertices, with (u, v) along the fit's first
// two axes and lo/hi the flat state's box along them; out->pixels_per_unit, and out->flat_height, the
// mean height.
void fit_pixels(const seam_info& info, const float* flat, const float* uv, const double lo[3], const double hi[3],
                seam_image_fit* out) {
    const uint32_t m = info.vertex_count;
    const double (*axes)[3] = out->axes;
    // In coordinates centred on the flat box and
    // scaled by its larger side, so that the singularity test is relative at any mesh scale (a 1e-9 cube
    // and a 1e30 one fit as a unit one does).
    const double mid_u = 0.5 * (lo[0] + hi[0]), mid_v = 0.5 * (lo[1] + hi[1]);
    const double side = fmax(hi[0] - lo[0], hi[1] - lo[1]), unit = side > 0 ? side : 1.0;
    double ata[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, atx[3] = {0, 0, 0}, aty[3] = {0, 0, 0};
    double height_sum = 0;
    for (uint32_t i = 0; i < m; ++i) {
        const float* p = flat + i * 3;
        const double row[3] = {(seam_runtime::axis_dot(axes[0], p) - mid_u) / unit,
                               (seam_runtime::axis_dot(axes[1], p) - mid_v) / unit, 1.0};
        const double px = static_cast<double>(uv[i * 2]) * info.image_width;
        const double py = static_cast<double>(uv[i * 2 + 1]) * info.image_height;
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) ata[r][c] += row[r] * row[c];
            atx[r] += row[r] * px;
            aty[r] += row[r] * py;
        }
        height_sum += seam_runtime::axis_dot(axes[2], p);
    }
    out->flat_height = height_sum / m;
    double cx[3], cy[3];
    if (solve3(ata, atx, cx) && solve3(ata, aty, cy)) {
        // Back from the centred, scaled coordinates to the mesh's.
        double* const both[2] = {cx, cy};
        for (double* c : both) {
            c[0] /= unit, c[1] /= unit;
            c[2] -= c[0] * mid_u + c[1] * mid_v;
        }
    } else {
        // Degenerate (collinear UVs or positions): map the flat bounds onto the image, y flipped; a
        // side of zero length takes the other's.
        const double w = hi[0] - lo[0] > 0 ? hi[0] - lo[0] : unit, hh = hi[1] - lo[1] > 0 ? hi[1] - lo[1] : unit;
        cx[0] = info.image_width / w, cx[1] = 0, cx[2] = -lo[0] * cx[0];
        cy[0] = 0, cy[1] = -(info.image_height / hh), cy[2] = info.image_height - lo[1] * cy[1];
    }
    for (int c = 0; c < 3; ++c) {
        out->to_pixels[0][c] = cx[c];
        out->to_pixels[1][c] = cy[c];
    }
    out->pixels_per_unit = sqrt(fabs(cx[0] * cy[1] - cx[1] * cy[0]));
    if (!(out->pixels_per_unit > 0)) out->pixels_per_unit = 1;
}

}  // namespace

extern "C" {

seam_result seam_image_fit_compute(const seam_asset* asset, seam_image_fit* out, seam_diagnostic* diagnostic) {
    if (!asset) return seam_runtime::null_argument(diagnostic, "seam_image_fit_compute", "asset");
    if (!out) return seam_runtime::null_argument(diagnostic, "seam_image_fit_compute", "out");
    seam_info info;
    seam_asset_get_info(asset, &info);
    memset(out, 0, sizeof *out);
    const float* flat = seam_asset_flat_positions(asset);
    const float* uv = seam_asset_uvs(asset);
    const uint32_t m = info.vertex_count;
    out->image_width = info.image_width;
    out->image_height = info.image_height;
    memcpy(out->bounds_min, info.bounds_min, sizeof out->bounds_min);
    memcpy(out->bounds_max, info.bounds_max, sizeof out->bounds_max);

    choose_fit_axes(info, flat, out);
    // The flat state's box in the coordinates along the axes (u, v, h).
    double lo[3], hi[3];
    const double (*axes)[3] = out->axes;
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = seam_runtime::axis_dot(axes[k], flat);
    for (uint32_t i = 0; i < m; ++i)
        for (int k = 0; k < 3; ++k) {
            const double c = seam_runtime::axis_dot(axes[k], flat + i * 3);
            lo[k] = fmin(lo[k], c);
            hi[k] = fmax(hi[k], c);
        }

    fit_pixels(info, flat, uv, lo, hi, out);
    return SEAM_OK;
}

void seam_camera_make(const seam_image_fit* fit, const seam_camera_desc* desc, seam_camera* out) {
    if (!out) return;
    if (!fit) {  // a caller's bug: the identity camera
        memset(out, 0, sizeof *out);
        for (int i = 0; i < 4; ++i) out->view_projection[i * 5] = 1.0f;
        out->light_dir[2] = out->eye_dir[2] = 1.0f;
        return;
    }
    seam_camera_desc d;
    memset(&d, 0, sizeof d);
    if (desc) d = *desc;
    const CameraFrame frame = camera_frame(fit, d);
    const Mat4& vp = frame.view_projection;
    const double c = frame.cos_tilt, s = frame.sin_tilt;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) out->view_projection[col * 4 + row] = static_cast<float>(vp.m[row][col]);

    // Directions: from the rotated frame back to pixel space, then to mesh space.
    const double a00 = fit->to_pixels[0][0], a01 = fit->to_pixels[0][1], a10 = fit->to_pixels[1][0], a11 = fit->to_pixels[1][1];
    const double det = a00 * a11 - a01 * a10;
    struct Local {
        static void to_mesh(const seam_image_fit* f, double det, double a00, double a01, double a10, double a11, double c,
                            double s, const double rotated[3], float out3[3]) {
            const double X = rotated[0], Y = rotated[1] * c - rotated[2] * s, Z = rotated[1] * s + rotated[2] * c;
            double along[3] = {0, 0, Z / f->pixels_per_unit};  // u, v, h
            if (det != 0) {
                along[0] = (a11 * X - a01 * Y) / det;
                along[1] = (-a10 * X + a00 * Y) / det;
            }
            double m[3];
            seam_runtime::axes_combine(f->axes, along, 3, m);
            const double len = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
            for (int i = 0; i < 3; ++i) out3[i] = static_cast<float>(len > 0 ? m[i] / len : f->axes[2][i]);
        }
    };
    const double eye[3] = {0, 0, 1}, light[3] = {-0.35, 0.15, 1.0};  // view space: left of and near the eye
    Local::to_mesh(fit, det, a00, a01, a10, a11, c, s, eye, out->eye_dir);
    Local::to_mesh(fit, det, a00, a01, a10, a11, c, s, light, out->light_dir);
}

float seam_camera_fit_zoom(const seam_image_fit* fit, const seam_camera_desc* desc, const float box_min[3],
                           const float box_max[3]) {
    double lo[2], hi[2];
    if (!box_at_zoom_one(fit, desc, box_min, box_max, lo, hi)) return 1.0f;
    double reach = 0;  // the largest |x / w| or |y / w| of a corner at zoom 1
    for (int a = 0; a < 2; ++a) reach = fmax(reach, fmax(fabs(lo[a]), fabs(hi[a])));
    return zoom_for_reach(reach);
}

void seam_camera_fit_centred(const seam_image_fit* fit, const seam_camera_desc* desc, const float box_min[3],
                             const float box_max[3], float* zoom, float pan[2]) {
    if (!zoom || !pan) return;  // a caller's bug: nowhere to write
    double lo[2], hi[2];
    *zoom = 1.0f;
    pan[0] = pan[1] = 0.0f;
    if (!box_at_zoom_one(fit, desc, box_min, box_max, lo, hi)) return;
    *zoom = zoom_for_reach(0.5 * fmax(hi[0] - lo[0], hi[1] - lo[1]));
    for (int a = 0; a < 2; ++a) pan[a] = static_cast<float>(-0.5 * (lo[a] + hi[a]) * *zoom);
}

void seam_camera_pan(seam_camera* camera, float x, float y) {
    if (!camera) return;
    float* m = camera->view_projection;  // column-major: row r, column c at m[c * 4 + r]
    for (int c = 0; c < 4; ++c) {
        m[c * 4 + 0] += x * m[c * 4 + 3];  // clip x + x w: normalised x + x
        m[c * 4 + 1] += y * m[c * 4 + 3];
    }
}

}  // extern "C"
