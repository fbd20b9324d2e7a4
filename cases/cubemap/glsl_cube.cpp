#include "cases/cubemap/glsl_cube.hpp"

#include <vector>

#include "cases/common/glsl.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

// Window pixels to clip coordinates with w = 1: x_w = (x_c + 1) w / 2 (es_spec_3.2 12.5.1) is
// inverted exactly for the whole and half pixels the scenes use on power-of-two viewports.
constexpr const char* kSamplerVertex = R"(
in vec2 position;
in vec3 direction;
in vec3 dPdx;
in vec3 dPdy;
uniform vec2 viewport;
out vec3 dir;
out vec3 gradX;
out vec3 gradY;
void main() {
    dir = direction;
    gradX = dPdx;
    gradY = dPdy;
    gl_Position = vec4(position / viewport * 2.0 - 1.0, 0.0, 1.0);
}
)";

// highp samplerCube: the default sampler precision in an ES fragment shader is lowp (GLSL ES
// 3.20 4.7.4), which would let the returned texel codes lose bits.
constexpr const char* kSamplerFragment = R"(
in vec3 dir;
in vec3 gradX;
in vec3 gradY;
uniform highp samplerCube cube;
uniform int lookup;
uniform float lod;
out vec4 color;
void main() {
    if (lookup == 1)
        color = textureLod(cube, dir, lod);
    else if (lookup == 2)
        color = textureGrad(cube, dir, gradX, gradY);
    else
        color = texture(cube, dir);
}
)";

constexpr const char* kReflectVertex = R"(
in vec3 position;
in vec3 normal;
uniform mat4 modelview;
uniform mat4 projection;
uniform mat3 normalMatrix;
uniform int normalizeNormal;
out vec3 dir;
void main() {
    vec4 eye = modelview * vec4(position, 1.0);
    vec3 u = normalize(eye.xyz / eye.w);
    vec3 nf = normalMatrix * normal;
    if (normalizeNormal != 0) nf = normalize(nf);
    dir = reflect(u, nf);
    gl_Position = projection * eye;
}
)";

constexpr const char* kReflectFragment = R"(
in vec3 dir;
uniform highp samplerCube cube;
out vec4 color;
void main() {
    color = texture(cube, dir);
}
)";

// reflect() per fragment: only the eye-space position and normal are interpolated; both are
// normalized and reflected at each fragment, in highp (the header's default precision on ES).
constexpr const char* kFragmentReflectVertex = R"(
in vec3 position;
in vec3 normal;
uniform mat4 modelview;
uniform mat4 projection;
uniform mat3 normalMatrix;
out vec3 eyePosition;
out vec3 eyeNormal;
void main() {
    vec4 eye = modelview * vec4(position, 1.0);
    eyePosition = eye.xyz;
    eyeNormal = normalMatrix * normal;
    gl_Position = projection * eye;
}
)";

constexpr const char* kFragmentReflectFragment = R"(
in vec3 eyePosition;
in vec3 eyeNormal;
uniform highp samplerCube cube;
out vec4 color;
void main() {
    color = texture(cube, reflect(normalize(eyePosition), normalize(eyeNormal)));
}
)";

}  // namespace

gl::ProgramBuild buildFragmentReflectProgram(const CaseContext& ctx) {
    const std::string header = glslHeader(ctx, "highp");
    return gl::buildProgram(ctx.gl, header + kFragmentReflectVertex,
                            header + kFragmentReflectFragment, {"position", "normal"});
}

gl::ProgramBuild buildCubeSampler(const CaseContext& ctx) {
    const std::string header = glslHeader(ctx);
    return gl::buildProgram(ctx.gl, header + kSamplerVertex, header + kSamplerFragment,
                            {"position", "direction", "dPdx", "dPdy"});
}

gl::ProgramBuild buildReflectProgram(const CaseContext& ctx) {
    const std::string header = glslHeader(ctx);
    return gl::buildProgram(ctx.gl, header + kReflectVertex, header + kReflectFragment,
                            {"position", "normal"});
}

void drawGlslCubeTriangles(const CaseContext& ctx, const gl::Program& program,
                           std::span<const rc::CubeTriangle> triangles, CubeLookup lookup,
                           float lod, std::span<const CubeGradient> gradients) {
    const auto& gl = ctx.gl;
    std::vector<GLfloat> data;
    data.reserve(triangles.size() * 3 * 11);
    for (size_t k = 0; k < triangles.size(); ++k) {
        const CubeGradient g = k < gradients.size() ? gradients[k] : CubeGradient{};
        for (const auto& v : triangles[k].v)
            data.insert(data.end(), {float(v.window.x), float(v.window.y), float(v.coord.x),
                                     float(v.coord.y), float(v.coord.z), g.dPdx.x, g.dPdx.y,
                                     g.dPdx.z, g.dPdy.x, g.dPdy.y, g.dPdy.z});
    }
    program.use();
    gl.Uniform2f(program.uniform("viewport"), float(ctx.width()), float(ctx.height()));
    gl.Uniform1i(program.uniform("cube"), 0);
    gl.Uniform1i(program.uniform("lookup"), static_cast<int>(lookup));
    gl.Uniform1f(program.uniform("lod"), lod);
    gl::VertexData vertices(gl, data, {{0, 2}, {1, 3}, {2, 3}, {3, 3}});
    vertices.draw(GL_TRIANGLES);
}

}  // namespace glassay::cases::cubemap
