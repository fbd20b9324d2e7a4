#include "cases/cubemap/texgen_sphere_case.hpp"

#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>

#include "analysis/cubemap/cube_samples.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/draw_sphere_mesh.hpp"
#include "harness/gl/objects.hpp"
#include "reference/cubemap/face_selection.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

constexpr int kFaceSize = 32;
constexpr double kHalf = 1.15;  // glOrtho half extent: the unit sphere fits with a margin

glm::dmat4 modelview(const SphereSetup& s) {
    glm::dmat4 m = glm::translate(glm::dmat4(1), s.translate);
    m = glm::rotate(m, glm::radians(s.degrees), glm::normalize(s.axis));
    m = glm::scale(m, glm::dvec3(s.scale));
    // The GL gets floats: the reference uses exactly those values.
    return glm::dmat4(glm::mat4(m));
}

// Binds and fills `tex`: a coded cube map, or for SPHERE_MAP a coded 2D texture labelled +Z.
void uploadTexture(const gl::Api& gl, const gl::Texture& tex, bool sphereMap) {
    if (sphereMap) {
        gl.Disable(GL_TEXTURE_CUBE_MAP);
        gl.BindTexture(GL_TEXTURE_2D, tex.id());
        uploadCoded2D(gl, kFaceSize, rc::PosZ);
        gl.Enable(GL_TEXTURE_2D);
    } else {
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCodedCube(gl, kFaceSize, 1);
    }
}

const char* formulaOf(rc::CubeTexgen mode) {
    switch (mode) {
        case rc::CubeTexgen::ReflectionMap:
            return "REFLECTION_MAP r = u - 2 nf (nf . u) per vertex";
        case rc::CubeTexgen::NormalMap:
            return "NORMAL_MAP nf per vertex";
        case rc::CubeTexgen::SphereMap:
            break;
    }
    return "SPHERE_MAP s = rx/m + 1/2, t = ry/m + 1/2, m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2) "
           "per vertex";
}

// The cube verdict's words for a 2D sphere map: its texels carry the +Z label
// (texgen_sphere.hpp), so name them as what they are.
void nameTheSphereMap(std::string& message) {
    for (const char* face : {"face +Z sampled at", "face +Z"}) {
        for (size_t at; (at = message.find(face)) != std::string::npos;)
            message.replace(at, std::string(face).size(), "the sphere map sampled");
    }
    const std::string cube = "a face and texel that table 3.19 allows";
    if (const size_t at = message.find(cube); at != std::string::npos)
        message.replace(at, cube.size(), "the texel of (s t) that 3.8.8 selects");
}

Verdict judge(CaseContext& ctx, const rc::PixelExpectations& expected, rc::CubeTexgen mode,
              bool normalize, std::size_t triangles) {
    const bool sphereMap = mode == rc::CubeTexgen::SphereMap;
    const char* formula = formulaOf(mode);
    Verdict v = judgeCubeDrawing(
        ctx, expected, {}, "TEXTURE_BASE_LEVEL = TEXTURE_MAX_LEVEL",
        fmt::format("{}{}, interpolated", formula, normalize ? " (NORMALIZE)" : ""));
    if (sphereMap) nameTheSphereMap(v.message);
    if (v.status == Status::Fail)
        v.message += fmt::format(
            "\nexpected (s,t,r) from {} of {}{}", formula,
            // ES 1.1 sets one mode for s, t and r together (OES_texture_cube_map 2.11.4).
            ctx.gl.es() ? "OES_texture_cube_map 2.11.4, the mode glTexGeniOES set on "
                          "TEXTURE_GEN_STR_OES applying to s, t and r alike"
                        : "glspec21 2.11.4",
            normalize ? " with nf normalized (2.11.3)"
                      : "; nf not normalized (NORMALIZE off, 2.11.3)");
    v.metrics["triangles"] = double(triangles);
    if (sphereMap) {
        const rc::SphereMapAreas a = rc::sphereMapAreas();
        v.metrics["sphere_map_front_hemisphere_area"] = a.front;
        v.metrics["sphere_map_back_hemisphere_area"] = a.back;
        v.metrics["sphere_map_unused_area"] = a.unused;
        // What the drawing used: distinct texels sampled, as a fraction of the square.
        v.metrics["sphere_map_texels_sampled_fraction"] =
            v.metrics.at("distinct_texels") / double(kFaceSize * kFaceSize);
    }
    return v;
}

// On ES 1.1 one TexGen call on TEXTURE_GEN_STR_OES sets the mode of s, t and r together
// (OES_texture_cube_map 2.11.4). A driver that stores it for some of them leaves the others at
// the initial REFLECTION_MAP_OES: where the drawing fails, this names the coordinates whose
// mixed modes explain every pixel, or says none do.
std::string esModeDiagnosis(CaseContext& ctx, const rc::SphereMesh& mesh,
                            const rc::SphereView& view, rc::CubeTexgen mode,
                            const rc::SamplePrecision& precision) {
    if (mode != rc::CubeTexgen::NormalMap) return {};
    const int w = ctx.width(), h = ctx.height();
    const rc::TexgenSphere asked = rc::texgenSphereTriangles(mesh, view, mode, w, h);
    const rc::TexgenSphere initial =
        rc::texgenSphereTriangles(mesh, view, rc::CubeTexgen::ReflectionMap, w, h);
    const core::Image8 actual = ctx.readColor();
    auto t = ctx.phase(Phase::Analysis);
    constexpr const char* kNames[3] = {"s", "t", "r"};
    for (int subset = 1; subset < 7; ++subset) {  // the coordinates that got NORMAL_MAP_OES
        std::vector<rc::CubeTriangle> mixed = initial.triangles;
        for (std::size_t k = 0; k < mixed.size(); ++k)
            for (int v = 0; v < 3; ++v)
                for (int c = 0; c < 3; ++c)
                    if (subset & (1 << c))
                        mixed[k].v[v].coord[c] = asked.triangles[k].v[v].coord[c];
        const auto check = analysis::cubemap::checkCubeSamples(
            actual, rc::expectPixels(w, h, mixed, kFaceSize, precision), "");
        if (!check.problems.empty()) continue;
        std::string got;
        for (int c = 0; c < 3; ++c)
            if (subset & (1 << c)) got += std::string(got.empty() ? "" : ", ") + kNames[c];
        return fmt::format(
            "\nevery pixel is what NORMAL_MAP_OES for {} and the initial REFLECTION_MAP_OES for "
            "the others give: glTexGeniOES(TEXTURE_GEN_STR_OES, TEXTURE_GEN_MODE, NORMAL_MAP_OES) "
            "set the mode of {} alone; OES_texture_cube_map 2.11.4 sets s, t and r together",
            got, got);
    }
    return "\nno split of the mode between s, t and r explains the pixels either";
}

}  // namespace

Verdict texgenSphere(CaseContext& ctx, rc::CubeTexgen mode, const SphereSetup& setup) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    rc::SphereView view;
    view.modelview = modelview(setup);
    view.half = kHalf;
    view.normalScale = setup.normalScale;
    view.normalize = setup.normalize;
    const rc::SphereMesh mesh = rc::tessellatedSphere(24, 48);
    gl::Texture tex(gl);
    rc::SamplePrecision precision;
    rc::TexgenSphere sphere;
    {
        auto t = ctx.phase(Phase::Setup);
        setUpCodedDrawing(gl, w, h);
        uploadTexture(gl, tex, mode == rc::CubeTexgen::SphereMap);
        precision = queryPrecision(gl);
        loadSphereView(gl, view);
        if (setup.normalize) gl.Enable(GL_NORMALIZE);
        enableTexgen(gl, mode);
        sphere = rc::texgenSphereTriangles(mesh, view, mode, w, h);
    }
    {
        auto t = ctx.phase(Phase::Render);
        drawSphereMesh(gl, mesh, sphere.drawn, setup.normalScale);
    }
    rc::PixelExpectations expected;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = rc::expectPixels(w, h, sphere.triangles, kFaceSize, precision);
    }
    Verdict v = judge(ctx, expected, mode, setup.normalize, sphere.drawn.size());
    if (v.status == Status::Fail && ctx.es())
        v.message += esModeDiagnosis(ctx, mesh, view, mode, precision);
    return v;
}

}  // namespace glassay::cases::cubemap
