#include "cases/stencil/volume_draw.hpp"

namespace glassay::cases::stencil {

void drawTriangles(const Painter& p, const reference::stencil::ClipTriangles& t, bool withColor,
                   int layers) {
    p.triangles(t, withColor, layers);
}

void drawScene(const Painter& p, const reference::stencil::ClipTriangles& scene) {
    const gl::Api& gl = p.gl;
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    // Flat: each triangle's colour is exact, whatever the interpolation.
    p.flat(true);
    drawTriangles(p, scene, true);
    p.flat(false);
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
