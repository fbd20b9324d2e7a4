// The REFLECTION_MAP texgen of the fixed-function cases written in GLSL (OpenGL ES 3, core
// profile): the vertex shader computes u = normalize(eye position), nf = normal matrix * normal
// and reflect(u, nf) = u - 2 (nf . u) nf (GLSL ES 3.20 8.5, GLSL 4.60 8.5: the formula of
// glspec21 2.11.4), the fragment shader samples texture(samplerCube, interpolated direction).
// The per-vertex directions are exactly those of the texgen reference
// (reference/cubemap/texgen_sphere.hpp), so every pixel is judged as the texgen cases judge it:
// the face and NEAREST texel of the cube map selection table (es_spec_3.2 8.13 table 8.20,
// glspec46.core 8.13 table 8.19) for the interpolated direction.
#include <optional>

#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "cases/common/glsl.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/glsl_cube.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

constexpr int kFaceSize = 32;
constexpr double kHalf = 1.15;  // the texgen cases' glOrtho half extent
constexpr double kNear = 0.25, kFar = 20;

struct ReflectCase {
    const char* name;
    const char* what;
    glm::dvec3 translate;
    double degrees;
    glm::dvec3 axis;
    double scale = 1;        // uniform modelview scale: nf is 1/scale long
    double normalScale = 1;  // length of the normal attribute
    bool normalize = false;  // the shader normalizes nf

    std::string id() const { return std::string("cubemap.reflect.") + name; }
    std::string description() const { return what; }
    Requirements requirements() const { return {}; }
    std::vector<ClientApi> apis() const { return shaderApis(); }
    Requirements requirements(ClientApi) const { return {}; }
};

rc::SphereView viewOf(const ReflectCase& row) {
    glm::dmat4 m = glm::translate(glm::dmat4(1), row.translate);
    m = glm::rotate(m, glm::radians(row.degrees), glm::normalize(row.axis));
    m = glm::scale(m, glm::dvec3(row.scale));
    rc::SphereView view;
    view.modelview = glm::dmat4(glm::mat4(m));  // the GL gets floats: the reference uses them
    view.half = kHalf;
    view.normalScale = row.normalScale;
    view.normalize = row.normalize;
    return view;
}

void setUniforms(const gl::Api& gl, const gl::Program& p, const rc::SphereView& view) {
    const glm::mat4 mv(view.modelview);
    const glm::mat4 proj = glm::ortho(float(-kHalf), float(kHalf), float(-kHalf), float(kHalf),
                                      float(kNear), float(kFar));
    // The inverse transpose of the modelview's upper 3x3, as glspec21 2.11.3 transforms normals.
    const glm::mat3 normalMatrix(glm::transpose(glm::inverse(glm::dmat3(view.modelview))));
    p.use();
    gl.UniformMatrix4fv(p.uniform("modelview"), 1, GL_FALSE, glm::value_ptr(mv));
    gl.UniformMatrix4fv(p.uniform("projection"), 1, GL_FALSE, glm::value_ptr(proj));
    gl.UniformMatrix3fv(p.uniform("normalMatrix"), 1, GL_FALSE, glm::value_ptr(normalMatrix));
    gl.Uniform1i(p.uniform("normalizeNormal"), view.normalize ? 1 : 0);
    gl.Uniform1i(p.uniform("cube"), 0);
}

void drawSphere(const gl::Api& gl, const rc::SphereMesh& mesh,
                std::span<const std::array<int, 3>> drawn, double normalScale) {
    std::vector<GLfloat> data;
    data.reserve(drawn.size() * 18);
    for (const auto& tri : drawn)
        for (int k : tri) {
            const glm::dvec3 p = mesh.positions[k], n = mesh.normals[k] * normalScale;
            data.insert(data.end(),
                        {float(p.x), float(p.y), float(p.z), float(n.x), float(n.y), float(n.z)});
        }
    gl::VertexData vertices(gl, data, {{0, 3}, {1, 3}});
    vertices.draw(GL_TRIANGLES);
}

Verdict reflectSphere(CaseContext& ctx, const ReflectCase& row) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const rc::SphereView view = viewOf(row);
    const rc::SphereMesh mesh = rc::tessellatedSphere(24, 48);
    gl::Texture tex(gl);
    rc::SamplePrecision precision;
    rc::TexgenSphere sphere;
    std::optional<gl::ProgramBuild> build;
    {
        auto t = ctx.phase(Phase::Setup);
        build = buildReflectProgram(ctx);
        if (!*build) return buildFailure(ctx, *build, "the reflect() program");
        setUpCodedDrawing(gl, w, h);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCodedCube(gl, kFaceSize, 1);
        precision = queryPrecision(gl);
        setUniforms(gl, *build->program, view);
        sphere = rc::texgenSphereTriangles(mesh, view, rc::CubeTexgen::ReflectionMap, w, h);
    }
    {
        auto t = ctx.phase(Phase::Render);
        drawSphere(gl, mesh, sphere.drawn, row.normalScale);
    }
    rc::PixelExpectations expected;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = rc::expectPixels(w, h, sphere.triangles, kFaceSize, precision);
    }
    Verdict v = judgeCubeDrawing(ctx, expected, {}, "a single-level texture",
                                 fmt::format("reflect(u, nf) per vertex{}, interpolated",
                                             row.normalize ? " (nf normalized)" : ""));
    if (v.status == Status::Fail)
        v.message += fmt::format(
            "\nexpected the direction reflect(u, nf) = u - 2 (nf . u) nf per vertex ({} 8.5), "
            "u = normalize(eye position), nf = the inverse transpose of the modelview times the "
            "normal{}, interpolated",
            glslName(ctx), row.normalize ? ", normalized" : " (not normalized)");
    v.metrics["triangles"] = double(sphere.drawn.size());
    return v;
}

const ReflectCase kReflect[] = {
    {"front",
     "reflect() in the vertex shader on a rotated unit sphere seen from the front, sampled with "
     "texture(samplerCube): the REFLECTION_MAP texgen reference",
     {0, 0, -3},
     35,
     {1, 1, 0}},
    {"near_offset",
     "reflect() on a sphere near the eye and off axis, so u varies widely",
     {0.3, -0.2, -1.6},
     120,
     {0.2, 1, 0.3}},
    {"scaled_unnormalized",
     "reflect() under a scaling modelview with nf used as it is, 4/3 long (the texgen formula "
     "without NORMALIZE)",
     {-0.2, 0.25, -2},
     -60,
     {1, 0, 0.4},
     0.75,
     1,
     false},
};

}  // namespace

void addReflect(Registry& r) {
    addRows(r, kReflect,
            [](CaseContext& ctx, const ReflectCase& row) { return reflectSphere(ctx, row); });
}

}  // namespace glassay::cases::cubemap
