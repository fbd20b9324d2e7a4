// REFLECTION_MAP and NORMAL_MAP texgen on a tessellated sphere, the talk's "bubble"
// (glspec21 2.11.4, ARB_texture_cube_map, NV_texgen_reflection): the GL generates (s t r) per
// vertex, interpolates them, and every pixel must then sample the face and texel of table 3.19
// for the interpolation of the per-vertex coordinates the spec's formulas give.
#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>

#include "cases/all_cases.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/draw_sphere_mesh.hpp"
#include "harness/gl/objects.hpp"
#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::cases {

namespace {

namespace rc = reference::cubemap;

const std::vector<Requirement> kCubeTexgen = {{{1, 3}, {}}, {{1, 0}, {"GL_ARB_texture_cube_map"}}};
constexpr int kFaceSize = 32;
constexpr double kHalf = 1.15;  // glOrtho half extent: the unit sphere fits with a margin

struct SphereSetup {
    glm::dvec3 translate;
    double degrees;
    glm::dvec3 axis;
    double scale = 1;        // uniform modelview scale: normals leave it 1/scale long
    double normalScale = 1;  // length of the normals given to glNormal3f
    bool normalize = false;  // GL_NORMALIZE
};

glm::dmat4 modelview(const SphereSetup& s) {
    glm::dmat4 m = glm::translate(glm::dmat4(1), s.translate);
    m = glm::rotate(m, glm::radians(s.degrees), glm::normalize(s.axis));
    m = glm::scale(m, glm::dvec3(s.scale));
    // The GL gets floats: the reference uses exactly those values.
    return glm::dmat4(glm::mat4(m));
}

Verdict texgenSphere(CaseContext& ctx, rc::CubeTexgen mode, const SphereSetup& setup) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const GLint glMode = mode == rc::CubeTexgen::ReflectionMap ? GL_REFLECTION_MAP
                         : mode == rc::CubeTexgen::NormalMap   ? GL_NORMAL_MAP
                                                               : GL_SPHERE_MAP;
    rc::SphereView view;
    view.modelview = modelview(setup);
    view.half = kHalf;
    view.normalScale = setup.normalScale;
    view.normalize = setup.normalize;
    const rc::SphereMesh mesh = rc::tessellatedSphere(24, 48);
    gl::Texture tex(gl);
    rc::SamplePrecision precision;
    rc::TexgenSphere sphere;
    const bool sphereMap = mode == rc::CubeTexgen::SphereMap;
    {
        auto t = ctx.phase(Phase::Setup);
        cubemap::setUpCodedDrawing(gl, w, h);
        if (sphereMap) {
            gl.Disable(GL_TEXTURE_CUBE_MAP);
            gl.BindTexture(GL_TEXTURE_2D, tex.id());
            cubemap::uploadCoded2D(gl, kFaceSize, rc::PosZ);
            gl.Enable(GL_TEXTURE_2D);
        } else {
            gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
            cubemap::uploadCodedCube(gl, kFaceSize, 1);
        }
        precision = cubemap::queryPrecision(gl);
        cubemap::loadSphereView(gl, view);
        if (setup.normalize) gl.Enable(GL_NORMALIZE);
        // After the modelview: texgen state does not depend on it, but a driver might.
        for (GLenum coord : {GL_S, GL_T, GL_R}) {
            if (sphereMap && coord == GL_R) continue;  // SPHERE_MAP is an error for r
            gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, glMode);
            gl.Enable(GL_TEXTURE_GEN_S + (coord - GL_S));
        }
        sphere = rc::texgenSphereTriangles(mesh, view, mode, w, h);
    }
    {
        auto t = ctx.phase(Phase::Render);
        cubemap::drawSphereMesh(gl, mesh, sphere.drawn, setup.normalScale);
    }
    rc::PixelExpectations expected;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = rc::expectPixels(w, h, sphere.triangles, kFaceSize, precision);
    }
    const char* formula =
        mode == rc::CubeTexgen::ReflectionMap ? "REFLECTION_MAP r = u - 2 nf (nf . u) per vertex"
        : mode == rc::CubeTexgen::NormalMap
            ? "NORMAL_MAP nf per vertex"
            : "SPHERE_MAP s = rx/m + 1/2, t = ry/m + 1/2, m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2) "
              "per vertex";
    Verdict v = cubemap::judgeCubeDrawing(
        ctx, expected, {}, "TEXTURE_BASE_LEVEL = TEXTURE_MAX_LEVEL",
        fmt::format("{}{}, interpolated", formula, setup.normalize ? " (NORMALIZE)" : ""));
    if (sphereMap) {
        // The 2D texels carry the +Z label (texgen_sphere.hpp): name them as what they are.
        for (const char* face : {"face +Z sampled at", "face +Z"}) {
            for (size_t at; (at = v.message.find(face)) != std::string::npos;)
                v.message.replace(at, std::string(face).size(), "the sphere map sampled");
        }
        const std::string cube = "a face and texel that table 3.19 allows";
        if (const size_t at = v.message.find(cube); at != std::string::npos)
            v.message.replace(at, cube.size(), "the texel of (s t) that 3.8.8 selects");
    }
    if (v.status == Status::Fail)
        v.message += fmt::format("\nexpected (s,t,r) from {} of glspec21 2.11.4{}", formula,
                                 setup.normalize ? " with nf normalized (2.11.3)"
                                                 : "; nf not normalized (NORMALIZE off, 2.11.3)");
    v.metrics["triangles"] = double(sphere.drawn.size());
    if (sphereMap) {
        const rc::SphereMapAreas a = rc::sphereMapAreas();
        v.metrics["sphere_map_front_hemisphere_area"] = a.front;
        v.metrics["sphere_map_back_hemisphere_area"] = a.back;
        v.metrics["sphere_map_unused_area"] = a.unused;
        // What the drawing used: distinct texels sampled, as a fraction of the square.
        v.metrics["sphere_map_texels_sampled_fraction"] =
            v.metrics["distinct_texels"] / double(kFaceSize * kFaceSize);
    }
    return v;
}

}  // namespace

void addCubemapTexgen(Registry& r) {
    struct Variant {
        const char* id;
        const char* description;
        rc::CubeTexgen mode;
        SphereSetup setup;
    };
    const rc::CubeTexgen R = rc::CubeTexgen::ReflectionMap, N = rc::CubeTexgen::NormalMap;
    const Variant variants[] = {
        {"cubemap.texgen.reflection_front",
         "REFLECTION_MAP on a rotated unit sphere seen from the front",
         R,
         {{0, 0, -3}, 35, {1, 1, 0}}},
        {"cubemap.texgen.reflection_near_offset",
         "REFLECTION_MAP on a sphere near the eye and off axis, so u varies widely",
         R,
         {{0.3, -0.2, -1.6}, 120, {0.2, 1, 0.3}}},
        {"cubemap.texgen.reflection_scaled_normalize",
         "REFLECTION_MAP under a scaling modelview with NORMALIZE: nf is unit length",
         R,
         {{-0.2, 0.25, -2}, -60, {1, 0, 0.4}, 0.75, 1, true}},
        {"cubemap.texgen.reflection_scaled_unnormalized",
         "REFLECTION_MAP under a scaling modelview without NORMALIZE: the formula uses nf as it "
         "is, 4/3 long",
         R,
         {{-0.2, 0.25, -2}, -60, {1, 0, 0.4}, 0.75, 1, false}},
        {"cubemap.texgen.reflection_long_normals_normalize",
         "REFLECTION_MAP with normals 1.6 long given to glNormal, NORMALIZE on",
         R,
         {{0.1, 0.1, -2.5}, 200, {0.5, 0.2, 1}, 1, 1.6, true}},
        {"cubemap.texgen.normal_map_rotated",
         "NORMAL_MAP on a rotated unit sphere",
         N,
         {{0, 0, -3}, 50, {0.3, 1, 0.2}}},
        {"cubemap.texgen.normal_map_scaled_normalize",
         "NORMAL_MAP under a scaling modelview with long normals and NORMALIZE",
         N,
         {{0.2, -0.1, -2}, -75, {1, 0.5, 0}, 0.75, 1.6, true}},
        {"cubemap.spheremap.front",
         "SPHERE_MAP on a rotated unit sphere, into a 2D texture",
         rc::CubeTexgen::SphereMap,
         {{0, 0, -3}, 35, {1, 1, 0}}},
        {"cubemap.spheremap.near_offset",
         "SPHERE_MAP on a sphere near the eye and off axis, into a 2D texture",
         rc::CubeTexgen::SphereMap,
         {{0.3, -0.2, -1.6}, 120, {0.2, 1, 0.3}}},
    };
    for (const auto& v : variants)
        r.add({v.id, v.description,
               v.mode == rc::CubeTexgen::SphereMap ? std::vector<Requirement>{} : kCubeTexgen},
              [mode = v.mode, setup = v.setup](CaseContext& ctx) {
                  return texgenSphere(ctx, mode, setup);
              });
}

}  // namespace glassay::cases
