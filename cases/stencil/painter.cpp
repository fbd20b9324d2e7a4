#include "cases/stencil/painter.hpp"

#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "cases/common/glsl.hpp"
#include "cases/common/portable.hpp"

namespace glassay::cases::stencil {

namespace {

// gl_Position = transform * position: with transform the identity every product is exact
// (1 * x + 0 * y ... = x), so the clip coordinates are the reference's floats.
constexpr const char* kVertex = R"(in vec4 position;
in vec4 color;
uniform mat4 transform;
uniform vec4 uniformColor;
uniform bool vertexColors;
flat out vec4 vColor;
void main() {
    gl_Position = transform * position;
    vColor = vertexColors ? color : uniformColor;
}
)";
constexpr const char* kFragment = R"(flat in vec4 vColor;
out vec4 fragColor;
void main() {
    fragColor = vColor;
}
)";

float unorm(std::uint8_t c) {
    // c / 255 converts back to c exactly (es_spec_3.2 2.3.5.2, glspec46.core 2.3.5.2).
    return static_cast<float>(c) / 255.0f;
}

}  // namespace

Painter::Painter(CaseContext& ctx) : gl(ctx.gl) {
    if (!shaders()) return;
    auto t = ctx.phase(Phase::Setup);
    build_ = gl::buildProgram(gl, glslHeader(ctx) + kVertex, glslHeader(ctx) + kFragment,
                              {"position", "color"});
    if (!build_) return;
    transform_ = build_.program->uniform("transform");
    color_ = build_.program->uniform("uniformColor");
    vertexColors_ = build_.program->uniform("vertexColors");
    build_.program->use();
    const glm::mat4 identity(1.0f);
    gl.UniformMatrix4fv(transform_, 1, GL_FALSE, glm::value_ptr(identity));
    gl.Uniform4f(color_, 1, 1, 1, 1);
    gl.UseProgram(0);
}

std::optional<Verdict> Painter::failure(const CaseContext& ctx) const {
    if (!shaders() || build_) return std::nullopt;
    return buildFailure(ctx, build_, "the stencil cases' flat-colour program");
}

void Painter::use(bool vertexColors) const {
    build_.program->use();
    gl.Uniform1i(vertexColors_, vertexColors ? 1 : 0);
    gl.Uniform4f(color_, current_[0], current_[1], current_[2], current_[3]);
}

void Painter::triangles(const reference::stencil::ClipTriangles& t, bool withColor,
                        int layers) const {
    if (!shaders()) {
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
        return;
    }
    std::vector<GLfloat> data;
    data.reserve(t.vertices.size() * (withColor ? 8 : 4));
    for (std::size_t v = 0; v < t.vertices.size(); ++v) {
        for (int c = 0; c < 4; ++c) data.push_back(t.vertices[v][c]);
        if (withColor)
            for (int c = 0; c < 4; ++c) data.push_back(unorm(t.colors[v][c]));
    }
    use(withColor);
    std::optional<gl::VertexData> vd;
    if (withColor)
        vd.emplace(gl, data, std::initializer_list<gl::Attribute>{{0, 4}, {1, 4}});
    else
        vd.emplace(gl, data, std::initializer_list<gl::Attribute>{{0, 4}});
    for (int i = 0; i < layers; ++i) vd->draw(GL_TRIANGLES);
    gl.UseProgram(0);
}

void Painter::vertices(GLenum mode, GLint size, const GLfloat* v, GLsizei count) const {
    if (!shaders()) {
        drawVertexArray(gl, mode, size, v, count);
        return;
    }
    use(false);
    const gl::VertexData vd(gl, {v, static_cast<std::size_t>(size * count)}, {{0, size}});
    vd.draw(mode);
    gl.UseProgram(0);
}

void Painter::color(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) const {
    if (!shaders()) {
        gl.Color4ub(r, g, b, a);
        return;
    }
    current_ = {unorm(r), unorm(g), unorm(b), unorm(a)};
}

void Painter::flat(bool on) const {
    if (!shaders()) gl.ShadeModel(on ? GL_FLAT : GL_SMOOTH);
}

}  // namespace glassay::cases::stencil
