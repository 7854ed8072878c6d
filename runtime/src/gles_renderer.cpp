// gles_renderer.cpp: the GLES path of seamless.h (seam_renderer_*). GLES 2.0 baseline; with a GLES 3
// context it uses a vertex array object (so the host's attribute state is untouched), 32-bit indices and
// transform feedback (seam_renderer_capture_positions). Everything is uploaded once at creation, in named
// steps (the GL-free ones in render_geometry.cpp); a draw sets a few uniforms and issues one draw call (two
// while a SEAM_RENDER_CROSSFADE fade is under way).
#include "seamless/seamless.h"
#include "diagnostic.h"
#include "easing_internal.h"
#include "frame_rules.h"
#include "gles_shaders.h"
#ifndef SEAM_NO_IMAGE_DECODER
#include "image_decode.h"
#endif
#include "render_geometry.h"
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

#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace {

using seam_runtime::Allocator;

using seam_runtime::fail;

using seam_runtime::RenderPlan;
using seam_runtime::RenderVertex;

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
    GLint u_view_projection, u_frame, u_kind, u_ease, u_image, u_light, u_viewer, u_color, u_shade;
    float color[4];
    float ambient;
    int has_keys;  // stagger keys were uploaded
    int textured;
    // SEAM_RENDER_CROSSFADE (textured only): the image quad, its program and the fade's span in progress.
    GLuint quad_program, quad_vbo, quad_vao;
    GLint q_view_projection, q_image, q_fade;
    float crossfade_span;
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
    // Only clamped values reach the shader (frame_rules.h), so NaN or infinite inputs give the promised frames.
    const float progress = seam_runtime::clamp_unit(frame->progress);
    const float stagger = seam_runtime::clamp_stagger(frame->stagger);
    if (stagger == 0.0f || !r->has_keys) {
        // Every vertex has the same t: ease once here (the very function the CPU path uses) and let the
        // shader only mix, so that no per-vertex easing runs at all.
        glUniform2f(r->u_frame, seam_ease(&frame->easing, progress), 0.0f);
        glUniform1i(r->u_kind, -1);
        return;
    }
    // The easing as seam_ease takes it (easing_internal.h), so that hand-filled parameters give the CPU's frame.
    const seam_easing easing = seam_runtime::usable_easing(frame->easing);
    glUniform2f(r->u_frame, progress, stagger);
    glUniform1i(r->u_kind, easing.kind);
    float ease[4];
    memcpy(ease, easing.params, sizeof ease);
    if (easing.kind == SEAM_EASING_SPRING) {
        ease[2] = seam_runtime::spring_end_correction(ease[0], ease[1]);  // computed once, as easing.cpp does
        ease[3] = 0.0f;
    }
    glUniform4fv(r->u_ease, 1, ease);
}

// ---- creation steps (each returns SEAM_OK or fails with a message; the caller restores GL state) ----

// Compiles and links vs + fs with the attribute locations bound; 0 and a message on failure.
GLuint link_program(const char* vs_body, const char* fs_body, int gles, bool capture, seam_diagnostic* d) {
    char log[200] = "";
    const char* vs_prefix = gles >= 3 ? "#version 300 es\n#define attribute in\n#define varying out\n" : "#version 100\n";
    const char* fs_prefix = gles >= 3 ? "#version 300 es\n#define varying in\n#define texture2D texture\n"
                                        "out highp vec4 seam_frag_colour;\n#define gl_FragColor seam_frag_colour\n"
                                      : "#version 100\n";
    const GLuint vs = compile(GL_VERTEX_SHADER, vs_prefix, vs_body, log, sizeof log);
    const GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, fs_prefix, fs_body, log, sizeof log) : 0;
    if (!vs || !fs) {
        if (vs) glDeleteShader(vs);
        fail(d, SEAM_ERROR_GL, "renderer: %s shader does not compile: %s", vs ? "fragment" : "vertex", log);
        return 0;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glBindAttribLocation(program, seam_runtime::kAttribFlat, "a_flat");
    glBindAttribLocation(program, seam_runtime::kAttribTarget, "a_target");
    glBindAttribLocation(program, seam_runtime::kAttribNormal, "a_normal");
    glBindAttribLocation(program, seam_runtime::kAttribUv, "a_uv");
    glBindAttribLocation(program, seam_runtime::kAttribKey, "a_key");
    if (capture) {
        const char* varyings[1] = {"v_position"};
        glTransformFeedbackVaryings(program, 1, varyings, GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        glDeleteProgram(program);
        fail(d, SEAM_ERROR_GL, "renderer: program does not link: %s", log);
        return 0;
    }
    return program;
}

seam_result build_program(seam_renderer* r, seam_diagnostic* d) {
    r->program = link_program(seam_runtime::kVertexShaderBody, seam_runtime::kFragmentShaderBody, r->gles, r->gles >= 3, d);
    if (!r->program) return SEAM_ERROR_GL;
    r->u_view_projection = glGetUniformLocation(r->program, "u_view_projection");
    r->u_frame = glGetUniformLocation(r->program, "u_frame");
    r->u_kind = glGetUniformLocation(r->program, "u_kind");
    r->u_ease = glGetUniformLocation(r->program, "u_ease");
    r->u_image = glGetUniformLocation(r->program, "u_image");
    r->u_light = glGetUniformLocation(r->program, "u_light");
    r->u_viewer = glGetUniformLocation(r->program, "u_viewer");
    r->u_color = glGetUniformLocation(r->program, "u_color");
    r->u_shade = glGetUniformLocation(r->program, "u_shade");
    return SEAM_OK;
}

// Builds the vertices (and indices) on the CPU into temporary memory and uploads them.
seam_result upload_geometry(seam_renderer* r, const seam_asset* asset, const float* keys, const RenderPlan& plan,
                            seam_diagnostic* d) {
    const Allocator& allocator = r->allocator;
    RenderVertex* vertices = static_cast<RenderVertex*>(allocator.allocate(static_cast<size_t>(plan.vertex_bytes)));
    float* normals = plan.smooth ? static_cast<float*>(allocator.allocate(sizeof(float) * 3 * static_cast<size_t>(r->vertex_count)))
                                 : nullptr;
    void* indices = plan.smooth ? allocator.allocate(static_cast<size_t>(plan.index_bytes)) : nullptr;
    if (!plan.smooth)
        r->source_vertex = static_cast<uint32_t*>(allocator.allocate(sizeof(uint32_t) * static_cast<size_t>(plan.render_vertices)));
    seam_result result = SEAM_OK;
    if (!vertices || (plan.smooth && (!normals || !indices)) || (!plan.smooth && !r->source_vertex)) {
        result = fail(d, SEAM_ERROR_OUT_OF_MEMORY, "renderer: cannot allocate %llu bytes of vertices",
                      static_cast<unsigned long long>(plan.vertex_bytes));
    } else {
        seam_runtime::build_render_vertices(asset, keys, plan, vertices, r->source_vertex, normals);
        if (plan.smooth) {
            seam_runtime::build_render_indices(asset, plan, indices);
            glGenBuffers(1, &r->ibo);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->ibo);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(plan.index_bytes), indices, GL_STATIC_DRAW);
        }
        if (r->gles >= 3) {
            glGenVertexArrays(1, &r->vao);
            glBindVertexArray(r->vao);
        }
        glGenBuffers(1, &r->vbo);
        glBindBuffer(GL_ARRAY_BUFFER, r->vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(plan.vertex_bytes), vertices, GL_STATIC_DRAW);
        if (r->gles >= 3) {
            bind_attributes(r);  // recorded in the VAO once
            glBindVertexArray(0);
        }
    }
    allocator.release(vertices);
    allocator.release(normals);
    allocator.release(indices);
    return result;
}

// The RGBA8 image (rows top first) as the texture; with SEAM_RENDER_TINT_FROM_IMAGE also the mesh's colour.
void upload_texture(seam_renderer* r, const seam_asset* asset, uint32_t flags, const unsigned char* rgba, int w, int h) {
    if (flags & SEAM_RENDER_TINT_FROM_IMAGE) seam_runtime::mean_image_colour(asset, rgba, w, h, r->color);
    glGenTextures(1, &r->texture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    r->textured = 1;
}

GLint max_texture_size() {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    return max_size;
}

#ifdef SEAM_NO_IMAGE_DECODER
seam_result decode_and_upload_image(seam_renderer*, const seam_asset*, const seam_renderer_options&, const seam_info&,
                                    seam_diagnostic* d) {
    return fail(d, SEAM_ERROR_IMAGE, "IMAG section: this runtime has no image decoder (SEAM_NO_IMAGE_DECODER): "
                                     "decode the image and give its pixels to seam_renderer_create_with_pixels");
}
#else
// The IMAG image as the texture: its size checked from the header against META and the texture limit
// before anything is decoded, then decoded (through the renderer's allocator) and uploaded.
seam_result decode_and_upload_image(seam_renderer* r, const seam_asset* asset, const seam_renderer_options& o,
                                    const seam_info& info, seam_diagnostic* d) {
    size_t image_size = 0;
    const void* image = seam_asset_image(asset, &image_size);
    int w = 0, h = 0;
    if (!seam_image_dimensions(image, image_size, o.allocator, &w, &h))
        return fail(d, SEAM_ERROR_IMAGE, "IMAG section: not a PNG or JPEG header (or above 16384 px a side)");
    seam_result result = seam_runtime::check_image_size(info, w, h, max_texture_size(), d);
    if (result != SEAM_OK) return result;
    int decoded_w = 0, decoded_h = 0;
    unsigned char* pixels = seam_decode_image_rgba(image, image_size, o.allocator, &decoded_w, &decoded_h);
    if (!pixels)
        return fail(d, SEAM_ERROR_IMAGE, "IMAG section: the embedded image does not decode (PNG/JPEG, <= 16384 px a side)");
    if (decoded_w != w || decoded_h != h) {
        seam_free_image(pixels, o.allocator);
        return fail(d, SEAM_ERROR_IMAGE, "IMAG section: the header says %dx%d but the image decodes to %dx%d", w, h,
                    decoded_w, decoded_h);
    }
    upload_texture(r, asset, o.flags, pixels, w, h);
    seam_free_image(pixels, o.allocator);
    return SEAM_OK;
}
#endif

// The texture, unless there is no IMAG or SEAM_RENDER_NO_TEXTURE: from the host's pixels (checked
// against META and the limits as a decoded image's header is), or decoded from IMAG.
seam_result upload_image(seam_renderer* r, const seam_asset* asset, const seam_renderer_options& o, const seam_info& info,
                         const seam_image_pixels* pixels, seam_diagnostic* d) {
    if (!seam_asset_image(asset, nullptr) || (o.flags & SEAM_RENDER_NO_TEXTURE)) return SEAM_OK;
    if (!pixels) return decode_and_upload_image(r, asset, o, info, d);
    const auto side = [](uint32_t v) { return v > 0x7fffffffu ? 0x7fffffff : static_cast<int>(v); };
    const int w = side(pixels->width), h = side(pixels->height);
    const seam_result result = seam_runtime::check_image_size(info, w, h, max_texture_size(), d);
    if (result == SEAM_OK) upload_texture(r, asset, o.flags, pixels->rgba, w, h);
    return result;
}

// Quad vertex: position, uv.
struct QuadVertex {
    float position[3], uv[2];
};

void bind_quad_attributes(const seam_renderer* r) {
    glBindBuffer(GL_ARRAY_BUFFER, r->quad_vbo);
    glVertexAttribPointer(seam_runtime::kAttribFlat, 3, GL_FLOAT, GL_FALSE, sizeof(QuadVertex),
                          reinterpret_cast<const void*>(offsetof(QuadVertex, position)));
    glVertexAttribPointer(seam_runtime::kAttribUv, 2, GL_FLOAT, GL_FALSE, sizeof(QuadVertex),
                          reinterpret_cast<const void*>(offsetof(QuadVertex, uv)));
    glEnableVertexAttribArray(seam_runtime::kAttribFlat);
    glEnableVertexAttribArray(seam_runtime::kAttribUv);
}

// SEAM_RENDER_CROSSFADE: the image's rectangle in mesh space (from the image fit the camera uses) and the
// program that draws it.
seam_result build_crossfade(seam_renderer* r, const seam_asset* asset, float span, seam_diagnostic* d) {
    r->quad_program = link_program(seam_runtime::kQuadVertexShaderBody, seam_runtime::kQuadFragmentShaderBody, r->gles,
                                   false, d);
    if (!r->quad_program) return SEAM_ERROR_GL;
    r->q_view_projection = glGetUniformLocation(r->quad_program, "u_view_projection");
    r->q_image = glGetUniformLocation(r->quad_program, "u_image");
    r->q_fade = glGetUniformLocation(r->quad_program, "u_fade");
    r->crossfade_span = span;
    seam_image_fit fit;
    seam_image_fit_compute(asset, &fit, nullptr);
    float corners[4][3];
    seam_runtime::image_quad_corners(fit, corners);
    const float uvs[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    QuadVertex quad[4];
    for (int k = 0; k < 4; ++k) {
        memcpy(quad[k].position, corners[k], sizeof quad[k].position);
        memcpy(quad[k].uv, uvs[k], sizeof quad[k].uv);
    }
    if (r->gles >= 3) {
        glGenVertexArrays(1, &r->quad_vao);
        glBindVertexArray(r->quad_vao);
    }
    glGenBuffers(1, &r->quad_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r->quad_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    if (r->gles >= 3) {
        bind_quad_attributes(r);
        glBindVertexArray(0);
    }
    return SEAM_OK;
}

void draw_mesh(const seam_renderer* r, const seam_frame* frame, const seam_camera* camera) {
    glUseProgram(r->program);
    glUniformMatrix4fv(r->u_view_projection, 1, GL_FALSE, camera->view_projection);
    set_uniforms(r, frame);
    glUniform3fv(r->u_light, 1, camera->light_dir);
    float viewer[4];
    seam_runtime::viewer_position(*camera, viewer);
    glUniform4fv(r->u_viewer, 1, viewer);
    glUniform4fv(r->u_color, 1, r->color);
    glUniform2f(r->u_shade, r->ambient, r->textured ? 1.0f : 0.0f);
    glUniform1i(r->u_image, 0);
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
}

// The image quad over everything drawn so far, at `opacity` (1: the image alone, as it is).
void draw_image_quad(const seam_renderer* r, const seam_camera* camera, float opacity) {
    const bool alpha = (r->flags & SEAM_RENDER_ALPHA_BLEND) != 0;
    glUseProgram(r->quad_program);
    glUniformMatrix4fv(r->q_view_projection, 1, GL_FALSE, camera->view_projection);
    glUniform1i(r->q_image, 0);
    glUniform2f(r->q_fade, opacity, alpha ? 1.0f : 0.0f);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    if (opacity < 1.0f || alpha) {
        glEnable(GL_BLEND);
        glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    if (r->gles >= 3) glBindVertexArray(r->quad_vao);
    else {
        if (r->context_gles >= 3) glBindVertexArray(0);
        bind_quad_attributes(r);
    }
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    if (r->gles < 3) {
        glDisableVertexAttribArray(seam_runtime::kAttribFlat);
        glDisableVertexAttribArray(seam_runtime::kAttribUv);
    }
}

// Both creations after their argument checks: asset and out are not NULL, *out is NULL.
seam_result create_renderer(const seam_asset* asset, const seam_renderer_options* options, const seam_image_pixels* pixels,
                            seam_renderer** out, seam_diagnostic* diagnostic) {
    seam_renderer_options o;
    memset(&o, 0, sizeof o);
    if (options) o = *options;
    const Allocator allocator = Allocator::from(o.allocator);
    const int context_gles = context_gles_version();
    const int gles = (o.flags & SEAM_RENDER_FORCE_GLES2) && context_gles > 2 ? 2 : context_gles;
    if (gles == 0) return fail(diagnostic, SEAM_ERROR_GL, "renderer: no current GL context (glGetString failed)");

    seam_info info;
    seam_asset_get_info(asset, &info);
    RenderPlan plan;
    const bool smooth = (o.flags & SEAM_RENDER_SMOOTH_NORMALS) != 0;
    const bool wide_ok = context_gles >= 3 || has_extension("GL_OES_element_index_uint");
    seam_result result = seam_runtime::plan_render_geometry(info, smooth, wide_ok, &plan, diagnostic);
    if (result != SEAM_OK) return result;

    seam_renderer* r = static_cast<seam_renderer*>(allocator.allocate(sizeof(seam_renderer)));
    if (!r) return fail(diagnostic, SEAM_ERROR_OUT_OF_MEMORY, "renderer: cannot allocate the renderer");
    memset(r, 0, sizeof *r);
    r->allocator = allocator;
    r->gles = gles;
    r->context_gles = context_gles;
    r->flags = o.flags;
    r->vertex_count = info.vertex_count;
    r->render_vertex_count = plan.render_vertices;
    r->index_count = plan.index_count;
    r->index_type = plan.wide_indices ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT;
    r->has_keys = o.stagger_keys != nullptr;
    const bool default_color = o.base_color[0] == 0 && o.base_color[1] == 0 && o.base_color[2] == 0 && o.base_color[3] == 0;
    const float fallback[4] = {0.8f, 0.8f, 0.82f, 1.0f};
    memcpy(r->color, default_color ? fallback : o.base_color, sizeof r->color);
    r->ambient = o.ambient > 0.0f ? (o.ambient > 1.0f ? 1.0f : o.ambient) : 0.25f;

    // Errors the host left pending are not the renderer's (the check after the upload reads only its own);
    // bounded, as a lost context may keep reporting.
    for (int pending = 0; pending < 16 && glGetError() != GL_NO_ERROR; ++pending) {
    }
    SavedState saved;
    saved.save(context_gles);
    if (context_gles >= 3) glBindVertexArray(0);  // never record into the host's vertex array object
    result = build_program(r, diagnostic);
    if (result == SEAM_OK) result = upload_geometry(r, asset, o.stagger_keys, plan, diagnostic);
    if (result == SEAM_OK) result = upload_image(r, asset, o, info, pixels, diagnostic);
    if (result == SEAM_OK && (o.flags & SEAM_RENDER_CROSSFADE) && r->textured)
        result = build_crossfade(r, asset, o.crossfade_span, diagnostic);
    if (result == SEAM_OK && glGetError() != GL_NO_ERROR)
        result = fail(diagnostic, SEAM_ERROR_GL, "renderer: a GL call failed while uploading");
    saved.restore(context_gles);
    if (result != SEAM_OK) {
        seam_renderer_destroy(r);
        return result;
    }
    *out = r;
    return SEAM_OK;
}

}  // namespace

extern "C" {

seam_result seam_renderer_create(const seam_asset* asset, const seam_renderer_options* options, seam_renderer** out,
                                 seam_diagnostic* diagnostic) {
    if (diagnostic) diagnostic->message[0] = '\0';
    if (!out) return seam_runtime::null_argument(diagnostic, "seam_renderer_create", "out");
    *out = nullptr;
    if (!asset) return seam_runtime::null_argument(diagnostic, "seam_renderer_create", "asset");
    return create_renderer(asset, options, nullptr, out, diagnostic);
}

seam_result seam_renderer_create_with_pixels(const seam_asset* asset, const seam_renderer_options* options,
                                             const seam_image_pixels* pixels, seam_renderer** out,
                                             seam_diagnostic* diagnostic) {
    const char* const function = "seam_renderer_create_with_pixels";
    if (diagnostic) diagnostic->message[0] = '\0';
    if (!out) return seam_runtime::null_argument(diagnostic, function, "out");
    *out = nullptr;
    if (!asset) return seam_runtime::null_argument(diagnostic, function, "asset");
    if (pixels && !pixels->rgba) return seam_runtime::null_argument(diagnostic, function, "pixels->rgba");
    if (pixels && !seam_asset_image(asset, nullptr))
        return fail(diagnostic, SEAM_ERROR_INVALID_ARGUMENT, "%s: pixels given for an asset without an IMAG section", function);
    return create_renderer(asset, options, pixels, out, diagnostic);
}

void seam_renderer_destroy(seam_renderer* r) {
    if (!r) return;
    if (r->program) glDeleteProgram(r->program);
    if (r->vbo) glDeleteBuffers(1, &r->vbo);
    if (r->ibo) glDeleteBuffers(1, &r->ibo);
    if (r->vao) glDeleteVertexArrays(1, &r->vao);
    if (r->texture) glDeleteTextures(1, &r->texture);
    if (r->quad_program) glDeleteProgram(r->quad_program);
    if (r->quad_vbo) glDeleteBuffers(1, &r->quad_vbo);
    if (r->quad_vao) glDeleteVertexArrays(1, &r->quad_vao);
    const Allocator allocator = r->allocator;
    allocator.release(r->source_vertex);
    allocator.release(r);
}

int seam_renderer_gles_version(const seam_renderer* r) { return r ? r->gles : 0; }

void seam_renderer_mesh_color(const seam_renderer* r, float out_rgba[4]) {
    if (!out_rgba) return;
    if (r) memcpy(out_rgba, r->color, sizeof r->color);
    else memset(out_rgba, 0, 4 * sizeof(float));  // a caller's bug: transparent black
}

seam_result seam_renderer_draw(seam_renderer* r, const seam_frame* frame, const seam_camera* camera) {
    if (!r || !frame || !camera) return SEAM_ERROR_INVALID_ARGUMENT;  // a caller's bug
    const bool restore = !(r->flags & SEAM_RENDER_NO_STATE_RESTORE);
    SavedState saved;
    if (restore) saved.save(r->context_gles);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->texture);
    // With the cross-fade, progress 0 is the image alone and the mesh fades in under it until the span.
    const float opacity = r->quad_program ? seam_runtime::crossfade_opacity(frame->progress, r->crossfade_span) : 0.0f;
    if (opacity < 1.0f) draw_mesh(r, frame, camera);
    if (opacity > 0.0f) draw_image_quad(r, camera, opacity);
    if (restore) saved.restore(r->context_gles);
    else if (r->context_gles >= 3) glBindVertexArray(0);
    return SEAM_OK;
}

seam_result seam_renderer_capture_positions(seam_renderer* r, const seam_frame* frame, float* out_xyz) {
    if (!r || !frame || !out_xyz) return SEAM_ERROR_INVALID_ARGUMENT;  // a caller's bug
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
