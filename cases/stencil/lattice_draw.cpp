#include "cases/stencil/lattice_draw.hpp"

namespace glassay::cases::stencil {

namespace rs = reference::stencil;

GLenum glFunc(rs::Func f) {
    constexpr GLenum kFuncs[] = {GL_NEVER,  GL_LESS,  GL_LEQUAL,   GL_GREATER,
                                 GL_GEQUAL, GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS};
    return kFuncs[static_cast<int>(f)];
}

GLenum glOp(rs::Op o) {
    constexpr GLenum kOps[] = {GL_KEEP, GL_ZERO,   GL_REPLACE,   GL_INCR,
                               GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
    return kOps[static_cast<int>(o)];
}

void prepareLattice(const gl::Api& gl, const rs::Lattice& l) {
    const core::Image8 start = l.startImage();
    const std::vector<float> depth = l.depthImage();
    // DrawPixels(DEPTH_COMPONENT) fragments meet the stencil test like any other: keep it off.
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
    // (-1, -1) maps to window (0, 0) exactly under identity matrices and the full viewport.
    gl.RasterPos2f(-1, -1);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Stencil indices bypass every per-fragment operation but scissor and ownership and are
    // written through the front write mask (4.3.1).
    gl.StencilMask(0xFF);
    gl.DrawPixels(l.width, l.height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, start.data.data());
    // Depth fragments from DrawPixels do go through the depth test (3.6.4, 4.1.6): ALWAYS, so each
    // value lands; colour writes are off so the raster colour does not.
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_ALWAYS);
    gl.DepthMask(GL_TRUE);
    gl.DrawPixels(l.width, l.height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_STENCIL_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
}

void drawTile(const gl::Api& gl, const core::Rect& tile, bool clockwise) {
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(tile.x, tile.y, tile.width, tile.height);
    gl.Color4ub(255, 255, 255, 255);
    // One triangle, no shared edges: every pixel of the tile gets exactly one fragment.
    gl.Begin(GL_TRIANGLES);
    gl.Vertex3f(-1, -1, 0);
    if (clockwise) {
        gl.Vertex3f(-1, 3, 0);
        gl.Vertex3f(3, -1, 0);
    } else {
        gl.Vertex3f(3, -1, 0);
        gl.Vertex3f(-1, 3, 0);
    }
    gl.End();
    gl.Disable(GL_SCISSOR_TEST);
}

void setBothFaces(const gl::Api& gl, const rs::FaceState& s) {
    gl.StencilFunc(glFunc(s.func), s.ref, s.valueMask);
    gl.StencilOp(glOp(s.sfail), glOp(s.dpfail), glOp(s.dppass));
    gl.StencilMask(s.writeMask);
}

void resetStencilState(const gl::Api& gl) {
    setBothFaces(gl, rs::FaceState{});
    gl.FrontFace(GL_CCW);
}

}  // namespace glassay::cases::stencil
