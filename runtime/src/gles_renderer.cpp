// gles_renderer.cpp: the GLES path of seamless.h (seam_renderer_*). GLES 2.0 baseline; with a GLES 3
// context it uses a vertex array object (so the host's attribute state is untouched), 32-bit indices and
// transform feedback (seam_renderer_capture_positions). Everything is uploaded once at creation; a draw
// sets a few uniforms and issues one draw call.
#include "seamless/seamless.h"
#include "easing_internal.h"
#include "gles_shaders.h"
#include "image_decode.h"
#include "diagnostic.h"
#include "runtime_alloc.h"

#include <GLES3/gl3.h>

// The GLES 3 entry points are weak: the library also loads against a GLES 2-only libGLESv2, and then
// takes the GLES 2 path (context_gles_version checks that they resolved).
#pragma weak glBindVertexArray
#pragma weak glGenVertexArrays
#pragma weak glDeleteVertexArrays
#pragma weak glTransformFeedbackVaryings
#pragma weak glBeginTransformFeedback
#pragma weak glEndTransformFeedback
#pragma weak glBindBufferBase
#pragma weak glMapBufferRange
#pragma weak glUnmapBuffer

#include <cassert>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace {

using seam_runtime::Allocator;

using seam_runtime::fail;

// Interleaved render vertex: flat xyz, target xyz, normal xyz, uv, key.
struct RenderVertex {
    float flat[3], target[3], normal[3], uv[2], key;
};
static_assert(sizeof(RenderVertex) == 48, "tightly packed");

// The GL state a draw changes, saved before and put back after (unless SEAM_RENDER_NO_STATE_RESTORE).
struct SavedState {
    GLint program, array_buffer, element_buffer, vertex_array, active_texture, texture_2d, depth_func,
        unpack_alignment, blend_src_rgb, blend_dst_rgb, blend_src_alpha, blend_dst_alpha, blend_eq_rgb, blend_eq_alpha;
    GLboolean depth_test, cull_face, blend, depth_mask;

    void save(int gles) {
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer);
        glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &element_buffer);
        vertex_array = 0;
        if (gles >= 3) glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture_2d);
        glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack_alignment);
        depth_test = glIsEnabled(GL_DEPTH_TEST);
        cull_face = glIsEnabled(GL_CULL_FACE);
        blend = glIsEnabled(GL_BLEND);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
        glGetIntegerv(GL_BLEND_SRC_RGB, &blend_src_rgb);
        glGetIntegerv(GL_BLEND_DST_RGB, &blend_dst_rgb);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend_src_alpha);
        glGetIntegerv(GL_BLEND_DST_ALPHA, &blend_dst_alpha);
        glGetIntegerv(GL_BLEND_EQUATION_RGB, &blend_eq_rgb);
        glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blend_eq_alpha);
    }
    static void set(GLenum cap, GLboolean on) {
        if (on) glEnable(cap);
        else glDisable(cap);
    }
    void restore(int gles) const {
        glUseProgram(static_cast<GLuint>(program));
        if (gles >= 3) glBindVertexArray(static_cast<GLuint>(vertex_array));
        glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer));
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLuint>(element_buffer));
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture_2d));
        glActiveTexture(static_cast<GLenum>(active_texture));
        glDepthFunc(static_cast<GLenum>(depth_func));
        glPixelStorei(GL_UNPACK_ALIGNMENT, unpack_alignment);
        set(GL_DEPTH_TEST, depth_test);
        set(GL_CULL_FACE, cull_face);
        set(GL_BLEND, blend);
        glDepthMask(depth_mask);
        glBlendFuncSeparate(static_cast<GLenum>(blend_src_rgb), static_cast<GLenum>(blend_dst_rgb),
                            static_cast<GLenum>(blend_src_alpha), static_cast<GLenum>(blend_dst_alpha));
        glBlendEquationSeparate(static_cast<GLenum>(blend_eq_rgb), static_cast<GLenum>(blend_eq_alpha));
    }
};

bool have_gles3_entry_points() {
    return glBindVertexArray && glGenVertexArrays && glDeleteVertexArrays && glTransformFeedbackVaryings &&
           glBeginTransformFeedback && glEndTransformFeedback && glBindBufferBase && glMapBufferRange && glUnmapBuffer;
}

// 0 without a current context; 3 for a GLES 3.x context whose library exports the GLES 3 functions; else 2.
int context_gles_version() {
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    if (!version) return 0;
    const char* prefix = "OpenGL ES ";
    const char* p = strstr(version, prefix);
    if (!p) return 2;
    p += strlen(prefix);
    return (*p >= '3' && *p <= '9') && have_gles3_entry_points() ? 3 : 2;
}

bool has_extension(const char* name) {
    const char* all = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    if (!all) return false;
    const size_t n = strlen(name);
    for (const char* p = strstr(all, name); p; p = strstr(p + n, name))
        if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

GLuint compile(GLenum kind, const char* prefix, const char* body, char* log, size_t log_size) {
    const GLuint shader = glCreateShader(kind);
    const char* sources[2] = {prefix, body};
    glShaderSource(shader, 2, sources, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderInfoLog(shader, static_cast<GLsizei>(log_size), nullptr, log);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

void normalize3(float v[3], int fallback_axis) {
    const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 1e-20f) {
        v[0] /= len, v[1] /= len, v[2] /= len;
    } else {
        v[0] = v[1] = v[2] = 0.0f;
        v[fallback_axis] = 1.0f;
    }
}

// Unnormalised face normal (twice the area) of target triangle (a, b, c).
void face_normal(const float* p, uint32_t a, uint32_t b, uint32_t c, float n[3]) {
    const float* pa = p + a * 3;
    const float* pb = p + b * 3;
    const float* pc = p + c * 3;
    const float u[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    const float v[3] = {pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]};
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
}

}  // namespace

struct seam_renderer {
    Allocator allocator;
    int gles;          // the path used: 2 or 3
    int context_gles;  // what the context offers (VAO state is saved whenever it has one)
    uint32_t flags;
    uint32_t vertex_count;         // asset vertices
    uint32_t render_vertex_count;  // vertices in the VBO (asset vertices, or 3 per triangle with flat normals)
    uint32_t index_count;          // 0 with flat normals (glDrawArrays)
    GLenum index_type;
    uint32_t* source_vertex;       // flat normals: asset vertex of each render vertex (for capture), else NULL
    GLuint program, vbo, ibo, vao, texture;
    GLint u_view_projection, u_frame, u_kind, u_ease, u_image, u_light, u_color, u_shade;
    float color[4];
    float ambient;
    int has_keys;  // stagger keys were uploaded
    int textured;
};

namespace {

void bind_attributes(const seam_renderer* r) {
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo);
    const GLsizei stride = sizeof(RenderVertex);
    glVertexAttribPointer(seam_runtime::kAttribFlat, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(RenderVertex, flat)));
    glVertexAttribPointer(seam_runtime::kAttribTarget, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(RenderVertex, target)));
    glVertexAttribPointer(seam_runtime::kAttribNormal, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(RenderVertex, normal)));
    glVertexAttribPointer(seam_runtime::kAttribUv, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(RenderVertex, uv)));
    glVertexAttribPointer(seam_runtime::kAttribKey, 1, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(RenderVertex, key)));
    for (GLuint a = 0; a < seam_runtime::kAttribCount; ++a) glEnableVertexAttribArray(a);
    if (r->ibo) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->ibo);
}

void unbind_attributes() {
    for (GLuint a = 0; a < seam_runtime::kAttribCount; ++a) glDisableVertexAttribArray(a);
}

void set_uniforms(const seam_renderer* r, const seam_frame* frame) {
    const float stagger = frame->stagger > 0.0f ? (frame->stagger > 0.95f ? 0.95f : frame->stagger) : 0.0f;
    if (stagger == 0.0f || !r->has_keys) {
        // Every vertex has the same t: ease once here (the very function the CPU path uses) and let the
        // shader only mix, so that no per-vertex easing runs at all.
        glUniform2f(r->u_frame, seam_ease(&frame->easing, frame->progress), 0.0f);
        glUniform1i(r->u_kind, -1);
        return;
    }
    glUniform2f(r->u_frame, frame->progress, stagger);
    glUniform1i(r->u_kind, frame->easing.kind);
    float ease[4];
    memcpy(ease, frame->easing.params, sizeof ease);
    if (frame->easing.kind == SEAM_EASING_SPRING) {
        ease[2] = seam_runtime::spring_end_correction(ease[0], ease[1]);  // computed once, by easing.cpp
        ease[3] = 0.0f;
    }
    glUniform4fv(r->u_ease, 1, ease);
}

}  // namespace

extern "C" {

seam_result seam_renderer_create(const seam_asset* asset, const seam_renderer_options* options, seam_renderer** out,
                                 seam_diagnostic* diagnostic) {
    assert(asset && out);
    *out = nullptr;
    if (diagnostic) diagnostic->message[0] = '\0';
    seam_renderer_options o;
    memset(&o, 0, sizeof o);
    if (options) o = *options;
    const Allocator allocator = Allocator::from(o.allocator);
    const int context_gles = context_gles_version();
    const int gles = (o.flags & SEAM_RENDER_FORCE_GLES2) && context_gles > 2 ? 2 : context_gles;
    if (gles == 0) return fail(diagnostic, SEAM_ERROR_GL, "renderer: no current GL context (glGetString failed)");

    seam_info info;
    seam_asset_get_info(asset, &info);
    const uint32_t m = info.vertex_count, T = info.triangle_count;
    const bool smooth = (o.flags & SEAM_RENDER_SMOOTH_NORMALS) != 0;
    if (T == 0) return fail(diagnostic, SEAM_ERROR_INVALID_ARGUMENT, "renderer: the asset has no triangles (TRIS is empty)");
    // Sizes in 64 bits: 3 * T <= 3 * 2^25 render vertices of 48 bytes stays far below 2^63, and is checked
    // against what GLsizeiptr and a GLsizei count hold.
    const uint64_t render_vertices = smooth ? m : 3ull * T;
    const uint64_t vbo_bytes = render_vertices * sizeof(RenderVertex);
    if (render_vertices > 0x7fffffffull || vbo_bytes > static_cast<uint64_t>(PTRDIFF_MAX) || vbo_bytes > SIZE_MAX)
        return fail(diagnostic, SEAM_ERROR_LIMIT, "renderer: %llu render vertices exceed what GL can take",
                    static_cast<unsigned long long>(render_vertices));

    GLenum index_type = GL_UNSIGNED_SHORT;
    if (smooth && m > 65536) {
        if (context_gles < 3 && !has_extension("GL_OES_element_index_uint"))
            return fail(diagnostic, SEAM_ERROR_LIMIT,
                        "renderer: %u vertices need 32-bit indices (GLES 3 or GL_OES_element_index_uint)", m);
        index_type = GL_UNSIGNED_INT;
    }

    seam_renderer* r = static_cast<seam_renderer*>(allocator.allocate(sizeof(seam_renderer)));
    if (!r) return fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "renderer: cannot allocate the renderer");
    memset(r, 0, sizeof *r);
    r->allocator = allocator;
    r->gles = gles;
    r->context_gles = context_gles;
    r->flags = o.flags;
    r->vertex_count = m;
    r->render_vertex_count = static_cast<uint32_t>(render_vertices);
    r->index_type = index_type;
    r->has_keys = o.stagger_keys != nullptr;
    const bool default_color = o.base_color[0] == 0 && o.base_color[1] == 0 && o.base_color[2] == 0 && o.base_color[3] == 0;
    const float fallback[4] = {0.8f, 0.8f, 0.82f, 1.0f};
    memcpy(r->color, default_color ? fallback : o.base_color, sizeof r->color);
    r->ambient = o.ambient > 0.0f ? (o.ambient > 1.0f ? 1.0f : o.ambient) : 0.25f;

    SavedState saved;
    saved.save(context_gles);
    if (context_gles >= 3) glBindVertexArray(0);  // never record into the host's vertex array object
    seam_result result = SEAM_OK;
    const float* flat = seam_asset_flat_positions(asset);
    const float* target = seam_asset_target_positions(asset);
    const float* uvs = seam_asset_uvs(asset);
    const uint32_t* indices = seam_asset_indices(asset);
    const float* keys = o.stagger_keys;
    const int up_axis = info.up_y ? 1 : 2;
    RenderVertex* vertices = nullptr;
    float* normals = nullptr;
    void* index_data = nullptr;

    // --- program ---
    char log[200] = "";
    const char* vs_prefix = gles >= 3 ? "#version 300 es\n#define attribute in\n#define varying out\n" : "#version 100\n";
    const char* fs_prefix = gles >= 3 ? "#version 300 es\n#define varying in\n#define texture2D texture\n"
                                        "out highp vec4 seam_frag_colour;\n#define gl_FragColor seam_frag_colour\n"
                                      : "#version 100\n";
    const GLuint vs = compile(GL_VERTEX_SHADER, vs_prefix, seam_runtime::kVertexShaderBody, log, sizeof log);
    const GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, fs_prefix, seam_runtime::kFragmentShaderBody, log, sizeof log) : 0;
    if (!vs || !fs) {
        if (vs) glDeleteShader(vs);
        result = fail(diagnostic, SEAM_ERROR_GL, "renderer: %s shader does not compile: %s", vs ? "fragment" : "vertex", log);
        goto done;
    }
    r->program = glCreateProgram();
    glAttachShader(r->program, vs);
    glAttachShader(r->program, fs);
    glBindAttribLocation(r->program, seam_runtime::kAttribFlat, "a_flat");
    glBindAttribLocation(r->program, seam_runtime::kAttribTarget, "a_target");
    glBindAttribLocation(r->program, seam_runtime::kAttribNormal, "a_normal");
    glBindAttribLocation(r->program, seam_runtime::kAttribUv, "a_uv");
    glBindAttribLocation(r->program, seam_runtime::kAttribKey, "a_key");
    if (gles >= 3) {
        const char* varyings[1] = {"v_position"};
        glTransformFeedbackVaryings(r->program, 1, varyings, GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(r->program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    {
        GLint ok = 0;
        glGetProgramiv(r->program, GL_LINK_STATUS, &ok);
        if (!ok) {
            glGetProgramInfoLog(r->program, sizeof log, nullptr, log);
            result = fail(diagnostic, SEAM_ERROR_GL, "renderer: program does not link: %s", log);
            goto done;
        }
    }
    r->u_view_projection = glGetUniformLocation(r->program, "u_view_projection");
    r->u_frame = glGetUniformLocation(r->program, "u_frame");
    r->u_kind = glGetUniformLocation(r->program, "u_kind");
    r->u_ease = glGetUniformLocation(r->program, "u_ease");
    r->u_image = glGetUniformLocation(r->program, "u_image");
    r->u_light = glGetUniformLocation(r->program, "u_light");
    r->u_color = glGetUniformLocation(r->program, "u_color");
    r->u_shade = glGetUniformLocation(r->program, "u_shade");

    // --- vertices: normals of the target, flat (per triangle) or smooth (area-weighted) ---
    vertices = static_cast<RenderVertex*>(allocator.allocate(static_cast<size_t>(vbo_bytes)));
    if (!vertices) {
        result = fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "renderer: cannot allocate %llu bytes of vertices",
                      static_cast<unsigned long long>(vbo_bytes));
        goto done;
    }
    if (smooth) {
        normals = static_cast<float*>(allocator.allocate(sizeof(float) * 3 * static_cast<size_t>(m)));
        if (!normals) {
            result = fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "renderer: cannot allocate normals");
            goto done;
        }
        memset(normals, 0, sizeof(float) * 3 * static_cast<size_t>(m));
        for (uint32_t t = 0; t < T; ++t) {
            float n[3];
            face_normal(target, indices[t * 3], indices[t * 3 + 1], indices[t * 3 + 2], n);
            for (int k = 0; k < 3; ++k)
                for (int a = 0; a < 3; ++a) normals[indices[t * 3 + k] * 3 + a] += n[a];
        }
        for (uint32_t i = 0; i < m; ++i) {
            RenderVertex& v = vertices[i];
            memcpy(v.flat, flat + i * 3, sizeof v.flat);
            memcpy(v.target, target + i * 3, sizeof v.target);
            memcpy(v.normal, normals + i * 3, sizeof v.normal);
            normalize3(v.normal, up_axis);
            memcpy(v.uv, uvs + i * 2, sizeof v.uv);
            v.key = keys ? keys[i] : 0.0f;
        }
        const size_t index_bytes = static_cast<size_t>(T) * 3 * (index_type == GL_UNSIGNED_INT ? 4 : 2);
        index_data = allocator.allocate(index_bytes > 0 ? index_bytes : 4);
        if (!index_data) {
            result = fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "renderer: cannot allocate indices");
            goto done;
        }
        if (index_type == GL_UNSIGNED_INT) memcpy(index_data, indices, index_bytes);
        else
            for (size_t i = 0; i < static_cast<size_t>(T) * 3; ++i)
                static_cast<uint16_t*>(index_data)[i] = static_cast<uint16_t>(indices[i]);
        r->index_count = T * 3;
        glGenBuffers(1, &r->ibo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index_bytes), index_data, GL_STATIC_DRAW);
    } else {
        r->source_vertex = static_cast<uint32_t*>(allocator.allocate(sizeof(uint32_t) * static_cast<size_t>(render_vertices)));
        if (!r->source_vertex) {
            result = fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "renderer: cannot allocate the vertex map");
            goto done;
        }
        for (uint32_t t = 0; t < T; ++t) {
            float n[3];
            face_normal(target, indices[t * 3], indices[t * 3 + 1], indices[t * 3 + 2], n);
            normalize3(n, up_axis);
            for (int k = 0; k < 3; ++k) {
                const uint32_t i = indices[t * 3 + k];
                RenderVertex& v = vertices[t * 3 + k];
                memcpy(v.flat, flat + i * 3, sizeof v.flat);
                memcpy(v.target, target + i * 3, sizeof v.target);
                memcpy(v.normal, n, sizeof v.normal);
                memcpy(v.uv, uvs + i * 2, sizeof v.uv);
                v.key = keys ? keys[i] : 0.0f;
                r->source_vertex[t * 3 + k] = i;
            }
        }
    }
    if (gles >= 3) {
        glGenVertexArrays(1, &r->vao);
        glBindVertexArray(r->vao);
    }
    glGenBuffers(1, &r->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vbo_bytes), vertices, GL_STATIC_DRAW);
    if (gles >= 3) {
        bind_attributes(r);  // recorded in the VAO once
        glBindVertexArray(0);
    }

    // --- the image ---
    {
        size_t image_size = 0;
        const void* image = seam_asset_image(asset, &image_size);
        if (image && !(o.flags & SEAM_RENDER_NO_TEXTURE)) {
            int w = 0, h = 0;
            unsigned char* pixels = seam_decode_image_rgba(image, image_size, o.allocator, &w, &h);
            if (!pixels) {
                result = fail(diagnostic, SEAM_ERROR_IMAGE, "IMAG section: the embedded image does not decode (PNG/JPEG, <= 16384 px a side)");
                goto done;
            }
            GLint max_size = 0;
            glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
            if (w > max_size || h > max_size) {
                seam_free_image(pixels, o.allocator);
                result = fail(diagnostic, SEAM_ERROR_IMAGE, "IMAG section: %dx%d exceeds GL_MAX_TEXTURE_SIZE %d", w, h, max_size);
                goto done;
            }
            if (o.flags & SEAM_RENDER_TINT_FROM_IMAGE) {
                // The area-weighted mean colour at the triangles' UV centroids (inside the shape, away from the
                // anti-aliased outline; triangles that are degenerate in the image weigh nothing).
                double sum[3] = {0, 0, 0}, weight = 0;
                for (uint32_t t = 0; t < T; ++t) {
                    const float* a = uvs + indices[t * 3] * 2;
                    const float* b = uvs + indices[t * 3 + 1] * 2;
                    const float* c = uvs + indices[t * 3 + 2] * 2;
                    const double area = std::fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) * 0.5;
                    if (!(area > 0)) continue;
                    int x = static_cast<int>((a[0] + b[0] + c[0]) / 3.0f * static_cast<float>(w));
                    int y = static_cast<int>((a[1] + b[1] + c[1]) / 3.0f * static_cast<float>(h));
                    x = x < 0 ? 0 : (x >= w ? w - 1 : x);
                    y = y < 0 ? 0 : (y >= h ? h - 1 : y);
                    const unsigned char* texel = pixels + (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4;
                    for (int k = 0; k < 3; ++k) sum[k] += area * texel[k];
                    weight += area;
                }
                if (weight > 0)
                    for (int k = 0; k < 3; ++k) r->color[k] = static_cast<float>(sum[k] / (255.0 * weight));
            }
            glGenTextures(1, &r->texture);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, r->texture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            seam_free_image(pixels, o.allocator);
            r->textured = 1;
        }
    }
    if (glGetError() != GL_NO_ERROR) result = fail(diagnostic, SEAM_ERROR_GL, "renderer: a GL call failed while uploading");

done:
    allocator.release(vertices);
    allocator.release(normals);
    allocator.release(index_data);
    saved.restore(context_gles);
    if (result != SEAM_OK) {
        seam_renderer_destroy(r);
        return result;
    }
    *out = r;
    return SEAM_OK;
}

void seam_renderer_destroy(seam_renderer* r) {
    if (!r) return;
    if (r->program) glDeleteProgram(r->program);
    if (r->vbo) glDeleteBuffers(1, &r->vbo);
    if (r->ibo) glDeleteBuffers(1, &r->ibo);
    if (r->vao) glDeleteVertexArrays(1, &r->vao);
    if (r->texture) glDeleteTextures(1, &r->texture);
    const Allocator allocator = r->allocator;
    allocator.release(r->source_vertex);
    allocator.release(r);
}

int seam_renderer_gles_version(const seam_renderer* r) {
    assert(r);
    return r->gles;
}

seam_result seam_renderer_draw(seam_renderer* r, const seam_frame* frame, const seam_camera* camera) {
    assert(r && frame && camera);
    const bool restore = !(r->flags & SEAM_RENDER_NO_STATE_RESTORE);
    SavedState saved;
    if (restore) saved.save(r->context_gles);
    glUseProgram(r->program);
    glUniformMatrix4fv(r->u_view_projection, 1, GL_FALSE, camera->view_projection);
    set_uniforms(r, frame);
    glUniform3fv(r->u_light, 1, camera->light_dir);
    glUniform4fv(r->u_color, 1, r->color);
    glUniform2f(r->u_shade, r->ambient, r->textured ? 1.0f : 0.0f);
    glUniform1i(r->u_image, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->texture);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    if (r->flags & SEAM_RENDER_ALPHA_BLEND) {
        glEnable(GL_BLEND);
        glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    if (r->gles >= 3) glBindVertexArray(r->vao);
    else {
        if (r->context_gles >= 3) glBindVertexArray(0);
        bind_attributes(r);
    }
    if (r->index_count) glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(r->index_count), r->index_type, nullptr);
    else glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(r->render_vertex_count));
    if (r->gles < 3) unbind_attributes();
    if (restore) saved.restore(r->context_gles);
    else if (r->context_gles >= 3) glBindVertexArray(0);
    return SEAM_OK;
}

seam_result seam_renderer_capture_positions(seam_renderer* r, const seam_frame* frame, float* out_xyz) {
    assert(r && frame && out_xyz);
    if (r->gles < 3) return SEAM_ERROR_GL;
    // Even with rasterizer discard a draw needs a complete framebuffer (a surfaceless context has none).
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) return SEAM_ERROR_GL;
    SavedState saved;
    saved.save(r->gles);
    GLint previous_tf_buffer = 0;
    glGetIntegerv(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, &previous_tf_buffer);
    const GLsizeiptr bytes = static_cast<GLsizeiptr>(r->render_vertex_count) * 3 * static_cast<GLsizeiptr>(sizeof(float));
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
    glUseProgram(r->program);
    const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    glUniformMatrix4fv(r->u_view_projection, 1, GL_FALSE, identity);
    set_uniforms(r, frame);
    glBindVertexArray(r->vao);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(r->render_vertex_count));
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    seam_result result = SEAM_OK;
    const float* captured = static_cast<const float*>(glMapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, GL_MAP_READ_BIT));
    if (!captured) {
        result = SEAM_ERROR_GL;
    } else {
        for (uint32_t j = 0; j < r->render_vertex_count; ++j) {
            const uint32_t i = r->source_vertex ? r->source_vertex[j] : j;
            memcpy(out_xyz + static_cast<size_t>(i) * 3, captured + static_cast<size_t>(j) * 3, 3 * sizeof(float));
        }
        glUnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
    }
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLuint>(previous_tf_buffer));
    glDeleteBuffers(1, &buffer);
    saved.restore(r->gles);
    if (glGetError() != GL_NO_ERROR) result = SEAM_ERROR_GL;
    return result;
}

}  // extern "C"
