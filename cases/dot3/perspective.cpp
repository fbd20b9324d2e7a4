// Perspective-correct interpolation of what DOT3 bump mapping feeds the combiners: a quad
// receding from the eye (clip w 1 at its near edge, 4 at its far edge) through a real Frustum
// projection. The left quad shows its primary color (REPLACE(PRIMARY_COLOR)), the right quad its
// texture (REPLACE(TEXTURE), NEAREST), so a wrong color and a wrong texture coordinate are told
// apart. glspec21 3.5.1 equation 3.8 divides every datum by the vertex's clip w; appendix J.5:
// from 2.1 on this holds for all fragment attributes except depth. Before 2.1 the GL let
// PERSPECTIVE_CORRECTION_HINT trade it for interpolation linear in window coordinates, so on such
// a context either reading passes and the one taken is reported as a choice. OpenGL ES 1.1 has
// the older rule (es_full_spec_1.1 3.5.1: equation 3.6 may be approximated, acceptable for
// colors, distorting for texture coordinates), stated per datum: the primary color (left quad)
// and the texture coordinates (right quad) each take either reading.
#include <fmt/format.h>

#include "cases/common/portable.hpp"
#include "cases/dot3/bodies.hpp"
#include "cases/dot3/bump_mapping.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/lattice_textures.hpp"
#include "reference/dot3/expectation.hpp"
#include "reference/dot3/normal_map.hpp"
#include "reference/dot3/scene.hpp"

namespace glassay::cases::dot3 {

namespace {

// Frustum(-0.5, 0.5, -0.5, 0.5, 0.5, 16): x_clip = x_eye, y_clip = y_eye, w_clip = -z_eye, all
// exact in floating point. The eye coordinates are chosen so that every vertex lands on a whole
// window pixel (x_eye = ndc * w with ndc dyadic for power-of-two framebuffers; otherwise within a
// float rounding, far below the rasterizer's subpixel grid): no subpixel snapping moves a vertex
// away from where the reference puts it.
constexpr double kNear = 0.5, kFar = 16.0, kFarW = 4.0;

struct PerspectiveQuad {
    ref::Mesh mesh;  // window positions, clip w, colors, texture coordinates
    std::vector<std::array<float, 4>> eye;
};

// The quad over window columns [x0, x0 + pw): its near edge at the bottom, the far edge narrower
// at the top, as a floor seen from above it.
PerspectiveQuad quad(int x0, int pw, int w, int h) {
    PerspectiveQuad q;
    const int yb = static_cast<int>(std::lround(0.06 * h)),
              yt = static_cast<int>(std::lround(0.94 * h));
    const int xs[4] = {x0 + static_cast<int>(std::lround(0.04 * pw)),
                       x0 + static_cast<int>(std::lround(0.96 * pw)),
                       x0 + static_cast<int>(std::lround(0.30 * pw)),
                       x0 + static_cast<int>(std::lround(0.70 * pw))};
    const int ys[4] = {yb, yb, yt, yt};
    const double ws[4] = {1, 1, kFarW, kFarW};
    // Order as gridMesh: (0,0), (1,0), (0,1), (1,1); triangles (0, 1, 3) and (0, 3, 2).
    q.mesh.colors = {{255, 16, 0, 255}, {0, 255, 32, 64}, {24, 0, 255, 160}, {255, 240, 8, 0}};
    q.mesh.texcoords = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    q.mesh.triangles = {{0, 1, 3}, {0, 3, 2}};
    for (int v = 0; v < 4; ++v) {
        q.mesh.positions.push_back({static_cast<double>(xs[v]), static_cast<double>(ys[v])});
        q.mesh.clipW.push_back(ws[v]);
        const double nx = 2.0 * xs[v] / w - 1.0, ny = 2.0 * ys[v] / h - 1.0;
        q.eye.push_back({static_cast<float>(nx * ws[v]), static_cast<float>(ny * ws[v]),
                         static_cast<float>(-ws[v]), 1.f});
    }
    return q;
}

// The texels NEAREST may pick for interpolated coordinates (s, t) with their bounds.
ref::ColorInterval texelsAt(const core::Image8& tex, const std::array<ref::Interval, 3>& st) {
    ref::ColorInterval out{};
    bool first = true;
    const ref::TexelRange ry = ref::nearestTexelRange(st[1], tex.height),
                          rx = ref::nearestTexelRange(st[0], tex.width);
    for (int ty = ry.lo; ty <= ry.hi; ++ty)
        for (int tx = rx.lo; tx <= rx.hi; ++tx)
            for (int c = 0; c < 4; ++c) {
                const auto v = ref::Interval::byte(tex.at(tx, ty, c));
                out[c] = first ? v : ref::hull(out[c], v);
                if (c == 3) first = false;
            }
    return out;
}

void frustumProjection(const gl::Api& gl, int w, int h) {
    gl.Viewport(0, 0, w, h);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    frustum(gl, -kNear, kNear, -kNear, kNear, kNear, kFar);
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
}

ref::Stage replaceOf(ref::Source src) {
    ref::Stage s;
    s.rgb = s.alpha = ref::Function::Replace;
    s.rgbArgs[0] = {src, ref::Operand::SrcColor};
    s.alphaArgs[0] = {src, ref::Operand::SrcAlpha};
    return s;
}

// Where a quad lies: each over its half of the framebuffer (x < w / 2 reads the left quad).
std::array<ref::MeshIndex, 2> locateQuads(const PerspectiveQuad (&quads)[2], int w, int h) {
    return {ref::MeshIndex(quads[0].mesh, 0, 0, w / 2, h),
            ref::MeshIndex(quads[1].mesh, w / 2, 0, w - w / 2, h)};
}

// The texels NEAREST may pick for the mesh's texture coordinates at every location `all` of a pixel
// (a pixel on a shared edge may belong to either triangle): their hull.
ref::ColorInterval texelsOver(const core::Image8& tex, const ref::Mesh& mesh,
                              std::span<const ref::Barycentric> all, ref::Interpolation how) {
    ref::ColorInterval out = texelsAt(tex, ref::interpolatedTexcoord(mesh, all[0], how));
    for (std::size_t i = 1; i < all.size(); ++i) {
        const auto other = texelsAt(tex, ref::interpolatedTexcoord(mesh, all[i], how));
        for (int c = 0; c < 4; ++c) out[c] = ref::hull(out[c], other[c]);
    }
    return out;
}

// The two quads' bounds when every attribute interpolates `how`.
core::ByteBounds perspectiveBounds(const PerspectiveQuad (&quads)[2],
                                   const std::vector<ref::Stage> (&chains)[2],
                                   const core::Image8& tex, ref::Interpolation how,
                                   const std::array<ref::MeshIndex, 2>& located, int w, int h) {
    return ref::expectChain(w, h,
                            [&](int x, int y) {
                                ref::PixelSetup p;
                                const int k = x < w / 2 ? 0 : 1;
                                const auto all = located[k].all(x, y);
                                if (all.empty()) return p;
                                p.stages = &chains[k];
                                p.fragment.primary =
                                    *ref::primaryColorOf(quads[k].mesh, all, false, how);
                                p.fragment.textures[0] = texelsOver(tex, quads[k].mesh, all, how);
                                return p;
                            },
                            {});
}

// `correct` with the columns of the quads `fromLinear` names (0: x < w / 2) taken from `linear`.
core::ByteBounds mixedBounds(const core::ByteBounds& correct, const core::ByteBounds& linear,
                             std::array<bool, 2> fromLinear, int w) {
    if (!fromLinear[0] && !fromLinear[1]) return correct;
    core::ByteBounds out = correct;
    const int h = correct.lo.height;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!fromLinear[x < w / 2 ? 0 : 1]) continue;
            for (int c = 0; c < 4; ++c) {
                out.lo.at(x, y, c) = linear.lo.at(x, y, c);
                out.hi.at(x, y, c) = linear.hi.at(x, y, c);
                out.exact.at(x, y, c) = linear.exact.at(x, y, c);
            }
        }
    return out;
}

// Per quad, whether the screen-linear reading explains `actual` better than the correct one. The
// specs that allow the approximation (GL before 2.1, ES 1.1 3.5.1) allow it per datum, so the
// color (left) and the texture coordinates (right) may differ: the four pairs are tried.
std::array<bool, 2> closerReadings(const core::Image8& actual, const core::ByteBounds& correct,
                                   const core::ByteBounds& linear, int w) {
    std::array<bool, 2> best = {false, false};
    long fewest = -1;
    for (int m = 0; m < 4; ++m) {
        const std::array<bool, 2> pair = {(m & 1) != 0, (m & 2) != 0};
        const long failing = static_cast<long>(
            analysis::dot3::checkBounds(actual, mixedBounds(correct, linear, pair, w)).failing);
        if (fewest < 0 || failing < fewest) {
            fewest = failing;
            best = pair;
        }
    }
    return best;
}

Judgement perspectiveJudgement(bool linearAllowed, int w) {
    Judgement j;
    j.rule = linearAllowed
                 ? "under a perspective projection the primary color (left quad) and texture "
                   "coordinates (right quad) interpolate per equation 3.8 or, where the spec "
                   "lets it be approximated (GL before 2.1, ES 1.1), linearly in window "
                   "coordinates"
                 : "under a perspective projection the primary color (left quad) and the texture "
                   "coordinates (right quad) interpolate perspective-correctly";
    j.section =
        "glspec21 3.5.1 equation 3.8 (each datum divided by its vertex's clip w); appendix J.5 "
        "(required for all attributes but depth from 2.1); 3.8.8 (NEAREST)";
    j.esSection =
        "es_full_spec_1.1 3.5.1 equation 3.6 (each datum divided by its vertex's clip w; the GL "
        "may approximate it by interpolation linear in window coordinates); 3.7.8 (NEAREST)";
    j.drawnAt = [w](int x, int) {
        return x < w / 2 ? std::string("left quad, REPLACE(PRIMARY_COLOR): the interpolated color")
                         : std::string(
                               "right quad, REPLACE(TEXTURE): the texel at the "
                               "interpolated texture coordinates");
    };
    return j;
}

}  // namespace

Verdict perspectiveInterpolation(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const core::Image8 tex = byteLattice(7);
    const PerspectiveQuad quads[2] = {quad(0, w / 2, w, h), quad(w / 2, w - w / 2, w, h)};
    const std::vector<ref::Stage> chains[2] = {{replaceOf(ref::Source::PrimaryColor)},
                                               {replaceOf(ref::Source::Texture)}};

    core::Image8 actual;
    {
        auto t = ctx.phase(Phase::Render);
        frustumProjection(gl, w, h);
        gl::Texture t0 = bindTexture(gl, 0, tex);
        for (int k = 0; k < 2; ++k) {
            applyStage(gl, 0, chains[k][0]);
            drawMesh(gl, quads[k].mesh, {{true, {}}}, quads[k].eye);
        }
        actual = ctx.readColor();
    }
    core::ByteBounds correct, linear;
    {
        auto t = ctx.phase(Phase::Reference);
        const auto located = locateQuads(quads, w, h);
        correct = perspectiveBounds(quads, chains, tex, ref::Interpolation::PerspectiveCorrect,
                                    located, w, h);
        linear =
            perspectiveBounds(quads, chains, tex, ref::Interpolation::ScreenLinear, located, w, h);
    }
    // Before GL 2.1 (and on ES 1.1) the screen-linear reading is allowed too, per quad (see the
    // top of the file).
    const bool linearAllowed = ctx.es() || !ctx.glInfo.atLeast(2, 1);
    std::array<bool, 2> useLinear = {false, false};  // left (color), right (texture)
    if (linearAllowed) {
        auto t = ctx.phase(Phase::Analysis);
        useLinear = closerReadings(actual, correct, linear, w);
    }
    Verdict v = judge(ctx, actual, mixedBounds(correct, linear, useLinear, w),
                      perspectiveJudgement(linearAllowed, w));
    // How many pixels tell the two readings apart: the case's power to see the difference.
    v.metrics["pixels_where_screen_linear_is_outside"] = static_cast<double>(
        analysis::dot3::checkBounds(analysis::dot3::exactImage(linear), correct).failing);
    if (linearAllowed) {
        auto reading = [](bool lin) {
            return lin ? "linear in window coordinates (allowed before GL 2.1 and on ES 1.1)"
                       : "perspective-correct (equation 3.8; ES 1.1: 3.6)";
        };
        v.info["choice.color_interpolation"] = reading(useLinear[0]);
        if (ctx.es()) v.info["choice.texcoord_interpolation"] = reading(useLinear[1]);
    }
    return v;
}

// The two stages of the bump mapping on the receding quad: per-vertex light vectors (the tilted
// quad's, light at one position on its circle), normal map and base texture, all
// perspective-correct.
Verdict perspectiveBumpMapping(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const BumpTextures textures = bumpTextures();
    const core::Image8 &normals = textures.normals, &base = textures.base;
    PerspectiveQuad q = quad(0, w, w, h);
    const ref::BumpScene scene = ref::tiltedQuad();
    q.mesh.colors = ref::vertexLightColors(scene, ref::circlingLight(scene, 0.9), 1);
    const std::vector<ref::Stage> stages = ref::bumpThenModulate();

    const core::Image8 actual = renderBumpMapping(
        ctx, textures, stages, [&] { frustumProjection(gl, w, h); },
        [&] {
            drawMesh(gl, q.mesh, {{true, {}}, {true, {}}}, q.eye);
        });
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        const ref::MeshIndex located(q.mesh, 0, 0, w, h);
        bounds = ref::expectChain(w, h,
                                  [&](int x, int y) {
                                      ref::PixelSetup p;
                                      const auto all = located.all(x, y);
                                      if (all.empty()) return p;
                                      p.stages = &stages;
                                      p.fragment.primary = *ref::primaryColorOf(q.mesh, all, false);
                                      for (int u = 0; u < 2; ++u)
                                          p.fragment.textures[u] =
                                              texelsOver(u ? base : normals, q.mesh, all,
                                                         ref::Interpolation::PerspectiveCorrect);
                                      return p;
                                  },
                                  {});
    }
    Judgement j;
    j.rule =
        "bump mapping of a receding quad under Frustum (stage 0 DOT3_RGB(PRIMARY_COLOR light "
        "vector, TEXTURE normal map), stage 1 MODULATE(TEXTURE base, PREVIOUS)), light vectors "
        "and texture coordinates interpolated perspective-correctly";
    j.section =
        "glspec21 3.5.1 equation 3.8 and appendix J.5; 3.8.13 tables 3.23-3.24 (DOT3_RGB, "
        "MODULATE, PREVIOUS)";
    return judge(ctx, actual, bounds, j);
}

}  // namespace glassay::cases::dot3
