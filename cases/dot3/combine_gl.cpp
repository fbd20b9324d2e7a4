#include "cases/dot3/combine_gl.hpp"

#include <array>

#include <fmt/format.h>

#include "cases/common/portable.hpp"
#include "harness/gl/enum_names.hpp"

namespace glassay::cases::dot3 {

GLenum glFunction(ref::Function f, ref::TokenSet tokens) {
    const bool ext = tokens == ref::TokenSet::Ext;
    switch (f) {
        case ref::Function::Replace:
            return GL_REPLACE;
        case ref::Function::Modulate:
            return GL_MODULATE;
        case ref::Function::Add:
            return GL_ADD;
        case ref::Function::AddSigned:
            return GL_ADD_SIGNED;
        case ref::Function::Interpolate:
            return GL_INTERPOLATE;
        case ref::Function::Subtract:
            return GL_SUBTRACT;
        case ref::Function::Dot3Rgb:
            return ext ? GL_DOT3_RGB_EXT : GL_DOT3_RGB;
        case ref::Function::Dot3Rgba:
            return ext ? GL_DOT3_RGBA_EXT : GL_DOT3_RGBA;
    }
    return GL_NONE;
}

GLenum glOperand(ref::Operand o) {
    switch (o) {
        case ref::Operand::SrcColor:
            return GL_SRC_COLOR;
        case ref::Operand::OneMinusSrcColor:
            return GL_ONE_MINUS_SRC_COLOR;
        case ref::Operand::SrcAlpha:
            return GL_SRC_ALPHA;
        case ref::Operand::OneMinusSrcAlpha:
            return GL_ONE_MINUS_SRC_ALPHA;
    }
    return GL_NONE;
}

GLenum glSource(const ref::Argument& a) {
    switch (a.source) {
        case ref::Source::Texture:
            return GL_TEXTURE;
        case ref::Source::TextureUnit:
            return GL_TEXTURE0 + a.unit;
        case ref::Source::Constant:
            return GL_CONSTANT;
        case ref::Source::PrimaryColor:
            return GL_PRIMARY_COLOR;
        case ref::Source::Previous:
            return GL_PREVIOUS;
    }
    return GL_NONE;
}

GLint texEnvInt(const gl::Api& gl, GLenum pname) {
    GLint v = -1;
    gl.GetTexEnviv(GL_TEXTURE_ENV, pname, &v);
    return v;
}

std::string tokenName(GLenum e) {
    switch (e) {
        case GL_REPLACE:
            return "REPLACE";
        case GL_MODULATE:
            return "MODULATE";
        case GL_ADD:
            return "ADD";
        case GL_ADD_SIGNED:
            return "ADD_SIGNED";
        case GL_INTERPOLATE:
            return "INTERPOLATE";
        case GL_SUBTRACT:
            return "SUBTRACT";
        case GL_DOT3_RGB:
            return "DOT3_RGB";
        case GL_DOT3_RGBA:
            return "DOT3_RGBA";
        case GL_DOT3_RGB_EXT:
            return "DOT3_RGB_EXT";
        case GL_DOT3_RGBA_EXT:
            return "DOT3_RGBA_EXT";
        case GL_SRC_COLOR:
            return "SRC_COLOR";
        case GL_ONE_MINUS_SRC_COLOR:
            return "ONE_MINUS_SRC_COLOR";
        case GL_SRC_ALPHA:
            return "SRC_ALPHA";
        case GL_ONE_MINUS_SRC_ALPHA:
            return "ONE_MINUS_SRC_ALPHA";
        case GL_TEXTURE:
            return "TEXTURE";
        case GL_CONSTANT:
            return "CONSTANT";
        case GL_PRIMARY_COLOR:
            return "PRIMARY_COLOR";
        case GL_PREVIOUS:
            return "PREVIOUS";
        case GL_RGB_SCALE:
            return "RGB_SCALE";
        case GL_ALPHA_SCALE:
            return "ALPHA_SCALE";
        case GL_SRC0_RGB:
            return "SRC0_RGB";
        case GL_OPERAND0_ALPHA:
            return "OPERAND0_ALPHA";
        case GL_OPERAND1_ALPHA:
            return "OPERAND1_ALPHA";
        case GL_OPERAND2_ALPHA:
            return "OPERAND2_ALPHA";
        default:
            break;
    }
    if (e >= GL_TEXTURE0 && e < GL_TEXTURE0 + 32) return fmt::format("TEXTURE{}", e - GL_TEXTURE0);
    return gl::enumName(e);
}

namespace {

std::string name(GLenum e) {
    return tokenName(e);
}

int argCount(ref::Function f) {
    switch (f) {
        case ref::Function::Replace:
            return 1;
        case ref::Function::Interpolate:
            return 3;
        default:
            return 2;
    }
}

std::string args(const std::array<ref::Argument, 3>& a, int n) {
    std::string out;
    for (int i = 0; i < n; ++i)
        out += fmt::format("{}{} {}", i ? ", " : "", name(glSource(a[i])),
                           name(glOperand(a[i].operand)));
    return out;
}

}  // namespace

std::string describeStage(const ref::Stage& s) {
    std::string out = fmt::format("{}({}) x{}", name(glFunction(s.rgb, s.tokens)),
                                  args(s.rgbArgs, argCount(s.rgb)), s.rgbScale);
    if (s.rgb != ref::Function::Dot3Rgba)
        out += fmt::format(", alpha {}({}) x{}", name(glFunction(s.alpha, s.tokens)),
                           args(s.alphaArgs, argCount(s.alpha)), s.alphaScale);
    else
        out += fmt::format(", ALPHA_SCALE {}", s.alphaScale);
    if (s.constant[0].hi > 0 || s.constant[3].hi > 0)
        out += fmt::format(", constant ({:.0f}, {:.0f}, {:.0f}, {:.0f})", s.constant[0].lo * 255,
                           s.constant[1].lo * 255, s.constant[2].lo * 255, s.constant[3].lo * 255);
    return out;
}

void applyStage(const gl::Api& gl, int unit, const ref::Stage& s) {
    static constexpr GLenum kSrcRgb[] = {GL_SRC0_RGB, GL_SRC1_RGB, GL_SRC2_RGB};
    static constexpr GLenum kSrcAlpha[] = {GL_SRC0_ALPHA, GL_SRC1_ALPHA, GL_SRC2_ALPHA};
    static constexpr GLenum kOpRgb[] = {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
    static constexpr GLenum kOpAlpha[] = {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(glFunction(s.rgb, s.tokens)));
    gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(glFunction(s.alpha, s.tokens)));
    for (int i = 0; i < 3; ++i) {
        gl.TexEnvi(GL_TEXTURE_ENV, kSrcRgb[i], static_cast<GLint>(glSource(s.rgbArgs[i])));
        gl.TexEnvi(GL_TEXTURE_ENV, kOpRgb[i], static_cast<GLint>(glOperand(s.rgbArgs[i].operand)));
        gl.TexEnvi(GL_TEXTURE_ENV, kSrcAlpha[i], static_cast<GLint>(glSource(s.alphaArgs[i])));
        gl.TexEnvi(GL_TEXTURE_ENV, kOpAlpha[i],
                   static_cast<GLint>(glOperand(s.alphaArgs[i].operand)));
    }
    gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, static_cast<GLfloat>(s.rgbScale));
    gl.TexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, static_cast<GLfloat>(s.alphaScale));
    // Bytes b/255 as floats: the GL converts them back to exactly b (2.14.9 representation).
    const GLfloat constant[4] = {
        static_cast<GLfloat>(s.constant[0].lo), static_cast<GLfloat>(s.constant[1].lo),
        static_cast<GLfloat>(s.constant[2].lo), static_cast<GLfloat>(s.constant[3].lo)};
    gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
}

GLint rgbaInternalFormat(const gl::Api& gl) {
    return gl.es() ? GL_RGBA : GL_RGBA8;
}

gl::Texture bindTexture(const gl::Api& gl, int unit, const core::Image8& rgba) {
    gl::Texture tex(gl);
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, rgbaInternalFormat(gl), rgba.width, rgba.height, 0, GL_RGBA,
                  GL_UNSIGNED_BYTE, rgba.data.data());
    setNearestClampToEdge(gl, GL_TEXTURE_2D);
    gl.Enable(GL_TEXTURE_2D);
    return tex;
}

void setNearestClampToEdge(const gl::Api& gl, GLenum target) {
    gl.TexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void windowProjection(const gl::Api& gl, int w, int h) {
    gl.Viewport(0, 0, w, h);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    ortho(gl, 0, static_cast<float>(w), 0, static_cast<float>(h), -1, 1);
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
}

void drawMesh(const gl::Api& gl, const ref::Mesh& mesh, int units, Span span) {
    drawMesh(gl, mesh, std::vector<UnitCoords>(static_cast<std::size_t>(units), {false, span}));
}

void drawMesh(const gl::Api& gl, const ref::Mesh& mesh, const std::vector<UnitCoords>& units,
              const std::vector<std::array<float, 4>>& eye) {
    const int n = static_cast<int>(units.size());
    std::vector<GLfloat> pos;
    std::vector<std::vector<GLfloat>> tc(units.size());
    std::vector<GLubyte> col;
    for (const auto& tri : mesh.triangles)
        for (int v : tri) {
            const auto p = mesh.positions[v];
            if (eye.empty())
                pos.insert(pos.end(), {static_cast<GLfloat>(p.x), static_cast<GLfloat>(p.y)});
            else
                pos.insert(pos.end(), eye[v].begin(), eye[v].end());
            for (int u = 0; u < n; ++u) {
                const Span sp = units[u].span;
                if (units[u].fromMesh) {
                    const auto c = mesh.texcoords[v];
                    tc[u].insert(tc[u].end(), {static_cast<GLfloat>(c.x), static_cast<GLfloat>(c.y),
                                               static_cast<GLfloat>(c.z)});
                } else {
                    tc[u].insert(tc[u].end(), {static_cast<GLfloat>((p.x - sp.x0) / sp.w),
                                               static_cast<GLfloat>((p.y - sp.y0) / sp.h), 0.f});
                }
            }
            for (int c : mesh.colors[v]) col.push_back(static_cast<GLubyte>(c));
        }
    const int posSize = eye.empty() ? 2 : 4;
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.VertexPointer(posSize, GL_FLOAT, 0, pos.data());
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(4, GL_UNSIGNED_BYTE, 0, col.data());
    for (int u = 0; u < n; ++u) {
        gl.ClientActiveTexture(GL_TEXTURE0 + u);
        gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
        gl.TexCoordPointer(3, GL_FLOAT, 0, tc[u].data());
    }
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(pos.size() / posSize));
    for (int u = 0; u < n; ++u) {
        gl.ClientActiveTexture(GL_TEXTURE0 + u);
        gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    gl.ClientActiveTexture(GL_TEXTURE0);
    gl.DisableClientState(GL_COLOR_ARRAY);
    gl.DisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace glassay::cases::dot3
