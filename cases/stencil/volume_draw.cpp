#include "cases/stencil/volume_draw.hpp"

namespace glassay::cases::stencil {

void drawTriangles(const gl::Api& gl, const reference::stencil::ClipTriangles& t, bool withColor,
                   int layers) {
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.VertexPointer(4, GL_FLOAT, 0, t.vertices.data());
    if (withColor) {
        gl.EnableClientState(GL_COLOR_ARRAY);
        gl.ColorPointer(4, GL_UNSIGNED_BYTE, 0, t.colors.data());
    }
    for (int i = 0; i < layers; ++i)
        gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(t.vertices.size()));
    gl.DisableClientState(GL_COLOR_ARRAY);
    gl.DisableClientState(GL_VERTEX_ARRAY);
}

void drawScene(const gl::Api& gl, const reference::stencil::ClipTriangles& scene) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    // Flat: each triangle's colour is exact, whatever the interpolation.
    gl.ShadeModel(GL_FLAT);
    drawTriangles(gl, scene, true);
    gl.ShadeModel(GL_SMOOTH);
}

void beginVolumes(const gl::Api& gl) {
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_ALWAYS, 0, 0xFF);
    gl.StencilMask(0xFF);
    gl.Disable(GL_CULL_FACE);
}

void endVolumes(const gl::Api& gl) {
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    gl.StencilMask(0xFF);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    gl.FrontFace(GL_CCW);
}

}  // namespace glassay::cases::stencil
