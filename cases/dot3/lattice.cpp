// The combiner lattice: one image of 25 tiles, each tile a different unit-1 environment, chosen
// so that every function meets every operand, source and scale at least pairwise; inside a tile
// every pixel has other inputs (two random textures, a random per-vertex primary color, the
// previous stage's product), so one image checks tens of thousands of input combinations.
#include <fmt/format.h>

#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/groups.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/lattice_textures.hpp"
#include "reference/dot3/expectation.hpp"
#include "reference/hash.hpp"

namespace glassay::cases {

namespace {

using namespace dot3;

const std::vector<Requirement> kCombine = {
    {{1, 3}, {}},
    {{1, 0}, {"GL_ARB_multitexture", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_dot3"}}};
const std::vector<Requirement> kCrossbar = {
    {{1, 4}, {}},
    {{1, 3}, {"GL_ARB_texture_env_crossbar"}},
    {{1, 0},
     {"GL_ARB_multitexture", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_dot3",
      "GL_ARB_texture_env_crossbar"}}};

constexpr int kColumns = 5, kRows = 5, kMeshCells = 8;
constexpr ref::Function kRgbFunctions[] = {ref::Function::Replace,     ref::Function::Modulate,
                                           ref::Function::Add,         ref::Function::AddSigned,
                                           ref::Function::Interpolate, ref::Function::Subtract,
                                           ref::Function::Dot3Rgb,     ref::Function::Dot3Rgba};
constexpr ref::Function kAlphaFunctions[] = {ref::Function::Replace,     ref::Function::Modulate,
                                             ref::Function::Add,         ref::Function::AddSigned,
                                             ref::Function::Interpolate, ref::Function::Subtract};
constexpr ref::Operand kRgbOperands[] = {ref::Operand::SrcColor, ref::Operand::OneMinusSrcColor,
                                         ref::Operand::SrcAlpha, ref::Operand::OneMinusSrcAlpha};
constexpr ref::Operand kAlphaOperands[] = {ref::Operand::SrcAlpha, ref::Operand::OneMinusSrcAlpha};
constexpr int kScales[] = {1, 2, 4};

// Function f with o = 0, 1, 2 (and 3 for REPLACE, which reads one argument): arg i takes operand
// (o + i) mod 4 and source (f + o + i) mod P. So every function reads every operand and (with a
// pool of 4) every source over its tiles; a fixed operand at arg i meets source (f + operand)
// mod P, all of the pool over f; RGB_SCALE follows (f + o) mod 3, so every function meets every
// scale, and ALPHA_SCALE (f + 2 o + 1) mod 3. 25 environments: each costs llvmpipe a shader
// compile, which is what bounds the count.
std::vector<ref::Stage> latticeStages(const std::vector<ref::Argument>& pool) {
    const int p = static_cast<int>(pool.size());
    std::vector<ref::Stage> out;
    for (int f = 0; f < 8; ++f)
        for (int o = 0; o < (kRgbFunctions[f] == ref::Function::Replace ? 4 : 3); ++o) {
            ref::Stage s;
            s.rgb = kRgbFunctions[f];
            s.alpha = kAlphaFunctions[(f + o) % 6];
            for (int i = 0; i < 3; ++i) {
                s.rgbArgs[i] = pool[(f + o + i) % p];
                s.rgbArgs[i].operand = kRgbOperands[(o + i) % 4];
                s.alphaArgs[i] = pool[(f + 2 * o + i + 1) % p];
                s.alphaArgs[i].operand = kAlphaOperands[(o + i) % 2];
            }
            s.rgbScale = kScales[(f + o) % 3];
            s.alphaScale = kScales[(f + 2 * o + 1) % 3];
            const std::uint32_t c =
                reference::lowbias32(static_cast<std::uint32_t>(f * 4 + o + 77));
            s.constant = ref::bytesColor(c & 255, (c >> 8) & 255, (c >> 16) & 255, c >> 24);
            out.push_back(s);
        }
    return out;
}

Verdict lattice(CaseContext& ctx, const std::vector<ref::Argument>& pool, const char* what) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const analysis::Image8 tex0 = byteLattice(3), tex1 = byteLattice(4);
    std::vector<std::array<int, 4>> colors;
    for (int v = 0; v < (kMeshCells + 1) * (kMeshCells + 1); ++v) {
        const std::uint32_t c = reference::lowbias32(static_cast<std::uint32_t>(v + 1000));
        colors.push_back({static_cast<int>(c & 255), static_cast<int>((c >> 8) & 255),
                          static_cast<int>((c >> 16) & 255), static_cast<int>(c >> 24)});
    }
    const ref::Mesh mesh = ref::gridMesh(0, 0, w, h, kMeshCells, colors);
    // Unit 0 makes PREVIOUS differ from every other source: texture 0 times the primary color.
    ref::Stage first;
    first.rgbArgs[1] = first.alphaArgs[1] = {ref::Source::PrimaryColor, ref::Operand::SrcColor};
    first.alphaArgs[1].operand = ref::Operand::SrcAlpha;
    const std::vector<ref::Stage> tested = latticeStages(pool);
    std::vector<std::vector<ref::Stage>> chains;
    for (const auto& s : tested) chains.push_back({first, s});

    auto tileRect = [&](int k) {
        const int c = k % kColumns, r = k / kColumns;
        return Span{c * w / kColumns, r * h / kRows, (c + 1) * w / kColumns - c * w / kColumns,
                    (r + 1) * h / kRows - r * h / kRows};
    };
    auto tileAt = [&](int x, int y) {
        int c = 0, r = 0;
        while (c + 1 < kColumns && x >= (c + 1) * w / kColumns) ++c;
        while (r + 1 < kRows && y >= (r + 1) * h / kRows) ++r;
        return r * kColumns + c;
    };

    analysis::Image8 actual;
    {
        auto t = ctx.phase(Phase::Render);
        windowProjection(gl, w, h);
        gl::Texture t0 = bindTexture(gl, 0, tex0), t1 = bindTexture(gl, 1, tex1);
        applyStage(gl, 0, first);
        gl.Enable(GL_SCISSOR_TEST);
        for (int k = 0; k < static_cast<int>(tested.size()); ++k) {
            const Span r = tileRect(k);
            gl.Scissor(r.x0, r.y0, r.w, r.h);
            applyStage(gl, 1, tested[k]);
            drawMesh(gl, mesh, 2, {0, 0, w, h});
        }
        gl.Disable(GL_SCISSOR_TEST);
        gl.Finish();
        actual = ctx.readColor();
    }
    analysis::dot3::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        bounds = ref::expectChain(w, h,
                                  [&](int x, int y) {
                                      ref::PixelSetup p;
                                      const auto primary = ref::primaryColorAt(mesh, x, y, false);
                                      if (!primary) return p;
                                      p.stages = &chains[tileAt(x, y)];
                                      p.fragment.primary = *primary;
                                      p.fragment.textures[0] = texelAt(tex0, x, y, {0, 0, w, h});
                                      p.fragment.textures[1] = texelAt(tex1, x, y, {0, 0, w, h});
                                      return p;
                                  },
                                  {});
    }
    Judgement j;
    j.rule = fmt::format(
        "the combiner lattice ({}: 8 RGB functions x 4 operands, 6 alpha "
        "functions, scales 1/2/4, in 25 tiles) matches tables 3.23-3.25",
        what);
    j.section =
        "glspec21 3.8.13 tables 3.20, 3.23, 3.24, 3.25; ARB_texture_env_combine; "
        "ARB_texture_env_dot3; ARB_texture_env_crossbar";
    j.drawnAt = [&](int x, int y) {
        const int k = tileAt(x, y);
        return fmt::format(
            "tile {} (column {}, row {}): {} on unit 1 after MODULATE(TEXTURE, "
            "PRIMARY_COLOR)",
            k, k % kColumns, k / kColumns, describeStage(tested[k]));
    };
    return judge(ctx, actual, bounds, j);
}

}  // namespace

void addDot3Lattice(Registry& r) {
    r.add({"dot3.lattice.combine",
           "Every COMBINE function x operand x source (TEXTURE, CONSTANT, PRIMARY_COLOR, PREVIOUS) "
           "x scale pairwise, 25 environments in one image, per pixel",
           kCombine},
          [](CaseContext& ctx) {
              return lattice(ctx,
                             {{ref::Source::Texture},
                              {ref::Source::Constant},
                              {ref::Source::PrimaryColor},
                              {ref::Source::Previous}},
                             "sources TEXTURE, CONSTANT, PRIMARY_COLOR, PREVIOUS");
          });
    r.add({"dot3.lattice.crossbar",
           "The lattice with crossbar sources TEXTURE0 and TEXTURE1 beside TEXTURE, CONSTANT and "
           "PREVIOUS on unit 1, per pixel",
           kCrossbar},
          [](CaseContext& ctx) {
              return lattice(ctx,
                             {{ref::Source::TextureUnit, ref::Operand::SrcColor, 0},
                              {ref::Source::Constant},
                              {ref::Source::TextureUnit, ref::Operand::SrcColor, 1},
                              {ref::Source::Previous},
                              {ref::Source::Texture}},
                             "sources TEXTURE0, TEXTURE1, TEXTURE, CONSTANT, PREVIOUS");
          });
}

}  // namespace glassay::cases
