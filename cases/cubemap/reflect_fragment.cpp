// reflect() per fragment (OpenGL ES 3, core profile): the vertex shader passes the eye-space
// position and normal, the fragment shader samples texture(samplerCube, reflect(normalize(p),
// normalize(n))) (GLSL ES 3.20 8.5, GLSL 4.60 8.5). Unlike cubemap.reflect.*, whose direction is
// the texgen's per vertex, here each pixel's direction is its own: the reference interpolates
// both varyings at the pixel centre (perspective-correct under a frustum: es_spec_3.2 13.7.1,
// glspec46.core 14.6.1), normalizes and reflects them, and selects face and NEAREST texel by the
// cube map table (es_spec_3.2 8.13 table 8.20, glspec46.core 8.13 table 8.19). A pixel whose
// direction lies within the highp bound (GLSL ES 3.20 4.7.1) of a face boundary or texel edge
// accepts either side (reference/cubemap/fragment_reflect.hpp).
#include <optional>

#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "cases/common/glsl.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/glsl_cube.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/cubemap/fragment_reflect.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

constexpr int kFaceSize = 32;

struct FragmentReflectCase {
    const char* name;
    const char* what;
    glm::dvec3 translate;
    double degrees;
    glm::dvec3 axis;
    double scale = 1;        // uniform modelview scale: the normal matrix scales by 1/scale
    double normalScale = 1;  // length of the normal attribute
    double fovyDegrees = 0;  // 0: orthographic, half extent 1.15 (the texgen cases')

    std::string id() const { return std::string("cubemap.reflect.per_fragment_") + name; }
    std::string description() const { return what; }
    Requirements requirements() const { return {}; }
    std::vector<ClientApi> apis() const { return shaderApis(); }
    Requirements requirements(ClientApi) const { return {}; }
};

// The matrices exactly as the GL gets them, in float, and the reference's copies of those floats.
struct Matrices {
    glm::mat4 modelview, projection;
    glm::mat3 normalMatrix;
};
Matrices matricesOf(const FragmentReflectCase& row, int w, int h) {
    glm::dmat4 m = glm::translate(glm::dmat4(1), row.translate);
    m = glm::rotate(m, glm::radians(row.degrees), glm::normalize(row.axis));
    m = glm::scale(m, glm::dvec3(row.scale));
    Matrices out;
    out.modelview = glm::mat4(m);
    // The inverse transpose of the modelview's upper 3x3 (glspec21 2.11.3's normal transform).
    out.normalMatrix = glm::mat3(glm::transpose(glm::inverse(glm::dmat3(m))));
    const double aspect = double(w) / h;
    out.projection =
        row.fovyDegrees > 0
            ? glm::mat4(glm::perspective(glm::radians(row.fovyDegrees), aspect, 0.5, 20.0))
            : glm::mat4(glm::ortho(-1.15, 1.15, -1.15, 1.15, 0.25, 20.0));
    return out;
}

void drawScene(const gl::Api& gl, const gl::Program& p, const Matrices& m,
               const rc::SphereMesh& mesh, const rc::ReflectScene& scene, double normalScale) {
    p.use();
    gl.UniformMatrix4fv(p.uniform("modelview"), 1, GL_FALSE, glm::value_ptr(m.modelview));
    gl.UniformMatrix4fv(p.uniform("projection"), 1, GL_FALSE, glm::value_ptr(m.projection));
    gl.UniformMatrix3fv(p.uniform("normalMatrix"), 1, GL_FALSE, glm::value_ptr(m.normalMatrix));
    gl.Uniform1i(p.uniform("cube"), 0);
    std::vector<GLfloat> data;
    data.reserve(scene.drawn.size() * 18);
    for (const auto& tri : scene.drawn)
        for (int k : tri) {
            const glm::dvec3 q = mesh.positions[k], n = mesh.normals[k] * normalScale;
            data.insert(data.end(),
                        {float(q.x), float(q.y), float(q.z), float(n.x), float(n.y), float(n.z)});
        }
    gl::VertexData vertices(gl, data, {{0, 3}, {1, 3}});
    vertices.draw(GL_TRIANGLES);
}

Verdict fragmentReflect(CaseContext& ctx, const FragmentReflectCase& row) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const rc::SphereMesh mesh = rc::tessellatedSphere(24, 48);
    const Matrices m = matricesOf(row, w, h);
    gl::Texture tex(gl);
    rc::SamplePrecision precision;
    rc::ReflectScene scene;
    std::optional<gl::ProgramBuild> build;
    {
        auto t = ctx.phase(Phase::Setup);
        build = buildFragmentReflectProgram(ctx);
        if (!*build) return buildFailure(ctx, *build, "the per-fragment reflect() program");
        setUpCodedDrawing(gl, w, h);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCodedCube(gl, kFaceSize, 1);
        precision = queryPrecision(gl);
        scene = rc::fragmentReflectScene(mesh, glm::dmat4(m.modelview), glm::dmat4(m.projection),
                                         glm::dmat3(m.normalMatrix), row.normalScale, w, h);
    }
    {
        auto t = ctx.phase(Phase::Render);
        drawScene(gl, *build->program, m, mesh, scene, row.normalScale);
    }
    rc::FragmentReflectPixels expected;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = rc::expectFragmentReflect(w, h, scene, kFaceSize, precision);
    }
    const char* interpolation = ctx.es() ? "es_spec_3.2 13.7.1" : "glspec46.core 14.6.1";
    const char* glsl = ctx.es() ? "GLSL ES 3.20" : "GLSL 4.60";
    Verdict v = judgeCubeDrawing(ctx, expected.pixels, {}, "a single-level texture",
                                 fmt::format("reflect(normalize(p), normalize(n)) per fragment{}",
                                             row.fovyDegrees > 0 ? " under perspective" : ""));
    if (v.status == Status::Fail)
        v.message += fmt::format(
            "\nexpected the direction reflect(normalize(p), normalize(n)) ({} 8.5) of the eye "
            "position p and normal n interpolated at the pixel centre{} ({}); {} pixels within "
            "the highp bound ({} 4.7.1) of a face or texel edge accept either side",
            glsl, row.fovyDegrees > 0 ? ", perspective-correct" : "", interpolation,
            expected.ambiguous, glsl);
    else
        v.message += fmt::format(
            "; {} pixels within the highp bound of a face or texel edge accepted either side",
            expected.ambiguous);
    v.metrics["triangles"] = double(scene.drawn.size());
    v.metrics["ambiguous_pixels"] = double(expected.ambiguous);
    v.metrics["window_error_pixels"] = scene.windowError;
    v.metrics["direction_bound_median"] = expected.medianBound;
    v.metrics["direction_bound_max"] = expected.maxBound;
    v.metrics["subpixel_quantum"] = precision.positionQuantum;
    const auto highp = ctx.glInfo.precisions.find("fragment.highp_float");
    if (highp != ctx.glInfo.precisions.end())
        v.info["fragment.highp_float.precision"] = std::to_string(highp->second.precision);
    return v;
}

const FragmentReflectCase kFragmentReflect[] = {
    {"front",
     "reflect(normalize(p), normalize(n)) in the fragment shader on a rotated unit sphere seen "
     "from the front (orthographic), sampled with texture(samplerCube)",
     {0, 0, -3},
     35,
     {1, 1, 0}},
    {"perspective",
     "reflect() per fragment on a sphere under a perspective projection: both varyings "
     "interpolate perspective-correctly and the eye direction varies across the image",
     {0.25, -0.15, -2.6},
     120,
     {0.2, 1, 0.3},
     1,
     1,
     60},
    {"scaled_normals",
     "reflect() per fragment under a scaling modelview with normals 2.5 long: the fragment "
     "shader's normalize() makes both irrelevant",
     {-0.2, 0.25, -2},
     -60,
     {1, 0, 0.4},
     0.75,
     2.5},
};

}  // namespace

void addReflectFragment(Registry& r) {
    addRows(r, kFragmentReflect, [](CaseContext& ctx, const FragmentReflectCase& row) {
        return fragmentReflect(ctx, row);
    });
}

}  // namespace glassay::cases::cubemap
