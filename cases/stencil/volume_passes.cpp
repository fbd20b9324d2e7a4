#include "cases/stencil/volume_passes.hpp"

#include "cases/stencil/volume_draw.hpp"

namespace glassay::cases::stencil {

namespace {

using reference::stencil::ClipTriangles;

void draw(const Painter& painter, const CulledPasses& p, const ClipTriangles& t, int layers) {
    const gl::Api& gl = painter.gl;
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(p.backFacesFirst ? GL_FRONT : GL_BACK);
    gl.StencilOp(p.first.sfail, p.first.dpfail, p.first.dppass);
    drawTriangles(painter, t, false, layers);
    gl.CullFace(p.backFacesFirst ? GL_BACK : GL_FRONT);
    gl.StencilOp(p.second.sfail, p.second.dpfail, p.second.dppass);
    drawTriangles(painter, t, false, layers);
}

void draw(const Painter& painter, const OnePass& p, const ClipTriangles& t, int layers) {
    const gl::Api& gl = painter.gl;
    gl.StencilOp(p.ops.sfail, p.ops.dpfail, p.ops.dppass);
    drawTriangles(painter, t, false, layers);
}

void setFace(const gl::Api& gl, TwoSidedApi api, const FaceOps& f) {
    switch (api) {
        case TwoSidedApi::Gl20:
            gl.StencilOpSeparate(f.face, f.ops.sfail, f.ops.dpfail, f.ops.dppass);
            break;
        case TwoSidedApi::Ext:
            gl.ActiveStencilFaceEXT(f.face);
            // Under EXT_stencil_two_side the back face has its own func and mask too.
            if (f.face == GL_BACK) {
                gl.StencilFunc(GL_ALWAYS, 0, 0xFF);
                gl.StencilMask(0xFF);
            }
            gl.StencilOp(f.ops.sfail, f.ops.dpfail, f.ops.dppass);
            break;
        case TwoSidedApi::Ati:
            gl.StencilOpSeparateATI(f.face, f.ops.sfail, f.ops.dpfail, f.ops.dppass);
            break;
    }
}

void draw(const Painter& painter, const TwoSidedPass& p, const ClipTriangles& t, int layers) {
    const gl::Api& gl = painter.gl;
    if (p.api == TwoSidedApi::Ext) gl.Enable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    if (p.api == TwoSidedApi::Ati) gl.StencilFuncSeparateATI(GL_ALWAYS, GL_ALWAYS, 0, 0xFF);
    setFace(gl, p.api, p.first);
    setFace(gl, p.api, p.second);
    drawTriangles(painter, t, false, layers);
    if (p.api == TwoSidedApi::Ext) gl.Disable(GL_STENCIL_TEST_TWO_SIDE_EXT);
}

}  // namespace

void drawPasses(const Painter& painter, const VolumePasses& passes, const ClipTriangles& volumes,
                int layers) {
    std::visit([&](const auto& p) { draw(painter, p, volumes, layers); }, passes);
}

}  // namespace glassay::cases::stencil
