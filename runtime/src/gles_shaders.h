// gles_shaders.h: the renderer's GLSL (ES 1.00 text; gles_renderer.cpp prefixes it for ES 3.00). The
// easing functions mirror easing.cpp line for line (same fixed iteration counts), so that the GPU and
// CPU paths put every vertex in the same place.
#ifndef SEAMLESS_GLES_SHADERS_H
#define SEAMLESS_GLES_SHADERS_H

namespace seam_runtime {

// Attribute locations, bound before linking.
enum { kAttribFlat = 0, kAttribTarget = 1, kAttribNormal = 2, kAttribUv = 3, kAttribKey = 4, kAttribCount = 5 };

constexpr const char* kVertexShaderBody = R"GLSL(
attribute vec3 a_flat;
attribute vec3 a_target;
attribute vec3 a_normal;
attribute vec2 a_uv;
attribute float a_key;
uniform mat4 u_view_projection;
uniform vec2 u_frame;   // progress, stagger
uniform int u_kind;     // seam_easing_kind, or -1: u_frame.x is t itself
uniform vec4 u_ease;    // bezier: x1 y1 x2 y2; spring: zeta omega (1 - raw(1)) 0
uniform vec4 u_viewer;  // mesh space, homogeneous: towards the viewer from p is u_viewer.xyz - u_viewer.w * p
varying vec2 v_uv;
varying vec3 v_normal;
varying vec3 v_to_viewer;
varying float v_t;
#if __VERSION__ >= 300
out vec3 v_position;    // captured by transform feedback
#endif

float bezier(float a, float b, float s) {
    float u = 1.0 - s;
    return 3.0 * u * u * s * a + 3.0 * u * s * s * b + s * s * s;
}
float bezier_slope(float a, float b, float s) {
    float u = 1.0 - s;
    return 3.0 * u * u * a + 6.0 * u * s * (b - a) + 3.0 * s * s * (1.0 - b);
}
float cubic_bezier(float x) {
    float s = x;
    for (int i = 0; i < 8; ++i) {
        float err = bezier(u_ease.x, u_ease.z, s) - x;
        if (abs(err) < 1e-6) return bezier(u_ease.y, u_ease.w, s);
        float d = bezier_slope(u_ease.x, u_ease.z, s);
        if (abs(d) < 1e-6) break;
        s -= err / d;
        if (s < 0.0 || s > 1.0) break;
    }
    float lo = 0.0;
    float hi = 1.0;
    s = x;
    for (int i = 0; i < 24; ++i) {
        float xs = bezier(u_ease.x, u_ease.z, s);
        if (abs(xs - x) < 1e-6) break;
        if (x > xs) lo = s; else hi = s;
        s = 0.5 * (lo + hi);
    }
    return bezier(u_ease.y, u_ease.w, s);
}
float spring_raw(float zeta, float omega, float x) {
    if (zeta >= 1.0) return 1.0 - exp(-omega * x) * (1.0 + omega * x);
    float wd = omega * sqrt(1.0 - zeta * zeta);
    return 1.0 - exp(-zeta * omega * x) * (cos(wd * x) + (zeta * omega / wd) * sin(wd * x));
}
float ease(float x) {
    if (u_kind < 0) return x;  // no stagger: the CPU eased once, x is already t
    x = clamp(x, 0.0, 1.0);
    if (x == 0.0) return 0.0;
    if (x == 1.0) return 1.0;
    if (u_kind == 1) return x * x * (3.0 - 2.0 * x);
    if (u_kind == 2) return cubic_bezier(x);
    if (u_kind == 3) return spring_raw(u_ease.x, u_ease.y, x) + u_ease.z * x;
    return x;
}

void main() {
    float local = u_frame.x;
    if (u_frame.y > 0.0) local = (u_frame.x - u_frame.y * a_key) / (1.0 - u_frame.y);
    float t = ease(local);
    vec3 p = a_flat * (1.0 - t) + a_target * t;
#if __VERSION__ >= 300
    v_position = p;
#endif
    v_uv = a_uv;  // UV00 is already a texture coordinate: texel centres at (k + 0.5) / size
    v_normal = a_normal;
    v_to_viewer = u_viewer.xyz - u_viewer.w * p;
    v_t = t;
    gl_Position = u_view_projection * vec4(p, 1.0);
}
)GLSL";

constexpr const char* kFragmentShaderBody = R"GLSL(
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif
uniform sampler2D u_image;
uniform vec3 u_light;   // unit, mesh space, towards the light
uniform vec4 u_color;   // lit mesh colour
uniform vec2 u_shade;   // ambient, 1 when the flat state is textured
varying vec2 v_uv;
varying vec3 v_normal;
varying vec3 v_to_viewer;
varying float v_t;

void main() {
    float len = length(v_normal);
    vec3 n = len > 0.0 ? v_normal / len : vec3(0.0);
    if (dot(n, v_to_viewer) < 0.0) n = -n;  // two-sided: the side facing the viewer is lit, whatever the winding
    float diffuse = max(dot(n, u_light), 0.0);
    vec3 lit = u_color.rgb * (u_shade.x + (1.0 - u_shade.x) * diffuse);
    vec4 flat_colour = u_shade.y > 0.5 ? texture2D(u_image, v_uv) : vec4(u_color.rgb, 1.0);
    float w = clamp(v_t, 0.0, 1.0);
    gl_FragColor = vec4(mix(flat_colour.rgb, lit, w), mix(flat_colour.a, u_color.a, w));
}
)GLSL";

// SEAM_RENDER_CROSSFADE: the embedded image as a quad over the image's rectangle (attributes at kAttribFlat
// and kAttribUv), at opacity u_opacity; u_alpha_blend 1 takes the texel's alpha into account.
constexpr const char* kQuadVertexShaderBody = R"GLSL(
attribute vec3 a_flat;
attribute vec2 a_uv;
uniform mat4 u_view_projection;
varying vec2 v_uv;
void main() {
    v_uv = a_uv;
    gl_Position = u_view_projection * vec4(a_flat, 1.0);
}
)GLSL";

constexpr const char* kQuadFragmentShaderBody = R"GLSL(
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif
uniform sampler2D u_image;
uniform vec2 u_fade;    // opacity, 1 when the texel's alpha counts (SEAM_RENDER_ALPHA_BLEND)
varying vec2 v_uv;

void main() {
    vec4 texel = texture2D(u_image, v_uv);
    gl_FragColor = vec4(texel.rgb, (u_fade.y > 0.5 ? texel.a : 1.0) * u_fade.x);
}
)GLSL";

}  // namespace seam_runtime

#endif
