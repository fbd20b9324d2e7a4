#include "cases/stencil/lattice_draw.hpp"

#include <algorithm>
#include <vector>

#include "cases/common/portable.hpp"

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

namespace {

// Two triangles per window-space rectangle [x0, x1) x [y0, y1), in clip coordinates under
// identity matrices, at clip z `z`.
struct Rects {
    int width, height;
    float z;
    std::vector<GLfloat> xyz;
    void add(int x0, int y0, int x1, int y1) {
        auto cx = [this](int x) { return 2.0f * static_cast<float>(x) / width - 1.0f; };
        auto cy = [this](int y) { return 2.0f * static_cast<float>(y) / height - 1.0f; };
        const GLfloat l = cx(x0), r = cx(std::min(x1, width)), b = cy(y0),
                      t = cy(std::min(y1, height));
        for (GLfloat v : {l, b, z, r, b, z, l, t, z, l, t, z, r, b, z, r, t, z}) xyz.push_back(v);
    }
    void draw(const Painter& p) const {
        p.vertices(GL_TRIANGLES, 3, xyz.data(), static_cast<GLsizei>(xyz.size() / 3));
    }
};

// The pixels whose start value has bit `bit` set: bits 0-3 come from x % 16, bits 4-7 from
// y % 16 (Lattice::start), so each bit is a set of stripes 2^(bit % 4) pixels wide.
Rects bitStripes(const rs::Lattice& l, int bit) {
    Rects r{l.width, l.height, 0.0f, {}};
    const int run = 1 << (bit % 4), extent = bit < 4 ? l.width : l.height;
    for (int at = run; at < extent; at += 2 * run)
        bit < 4 ? r.add(at, 0, at + run, l.height) : r.add(0, at, l.width, at + run);
    return r;
}

// OpenGL ES 1.1 has no DrawPixels (es_full_spec_1.1 3.6 keeps only PixelStorei): the start
// values are written by writeStartValues; the depths by clearing to 1 and drawing the
// depth-failing halves at window depth 0 (clip z -1) with DepthFunc(ALWAYS).
void prepareLatticeEs(const Painter& p, const rs::Lattice& l) {
    const gl::Api& gl = p.gl;
    gl.Disable(GL_SCISSOR_TEST);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.ClearColor(0, 0, 0, 0);
    clearDepth(gl, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    writeStartValues(p, l);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.Disable(GL_STENCIL_TEST);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_ALWAYS);
    gl.DepthMask(GL_TRUE);
    Rects failing{l.width, l.height, -1.0f, {}};
    for (int x = 0; x < l.width; x += rs::kTileWidth) failing.add(x, 0, x + 16, l.height);
    failing.draw(p);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_STENCIL_TEST);
}

}  // namespace

void writeStartValues(const Painter& p, const rs::Lattice& l) {
    const gl::Api& gl = p.gl;
    gl.Disable(GL_SCISSOR_TEST);
    gl.StencilMask(0xFF);
    gl.ClearStencil(0);
    gl.Clear(GL_STENCIL_BUFFER_BIT);
    if (!p.shaders()) {
        gl.MatrixMode(GL_PROJECTION);
        gl.LoadIdentity();
        gl.MatrixMode(GL_MODELVIEW);
        gl.LoadIdentity();
    }
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
    // With the depth test off the stencil is updated as if it passed (4.1.6).
    gl.Disable(GL_DEPTH_TEST);
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_ALWAYS, 0xFF, 0xFF);
    gl.StencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    for (int bit = 0; bit < 8; ++bit) {
        gl.StencilMask(1u << bit);
        bitStripes(l, bit).draw(p);
    }
    gl.StencilMask(0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    gl.StencilFunc(GL_ALWAYS, 0, 0xFF);
    gl.Disable(GL_STENCIL_TEST);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void drawWindowRect(const Painter& p, int width, int height, const core::Rect& r) {
    Rects rects{width, height, 0.0f, {}};
    rects.add(r.x, r.y, r.x + r.width, r.y + r.height);
    rects.draw(p);
}

void prepareLattice(const Painter& p, const rs::Lattice& l) {
    const gl::Api& gl = p.gl;
    // ES 3 and the core profile have no DrawPixels either (es_spec_3.2, glspec46.core chapter 18
    // keep only ReadPixels and the copies).
    if (gl.es() || p.shaders()) {
        prepareLatticeEs(p, l);
        return;
    }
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

void drawTile(const Painter& p, const core::Rect& tile, bool clockwise) {
    const gl::Api& gl = p.gl;
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(tile.x, tile.y, tile.width, tile.height);
    p.color(255, 255, 255, 255);
    // One triangle, no shared edges: every pixel of the tile gets exactly one fragment.
    if (gl.es() || p.shaders()) {
        // A vertex array: ES 1.1 has no Begin/End (es_full_spec_1.1 2.6, 2.8); on the shader APIs
        // the winding is that of gl_Position in window space (es_spec_3.2 13.7.1).
        static constexpr GLfloat kCcw[] = {-1, -1, 0, 3, -1, 0, -1, 3, 0};
        static constexpr GLfloat kCw[] = {-1, -1, 0, -1, 3, 0, 3, -1, 0};
        p.vertices(GL_TRIANGLES, 3, clockwise ? kCw : kCcw, 3);
        gl.Disable(GL_SCISSOR_TEST);
        return;
    }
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
