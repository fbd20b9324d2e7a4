#pragma once
// How the stencil cases put triangles on screen on every API. On desktop GL and OpenGL ES 1.1:
// fixed function, identity matrices, client arrays or Begin/End. On OpenGL ES 3 and the core
// profile, which have neither (es_spec_3.2 and glspec46.core draw only through programs): one
// GLSL program per case, the position multiplied by a GLM matrix uniform (identity, so the GL
// receives exactly the clip coordinates the reference evaluates) and the colour from a uniform or
// a per-vertex attribute, drawn from a gl::VertexData.
#include <array>
#include <cstdint>
#include <optional>

#include "harness/case.hpp"
#include "harness/gl/program.hpp"
#include "reference/stencil/shadow_scene.hpp"

namespace glassay::cases::stencil {

class Painter {
  public:
    // Builds the program on the shader APIs; elsewhere there is nothing to build.
    explicit Painter(CaseContext& ctx);
    // The program did not compile or link: the case's verdict (stage and log in it).
    std::optional<Verdict> failure(const CaseContext& ctx) const;

    const gl::Api& gl;
    bool shaders() const { return gl.shaderOnly(); }

    // `t` as GL_TRIANGLES, `layers` times over; with its per-vertex colours if asked.
    void triangles(const reference::stencil::ClipTriangles& t, bool withColor,
                   int layers = 1) const;
    // `count` vertices of `size` floats (x, y[, z]) as `mode`, in the current colour.
    void vertices(GLenum mode, GLint size, const GLfloat* v, GLsizei count) const;
    // The current colour: Color4ub on fixed function, the colour uniform on the shader APIs.
    void color(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) const;
    // Flat shading of the per-vertex colours: ShadeModel where it exists; the shader's colour is
    // always `flat` (each triangle's vertices carry one colour, so the provoking one is exact).
    void flat(bool on) const;

  private:
    void use(bool vertexColors) const;
    gl::ProgramBuild build_;
    GLint transform_ = -1, color_ = -1, vertexColors_ = -1;
    mutable std::array<float, 4> current_{1, 1, 1, 1};
};

}  // namespace glassay::cases::stencil
