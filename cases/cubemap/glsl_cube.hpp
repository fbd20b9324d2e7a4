#pragma once
// The GLSL path of the cube sampling cases (OpenGL ES 3, core profile): one program that draws
// triangles at window positions with a per-vertex direction, sampled in the fragment shader by
// texture(), textureLod() or textureGrad() (GLSL ES 3.20 8.9.2, GLSL 4.60 8.9.2), chosen by a
// uniform so that a case builds one program whatever it draws. The direction is interpolated
// exactly as (s t r) is on the fixed-function path (every clip w 1), so the same reference
// (reference/cubemap/pixel_expectations.hpp) judges it.
#include <span>

#include <glm/vec3.hpp>

#include "harness/case.hpp"
#include "harness/gl/program.hpp"
#include "reference/cubemap/pixel_expectations.hpp"

namespace glassay::cases::cubemap {

enum class CubeLookup : int { Texture = 0, TextureLod = 1, TextureGrad = 2 };

// Explicit gradients of one triangle for textureGrad: (dP/dx, dP/dy) in direction space.
struct CubeGradient {
    glm::vec3 dPdx{0}, dPdy{0};
};

// The sampling program: attributes position (window pixels), direction, dPdx, dPdy; the
// samplerCube on unit 0.
gl::ProgramBuild buildCubeSampler(const CaseContext& ctx);

// Draws `triangles` with the program in use. lod is textureLod's; `gradients` has one entry per
// triangle for textureGrad (empty otherwise).
void drawGlslCubeTriangles(const CaseContext& ctx, const gl::Program& program,
                           std::span<const reference::cubemap::CubeTriangle> triangles,
                           CubeLookup lookup = CubeLookup::Texture, float lod = 0,
                           std::span<const CubeGradient> gradients = {});

// The eye-space REFLECTION_MAP program of the texgen cases in GLSL: the vertex shader computes
// u = normalize(eye position), nf = normal matrix * normal (normalized or not) and the direction
// reflect(u, nf) (GLSL ES 3.20 8.5: I - 2 dot(N, I) N, the formula of glspec21 2.11.4), the
// fragment shader samples texture(cube, interpolated direction). Attributes position, normal;
// uniforms modelview, projection, normalMatrix, normalizeNormal.
gl::ProgramBuild buildReflectProgram(const CaseContext& ctx);

// reflect() per fragment: the vertex shader writes the eye-space position (modelview * p) and
// normal (normalMatrix * n), the fragment shader samples texture(cube, reflect(normalize(p),
// normalize(n))) in highp (reference/cubemap/fragment_reflect.hpp). Attributes position, normal;
// uniforms modelview, projection, normalMatrix.
gl::ProgramBuild buildFragmentReflectProgram(const CaseContext& ctx);

}  // namespace glassay::cases::cubemap
