// Cube face and texel selection with (s t r) given per vertex (glspec21 3.8.6, table 3.19;
// ARB_texture_cube_map): every pixel must sample the face the table selects for its interpolated
// direction, at the NEAREST texel of (sc/|ma| + 1)/2, (tc/|ma| + 1)/2, within the precision
// bound; ties go to any tied face by a deterministic rule, reported as information.
#include <fmt/format.h>

#include "cases/common/portable.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/es_arrays.hpp"
#include "cases/cubemap/requirements.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/perspective_scene.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

int levelCount(int size) {
    int n = 1;
    while (size > 1) size /= 2, ++n;
    return n;
}

// mipPanels: one panel per level in a 3-column grid, each with BASE_LEVEL = MAX_LEVEL = that
// level; otherwise one panel of level 0 over the whole framebuffer.
Verdict explicitCoordinates(CaseContext& ctx, int size, bool mipPanels) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const int levels = mipPanels ? levelCount(size) : 1;
    gl::Texture tex(gl);
    rc::ExplicitScene scene;
    rc::SamplePrecision precision;
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCodedCube(gl, size, levels);
        setUpCodedDrawing(gl, w, h);
        precision = queryPrecision(gl);
        const int cols = levels == 1 ? 1 : 3, rows = (levels + cols - 1) / cols;
        for (int level = 0; level < levels; ++level) {
            const int c = level % cols, r = level / cols;
            rc::addExplicitPanel(scene, w * c / cols, h * r / rows,
                                 w * (c + 1) / cols - w * c / cols,
                                 h * (r + 1) / rows - h * r / rows, level);
        }
    }
    {
        auto t = ctx.phase(Phase::Render);
        drawExplicitTriangles(gl, scene.triangles);
    }
    rc::PixelExpectations expected;
    std::map<int, glm::dvec3> tieGroups;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = rc::expectPixels(w, h, scene.triangles, size, precision);
        for (size_t k = 0; k < scene.tieDirections.size(); ++k)
            tieGroups[rc::kTieGroupBase + int(k)] = scene.tieDirections[k];
    }
    Verdict v = judgeCubeDrawing(
        ctx, expected, tieGroups, "TEXTURE_BASE_LEVEL = TEXTURE_MAX_LEVEL",
        mipPanels ? fmt::format("{}x{} faces, levels 0..{} each forced in its panel", size, size,
                                levels - 1)
                  : fmt::format("{}x{} faces", size, size));
    v.metrics["face_size"] = size;
    v.metrics["position_quantum"] = precision.positionQuantum;
    return v;
}

// The scene's triangles at their eye positions: Begin/End of glTexCoord3f / glVertex3f on
// desktop, client arrays on ES 1.1 (which has no Begin/End, es_full_spec_1.1 2.7).
void drawPerspective(const gl::Api& gl, const rc::PerspectiveScene& scene) {
    if (gl.es()) {
        TriangleArrays a;
        a.positionSize = 3;
        for (size_t k = 0; k < scene.triangles.size(); ++k)
            for (int i = 0; i < 3; ++i) {
                const auto& c = scene.triangles[k].v[i].coord;
                const auto& p = scene.eyePositions[k * 3 + i];
                a.texCoord.insert(a.texCoord.end(), {float(c.x), float(c.y), float(c.z)});
                a.position.insert(a.position.end(), {float(p.x), float(p.y), float(p.z)});
            }
        drawTriangleArrays(gl, a);
        return;
    }
    gl.Begin(GL_TRIANGLES);
    for (size_t k = 0; k < scene.triangles.size(); ++k)
        for (int i = 0; i < 3; ++i) {
            const auto& c = scene.triangles[k].v[i].coord;
            const auto& p = scene.eyePositions[k * 3 + i];
            gl.TexCoord3f(float(c.x), float(c.y), float(c.z));
            gl.Vertex3f(float(p.x), float(p.y), float(p.z));
        }
    gl.End();
}

// The same triangles with every clip w 1: the expectation of (s t r) interpolated linearly in
// window coordinates, the approximation of equation 3.6 that es_full_spec_1.1 3.5.1 allows.
std::vector<rc::CubeTriangle> screenLinear(std::vector<rc::CubeTriangle> triangles) {
    for (rc::CubeTriangle& t : triangles)
        for (auto& v : t.v) v.w = 1;
    return triangles;
}

// The face tiles on a plane receding under glFrustum: clip w varies per vertex, and every pixel
// must sample the face and texel of the perspective-correct (s t r) of glspec21 3.5.1, eq. 3.8.
// ES 1.1 (es_full_spec_1.1 3.5.1) lets an implementation approximate that (its equation 3.6)
// by interpolation linear in window coordinates: there either reading passes, and the one the
// driver took is reported as a choice.
Verdict perspectiveCoordinates(CaseContext& ctx, int size) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    gl::Texture tex(gl);
    rc::PerspectiveScene scene;
    rc::SamplePrecision precision;
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCodedCube(gl, size, 1);
        setUpCodedDrawing(gl, w, h);
        scene = rc::perspectiveScene(w, h);
        gl.MatrixMode(GL_PROJECTION);
        gl.LoadIdentity();
        frustum(gl, -1, 1, -1, 1, float(rc::kPerspectiveNear), float(rc::kPerspectiveFar));
        gl.MatrixMode(GL_MODELVIEW);
        precision = queryPrecision(gl);
    }
    {
        auto t = ctx.phase(Phase::Render);
        drawPerspective(gl, scene);
    }
    auto judge = [&](const std::vector<rc::CubeTriangle>& triangles, const char* reading) {
        rc::PixelExpectations expected;
        {
            auto t = ctx.phase(Phase::Reference);
            expected = rc::expectPixels(w, h, triangles, size, precision);
        }
        return judgeCubeDrawing(ctx, expected, {}, "TEXTURE_BASE_LEVEL = TEXTURE_MAX_LEVEL",
                                fmt::format("{0}x{0} faces under {1}, (s,t,r) interpolated {2}",
                                            size, ctx.es() ? "glFrustumf" : "glFrustum", reading));
    };
    Verdict v = judge(scene.triangles, ctx.es() ? "perspective-correctly (es_full_spec_1.1 "
                                                  "3.5.1, equation 3.6)"
                                                : "perspective-correctly (glspec21 3.5.1, "
                                                  "equation 3.8)");
    if (ctx.es()) {
        bool linear = false;
        if (v.status == Status::Fail) {
            Verdict screen = judge(screenLinear(scene.triangles),
                                   "linearly in window coordinates (the approximation of "
                                   "equation 3.6 that es_full_spec_1.1 3.5.1 allows)");
            linear = screen.status != Status::Fail;
            if (linear) v = std::move(screen);
        }
        v.info["choice.texcoord_interpolation"] =
            v.status == Status::Fail ? "neither"
            : linear                 ? "linear in window coordinates (3.5.1's approximation)"
                                     : "perspective-correct (equation 3.6)";
    }
    if (v.status == Status::Fail)
        v.message +=
            ctx.es()
                ? "\nexpected (s,t,r) interpolated perspective-correctly (es_full_spec_1.1 "
                  "3.5.1, equation 3.6) or linearly in window coordinates (its approximation), "
                  "with clip w from 2.2 to 8.8 across the drawing: neither explains it"
                : "\nexpected (s,t,r) interpolated perspective-correctly, (a fa/wa + b "
                  "fb/wb + c fc/wc) / (a/wa + b/wb + c/wc) with clip w from 2.2 to 8.8 "
                  "across the drawing; glspec21 3.5.1, equation 3.8";
    v.metrics["face_size"] = size;
    return v;
}

// How a row draws its faces: one panel of level 0 with (s t r) interpolated linearly in window
// space, one panel per mip level, or face tiles under glFrustum.
enum class Drawing { Faces, MipLevels, Perspective };

struct ExplicitCase {
    Drawing drawing;
    int size;  // of a face, in texels; not a power of two needs the npot requirement

    std::string id() const {
        const char* kind = drawing == Drawing::Faces       ? "faces"
                           : drawing == Drawing::MipLevels ? "mip_levels"
                                                           : "perspective";
        return fmt::format("cubemap.explicit.{}_{}{}", kind, powerOfTwo(size) ? "" : "npot_", size);
    }
    std::string description() const {
        switch (drawing) {
            case Drawing::Faces:
                return fmt::format(
                    "Explicit (s,t,r) over all six faces and their quadrants, edges and ties: "
                    "every pixel samples the face and NEAREST texel of table 3.19 ({0}x{0} "
                    "faces{1})",
                    size, powerOfTwo(size) ? "" : ", non-power-of-two");
            case Drawing::MipLevels:
                return fmt::format(
                    "Each level of a {0}x{0}{1} cube mipmap, forced by BASE_LEVEL = MAX_LEVEL, "
                    "samples its own level at the face and texel of table 3.19",
                    size, powerOfTwo(size) ? "" : " (non-power-of-two)");
            case Drawing::Perspective:
                break;
        }
        return "Explicit (s,t,r) on face tiles receding under glFrustum: the face and NEAREST "
               "texel of the perspective-correct interpolation";
    }
    Requirements requirements() const { return powerOfTwo(size) ? cubeMaps() : npotCubeMaps(); }
    // ES 1.1 has no TEXTURE_BASE_LEVEL / TEXTURE_MAX_LEVEL to force a level with
    // (es_full_spec_1.1 table 3.13): the mip-level rows are desktop-only.
    std::vector<ClientApi> apis() const { return apisOf(drawing != Drawing::MipLevels); }
    Requirements requirements(ClientApi a) const {
        if (a == ClientApi::Gl) return requirements();
        return powerOfTwo(size) ? esCubeMaps() : esNpotCubeMaps();
    }
};

constexpr ExplicitCase kExplicit[] = {
    {Drawing::Faces, 16},     {Drawing::Faces, 64},       {Drawing::Faces, 37},
    {Drawing::MipLevels, 32}, {Drawing::Perspective, 16}, {Drawing::MipLevels, 48},
};

}  // namespace

void addExplicit(Registry& r) {
    addRows(r, kExplicit, [](CaseContext& ctx, const ExplicitCase& row) {
        return row.drawing == Drawing::Perspective
                   ? perspectiveCoordinates(ctx, row.size)
                   : explicitCoordinates(ctx, row.size, row.drawing == Drawing::MipLevels);
    });
}

}  // namespace glassay::cases::cubemap
