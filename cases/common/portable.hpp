#pragma once
// The calls that desktop GL and OpenGL ES 1.1 spell differently, for the cases that run on both.
// Desktop keeps exactly the calls it made before ES existed here (glOrtho in double, glTexGeni
// per coordinate), so its verdicts do not move; ES gets its own entry points
// (es_full_spec_1.1 section 2.1.2 and OES_texture_cube_map).
#include "harness/case.hpp"
#include "harness/gl/es_tokens.hpp"

namespace glassay::cases {

// glOrtho on desktop, glOrthof on ES 1.1.
inline void ortho(const gl::Api& gl, float l, float r, float b, float t, float n, float f) {
    if (gl.es())
        gl.Orthof(l, r, b, t, n, f);
    else
        gl.Ortho(l, r, b, t, n, f);
}

// glFrustum on desktop, glFrustumf on ES 1.1.
inline void frustum(const gl::Api& gl, float l, float r, float b, float t, float n, float f) {
    if (gl.es())
        gl.Frustumf(l, r, b, t, n, f);
    else
        gl.Frustum(l, r, b, t, n, f);
}

// glClearDepth on desktop, glClearDepthf on ES 1.1.
inline void clearDepth(const gl::Api& gl, float d) {
    if (gl.es())
        gl.ClearDepthf(d);
    else
        gl.ClearDepth(d);
}

// The texgen mode of S, T and R: three glTexGeni calls on desktop, one glTexGeniOES on
// TEXTURE_GEN_STR_OES on ES 1.1 (OES_texture_cube_map: the only coordinate it accepts).
inline void texGenMode(const gl::Api& gl, GLint mode) {
    if (gl.es()) {
        gl.TexGeni(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE, mode);
        return;
    }
    for (GLenum coord : {GL_S, GL_T, GL_R}) gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, mode);
}

// Enables (or disables) texgen of S, T and R: TEXTURE_GEN_S/T/R on desktop,
// TEXTURE_GEN_STR_OES on ES 1.1.
inline void enableTexGen(const gl::Api& gl, bool on) {
    auto set = [&](GLenum cap) { on ? gl.Enable(cap) : gl.Disable(cap); };
    if (gl.es()) {
        set(GL_TEXTURE_GEN_STR_OES);
        return;
    }
    for (GLenum cap : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R}) set(cap);
}

// Draws `count` vertices of `size` floats each as `mode` from a client array, the way ES 1.1
// draws (it has no Begin/End, es_full_spec_1.1 2.8), and leaves the vertex array disabled.
inline void drawVertexArray(const gl::Api& gl, GLenum mode, GLint size, const GLfloat* vertices,
                            GLsizei count) {
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.VertexPointer(size, GL_FLOAT, 0, vertices);
    gl.DrawArrays(mode, 0, count);
    gl.DisableClientState(GL_VERTEX_ARRAY);
}

// 16.16 fixed point, the GLfixed of ES 1.1's x-suffixed commands (es_full_spec_1.1 2.1.2).
constexpr GLfixed toFixed(double v) {
    return static_cast<GLfixed>(v * 65536.0 + (v < 0 ? -0.5 : 0.5));
}

}  // namespace glassay::cases
