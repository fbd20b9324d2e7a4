// Cube face and texel selection in the fragment shader (OpenGL ES 3, core profile): a direction
// interpolated from a vertex attribute, sampled by texture(), textureLod() or textureGrad()
// (es_spec_3.2 8.13 table 8.20, glspec46.core 8.13 table 8.19), must pick the face of the major
// axis and the NEAREST texel of ((sc/|ma| + 1)/2, (tc/|ma| + 1)/2), at the level the lookup's
// level of detail selects (es_spec_3.2 8.14.1, 8.14.3). The scenes and the reference are those
// of the fixed-function explicit cases (every clip w 1), so the two paths are judged alike.
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "cases/common/glsl.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/glsl_cube.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

int levelCount(int size) {
    int n = 1;
    while (size > 1) size /= 2, ++n;
    return n;
}

// How the row samples: texture() over one panel of level 0, textureLod() with lod = L in the
// panel of level L, textureGrad() with gradients of footprint 2^L texels in that panel.
enum class Lookup { Faces, Lod, Grad };

// textureGrad's gradients for each triangle of a central panel: along the face's sc and tc,
// |dP| = 2^(L+1) / size so that rho = size |dP| / 2 = 2^L and lambda = L exactly (8.14.1 with
// |ma| = 1 on the tile), the middle of the range NEAREST_MIPMAP_NEAREST maps to level L.
std::vector<CubeGradient> levelGradients(const rc::ExplicitScene& scene, int size) {
    std::vector<CubeGradient> g;
    for (const rc::CubeTriangle& t : scene.triangles) {
        const rc::FaceAxes a = rc::faceAxes(t.group);
        const double length = std::ldexp(2.0, t.level) / size;
        g.push_back({glm::vec3(a.sc * length), glm::vec3(a.tc * length)});
    }
    return g;
}

// The panels of the row: one of level 0, or one per level in a 3-column grid.
rc::ExplicitScene sceneOf(Lookup lookup, int w, int h, int levels) {
    rc::ExplicitScene scene;
    const int cols = levels == 1 ? 1 : 3, rows = (levels + cols - 1) / cols;
    for (int level = 0; level < levels; ++level) {
        const int c = level % cols, r = level / cols;
        const int x0 = w * c / cols, y0 = h * r / rows;
        const int pw = w * (c + 1) / cols - x0, ph = h * (r + 1) / rows - y0;
        if (lookup == Lookup::Grad)
            rc::addCentralPanel(scene, x0, y0, pw, ph, level);
        else
            rc::addExplicitPanel(scene, x0, y0, pw, ph, level);
    }
    return scene;
}

// Draws level by level (textureLod's lod is a uniform), one program for all.
void drawPanels(const CaseContext& ctx, const gl::Program& program, Lookup lookup,
                const rc::ExplicitScene& scene, int size) {
    if (lookup == Lookup::Faces) return drawGlslCubeTriangles(ctx, program, scene.triangles);
    const std::vector<CubeGradient> grads = levelGradients(scene, size);
    std::span<const rc::CubeTriangle> all(scene.triangles);
    size_t k = 0;
    while (k < all.size()) {
        const size_t first = k;
        while (k < all.size() && all[k].level == all[first].level) ++k;
        const auto part = all.subspan(first, k - first);
        if (lookup == Lookup::Lod)
            drawGlslCubeTriangles(ctx, program, part, CubeLookup::TextureLod,
                                  float(all[first].level));
        else
            drawGlslCubeTriangles(ctx, program, part, CubeLookup::TextureGrad, 0,
                                  std::span(grads).subspan(first, k - first));
    }
}

Verdict sampleInShader(CaseContext& ctx, Lookup lookup, int size) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const int levels = lookup == Lookup::Faces ? 1 : levelCount(size);
    gl::Texture tex(gl);
    rc::ExplicitScene scene;
    rc::SamplePrecision precision;
    std::optional<gl::ProgramBuild> build;
    {
        auto t = ctx.phase(Phase::Setup);
        build = buildCubeSampler(ctx);
        if (!*build) return buildFailure(ctx, *build, "the cube sampling program");
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCodedCube(gl, size, levels);
        setUpCodedDrawing(gl, w, h);
        precision = queryPrecision(gl);
        scene = sceneOf(lookup, w, h, levels);
    }
    {
        auto t = ctx.phase(Phase::Render);
        drawPanels(ctx, *build->program, lookup, scene, size);
    }
    rc::PixelExpectations expected;
    std::map<int, glm::dvec3> tieGroups;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = rc::expectPixels(w, h, scene.triangles, size, precision);
        for (size_t k = 0; k < scene.tieDirections.size(); ++k)
            tieGroups[rc::kTieGroupBase + int(k)] = scene.tieDirections[k];
    }
    const char* rule = lookup == Lookup::Lod ? "textureLod(cube, dir, L) in panel L"
                       : lookup == Lookup::Grad
                           ? "textureGrad(cube, dir, dPdx, dPdy) with rho = 2^L in panel L"
                           : "texture(cube, dir) on a single-level texture";
    Verdict v = judgeCubeDrawing(
        ctx, expected, tieGroups, rule,
        levels == 1 ? fmt::format("texture(samplerCube, dir), {0}x{0} faces", size)
                    : fmt::format("{0}, {1}x{1} faces, levels 0..{2} under NEAREST_MIPMAP_NEAREST",
                                  rule, size, levels - 1));
    v.metrics["face_size"] = size;
    v.metrics["position_quantum"] = precision.positionQuantum;
    return v;
}

struct SamplerCase {
    Lookup lookup;
    int size;

    std::string id() const {
        const char* kind = lookup == Lookup::Faces ? "faces"
                           : lookup == Lookup::Lod ? "texture_lod"
                                                   : "texture_grad";
        return fmt::format("cubemap.sampler.{}_{}{}", kind, powerOfTwo(size) ? "" : "npot_", size);
    }
    std::string description() const {
        switch (lookup) {
            case Lookup::Faces:
                return fmt::format(
                    "texture(samplerCube, dir) of an interpolated direction over all six faces, "
                    "their edges and ties: every pixel samples the face and NEAREST texel of the "
                    "cube map selection table ({0}x{0} faces)",
                    size);
            case Lookup::Lod:
                return fmt::format(
                    "textureLod on a {0}x{0} cube mipmap with distinct texels per level: lod L "
                    "samples level L at the face and texel of the selection table",
                    size);
            case Lookup::Grad:
                break;
        }
        return fmt::format(
            "textureGrad on a {0}x{0} cube mipmap: gradients along the face axes of footprint "
            "2^L texels select level L (lambda = L)",
            size);
    }
    // Cube maps of any size, textureLod and textureGrad are in ES 3.0 and GL 3.3 core.
    Requirements requirements() const { return {}; }
    std::vector<ClientApi> apis() const { return shaderApis(); }
    Requirements requirements(ClientApi) const { return {}; }
};

constexpr SamplerCase kSampler[] = {
    {Lookup::Faces, 16}, {Lookup::Faces, 64}, {Lookup::Faces, 37},
    {Lookup::Lod, 32},   {Lookup::Grad, 32},
};

}  // namespace

void addSampler(Registry& r) {
    addRows(r, kSampler, [](CaseContext& ctx, const SamplerCase& row) {
        return sampleInShader(ctx, row.lookup, row.size);
    });
}

}  // namespace glassay::cases::cubemap
