#include "cases/aniso/textured_bands.hpp"

#include <algorithm>
#include <cmath>

#include "cases/common/portable.hpp"

namespace glassay::cases::aniso {

std::vector<Band> layoutBands(const std::vector<Footprint>& footprints, int width, int height) {
    std::vector<Band> bands;
    const int n = static_cast<int>(footprints.size());
    for (int i = 0; i < n; ++i) {
        Band b;
        b.footprint = footprints[i];
        b.y0 = height * i / n;
        b.y1 = height * (i + 1) / n;
        const glm::dvec2 centre(width / 2.0, (b.y0 + b.y1) / 2.0);
        // A fixed, non-integer offset, so pixel centres do not land on texel centres.
        b.map = ref::footprint(footprints[i].scaleX, footprints[i].scaleY, footprints[i].angleDeg,
                               {0.0, 0.0});
        b.map.origin = glm::dvec2(0.37, 0.21) - (centre.x * b.map.dx + centre.y * b.map.dy);
        bands.push_back(b);
    }
    return bands;
}

const Band* judgedBand(const std::vector<Band>& bands, int y) {
    for (const Band& b : bands) {
        const analysis::aniso::RowSpan rows = judgedRows(b);
        if (y >= rows.y0 && y < rows.y1) return &b;
    }
    return nullptr;
}

analysis::aniso::RowSpan judgedRows(const Band& b) {
    return {b.y0 + 2, b.y1 - 2};
}

std::vector<analysis::aniso::RowSpan> judgedRows(const std::vector<Band>& bands) {
    std::vector<analysis::aniso::RowSpan> rows;
    for (const Band& b : bands) rows.push_back(judgedRows(b));
    return rows;
}

gl::Texture uploadMipChain(const gl::Api& gl, const ref::MipChain& chain) {
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0; l < chain.levelCount(); ++l) {
        const auto& lv = chain.levels[l];
        gl.TexImage2D(GL_TEXTURE_2D, l, gl.es() ? GL_RGBA : GL_RGBA8, lv.width, lv.height, 0,
                      GL_RGBA, GL_UNSIGNED_BYTE, lv.rgba.data());
    }
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return tex;
}

gl::Texture uploadFilteredMipChain(const gl::Api& gl, const ref::MipChain& chain,
                                   ref::MinFilter filter) {
    gl::Texture tex = uploadMipChain(gl, chain);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(glMinFilter(filter)));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(glMagFilter(filter)));
    return tex;
}

void setUpWindowTexturing(const gl::Api& gl, int width, int height) {
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    ortho(gl, 0, static_cast<float>(width), 0, static_cast<float>(height), -1, 1);
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
    gl.Enable(GL_TEXTURE_2D);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

void WindowQuads::corner(float x, float y, std::initializer_list<float> texCoord) {
    xy.insert(xy.end(), {x, y});
    st.insert(st.end(), texCoord);
}

namespace {

// The ES 1.1 path: each quad as the triangles (0,1,2) and (0,2,3).
void drawQuadsFromArrays(const gl::Api& gl, const WindowQuads& q) {
    std::vector<float> xy, st;
    const std::size_t corners = q.xy.size() / 2;
    for (std::size_t first = 0; first + 4 <= corners; first += 4)
        for (std::size_t k : {0, 1, 2, 0, 2, 3}) {
            const std::size_t c = first + k;
            xy.insert(xy.end(), q.xy.begin() + 2 * c, q.xy.begin() + 2 * c + 2);
            st.insert(st.end(), q.st.begin() + q.stSize * c, q.st.begin() + q.stSize * (c + 1));
        }
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.VertexPointer(2, GL_FLOAT, 0, xy.data());
    gl.TexCoordPointer(q.stSize, GL_FLOAT, 0, st.data());
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xy.size() / 2));
    gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.DisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

void drawWindowQuads(const gl::Api& gl, const WindowQuads& q) {
    if (gl.es()) return drawQuadsFromArrays(gl, q);
    gl.Begin(GL_QUADS);
    for (std::size_t c = 0; c < q.xy.size() / 2; ++c) {
        const float* t = &q.st[q.stSize * c];
        if (q.stSize == 4)
            gl.TexCoord4f(t[0], t[1], t[2], t[3]);
        else
            gl.TexCoord2f(t[0], t[1]);
        gl.Vertex2f(q.xy[2 * c], q.xy[2 * c + 1]);
    }
    gl.End();
}

void drawBands(const gl::Api& gl, const std::vector<Band>& bands, int width, int height,
               int baseWidth, int baseHeight) {
    setUpWindowTexturing(gl, width, height);
    WindowQuads quads;
    for (const Band& b : bands) {
        const double xs[4] = {0, static_cast<double>(width), static_cast<double>(width), 0};
        const double ys[4] = {static_cast<double>(b.y0), static_cast<double>(b.y0),
                              static_cast<double>(b.y1), static_cast<double>(b.y1)};
        for (int k = 0; k < 4; ++k) {
            const glm::dvec2 uv = b.map.at(xs[k], ys[k]);
            quads.corner(
                static_cast<float>(xs[k]), static_cast<float>(ys[k]),
                {static_cast<float>(uv.x / baseWidth), static_cast<float>(uv.y / baseHeight)});
        }
    }
    drawWindowQuads(gl, quads);
    gl.Disable(GL_TEXTURE_2D);
}

GLenum glMinFilter(ref::MinFilter f) {
    switch (f) {
        case ref::MinFilter::Nearest:
            return GL_NEAREST;
        case ref::MinFilter::Linear:
            return GL_LINEAR;
        case ref::MinFilter::LinearMipmapNearest:
            return GL_LINEAR_MIPMAP_NEAREST;
        case ref::MinFilter::LinearMipmapLinear:
            return GL_LINEAR_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
}

GLenum glMagFilter(ref::MinFilter f) {
    return f == ref::MinFilter::Nearest ? GL_NEAREST : GL_LINEAR;
}

double coordinateError(double u, double v, int baseWidth) {
    return 1e-5 * (std::max(std::abs(u), std::abs(v)) + baseWidth);
}

}  // namespace glassay::cases::aniso
