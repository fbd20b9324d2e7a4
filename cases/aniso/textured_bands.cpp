#include "cases/aniso/textured_bands.hpp"

#include <algorithm>
#include <cmath>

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
        gl.TexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, lv.width, lv.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      lv.rgba.data());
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
    gl.Ortho(0, width, 0, height, -1, 1);
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
    gl.Enable(GL_TEXTURE_2D);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

void drawBands(const gl::Api& gl, const std::vector<Band>& bands, int width, int height,
               int baseWidth, int baseHeight) {
    setUpWindowTexturing(gl, width, height);
    gl.Begin(GL_QUADS);
    for (const Band& b : bands) {
        const double xs[4] = {0, static_cast<double>(width), static_cast<double>(width), 0};
        const double ys[4] = {static_cast<double>(b.y0), static_cast<double>(b.y0),
                              static_cast<double>(b.y1), static_cast<double>(b.y1)};
        for (int k = 0; k < 4; ++k) {
            const glm::dvec2 uv = b.map.at(xs[k], ys[k]);
            gl.TexCoord2f(static_cast<float>(uv.x / baseWidth),
                          static_cast<float>(uv.y / baseHeight));
            gl.Vertex2f(static_cast<float>(xs[k]), static_cast<float>(ys[k]));
        }
    }
    gl.End();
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
