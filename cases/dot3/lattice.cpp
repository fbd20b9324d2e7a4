// The combiner lattice: one image of 25 tiles, each tile a different unit-1 environment, chosen
// so that every function meets every operand, source and scale at least pairwise; inside a tile
// every pixel has other inputs (two random textures, a random per-vertex primary color, the
// previous stage's product), so one image checks tens of thousands of input combinations.
#include <memory>

#include <fmt/format.h>

#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/groups.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/lattice_textures.hpp"
#include "cases/dot3/requirements.hpp"
#include "reference/dot3/coverage.hpp"
#include "reference/dot3/expectation.hpp"
#include "core/hash.hpp"

namespace glassay::cases {

namespace {

using namespace dot3;

constexpr int kColumns = 5, kMeshCells = 8;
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
                core::lowbias32(static_cast<std::uint32_t>(f * 4 + o + 77));
            s.constant = ref::bytesColor(c & 255, (c >> 8) & 255, (c >> 16) & 255, c >> 24);
            out.push_back(s);
        }
    return out;
}

// The source pools of the three lattice draws, and the unit their environments are tested on.
struct LatticeDraw {
    std::vector<ref::Argument> pool;
    int unit;
};
const LatticeDraw kCombinePool = {{{ref::Source::Texture},
                                   {ref::Source::Constant},
                                   {ref::Source::PrimaryColor},
                                   {ref::Source::Previous}},
                                  1};
const LatticeDraw kCrossbarPool = {{{ref::Source::TextureUnit, ref::Operand::SrcColor, 0},
                                    {ref::Source::Constant},
                                    {ref::Source::TextureUnit, ref::Operand::SrcColor, 1},
                                    {ref::Source::Previous},
                                    {ref::Source::Texture}},
                                   1};
// On unit 0 PREVIOUS is the primary color (3.8.13); TEXTURE1 reads unit 1 through crossbar. The
// unit-0 draw picks its environments from the lattice over this pool and over kUnit0Second.
const LatticeDraw kUnit0Pool = {{{ref::Source::Previous},
                                 {ref::Source::Texture},
                                 {ref::Source::Constant},
                                 {ref::Source::TextureUnit, ref::Operand::SrcColor, 1}},
                                0};
const LatticeDraw kUnit0Second = {{{ref::Source::Previous},
                                   {ref::Source::PrimaryColor},
                                   {ref::Source::Texture},
                                   {ref::Source::Constant}},
                                  0};

int coveredPairs(const std::vector<ref::PlacedStage>& draws) {
    int n = 0;
    for (const auto& c : ref::pairwiseCoverage(draws)) n += c.covered;
    return n;
}

std::vector<ref::PlacedStage> placedAll(const LatticeDraw& d) {
    std::vector<ref::PlacedStage> out;
    for (const auto& s : latticeStages(d.pool)) out.push_back({s, d.unit});
    return out;
}

// The environments a draw tests. The unit-0 draw keeps, in order, only those that add a pair the
// two unit-1 draws (and its environments kept so far) leave uncovered: every environment costs
// llvmpipe a shader compile.
std::vector<ref::PlacedStage> placed(const LatticeDraw& d) {
    if (&d != &kUnit0Pool) return placedAll(d);
    std::vector<ref::PlacedStage> so = placedAll(kCombinePool), kept;
    const auto crossbar = placedAll(kCrossbarPool);
    so.insert(so.end(), crossbar.begin(), crossbar.end());
    int covered = coveredPairs(so);
    std::vector<ref::PlacedStage> candidates = placedAll(d);
    const auto second = placedAll(kUnit0Second);
    candidates.insert(candidates.end(), second.begin(), second.end());
    for (const auto& s : candidates) {
        so.push_back(s);
        const int now = coveredPairs(so);
        if (now > covered) {
            kept.push_back(s);
            covered = now;
        } else {
            so.pop_back();
        }
    }
    return kept;
}

// Every lattice case needs placed() of all three draws and the coverage of their union: the
// worker's memo computes them once. The key holds every pool placed() reads for the draw.
MemoKey& addPool(MemoKey& k, const LatticeDraw& d) {
    return k.add(d.pool).add(d.unit);
}

std::shared_ptr<const std::vector<ref::PlacedStage>> placedOnce(CaseContext& ctx,
                                                                const LatticeDraw& d) {
    MemoKey k("dot3.lattice.placed");
    addPool(k, d);
    if (&d == &kUnit0Pool)
        for (const LatticeDraw* o : {&kCombinePool, &kCrossbarPool, &kUnit0Second}) addPool(k, *o);
    return ctx.memo().get(
        k, [&] { return placed(d); },
        [](const std::vector<ref::PlacedStage>& v) { return v.size() * sizeof(ref::PlacedStage); });
}

std::shared_ptr<const std::vector<ref::PairCoverage>> familyCoverage(CaseContext& ctx) {
    MemoKey k("dot3.lattice.family_coverage");
    for (const LatticeDraw* d : {&kCombinePool, &kCrossbarPool, &kUnit0Pool, &kUnit0Second})
        addPool(k, *d);
    return ctx.memo().get(
        k,
        [&] {
            std::vector<ref::PlacedStage> all;
            for (const LatticeDraw* d : {&kCombinePool, &kCrossbarPool, &kUnit0Pool}) {
                const auto p = placedOnce(ctx, *d);
                all.insert(all.end(), p->begin(), p->end());
            }
            return ref::pairwiseCoverage(all);
        },
        [](const std::vector<ref::PairCoverage>& v) {
            std::size_t n = 0;
            for (const auto& c : v) n += sizeof c + c.missing.size() * 64;
            return n;
        });
}

// Which pairs of function, operand, source and scale this draw and the three lattice draws
// together exercise (the issue asks for every pair at least once across the family).
reports::Table coverageTable(CaseContext& ctx, const LatticeDraw& self, int& missingPairs) {
    const auto mine = ref::pairwiseCoverage(*placedOnce(ctx, self));
    const auto familyKept = familyCoverage(ctx);  // held: with the memo off nothing else is
    const auto& family = *familyKept;
    reports::Table t{
        "Pairwise coverage of the combiner lattice (sources told apart by what they "
        "read: PREVIOUS on unit 0 is the primary color)",
        {"pair", "pairs", "covered here", "covered by the three lattice cases",
         "missing from all three"},
        {}};
    missingPairs = 0;
    for (std::size_t i = 0; i < family.size(); ++i) {
        missingPairs += family[i].total - family[i].covered;
        std::string missing;
        for (const auto& m : family[i].missing) missing += (missing.empty() ? "" : "; ") + m;
        t.rows.push_back({family[i].kind, std::to_string(family[i].total),
                          std::to_string(mine[i].covered), std::to_string(family[i].covered),
                          missing.empty() ? "none" : missing});
    }
    return t;
}

// The lattice case's inputs, made on the CPU before anything is drawn.
struct LatticeInputs {
    core::Image8 tex0, tex1;
    ref::Mesh mesh;
    std::vector<ref::Stage> tested;
};

LatticeInputs latticeInputs(CaseContext& ctx, const LatticeDraw& draw, int w, int h) {
    LatticeInputs in{byteLattice(3), byteLattice(4), {}, {}};
    std::vector<std::array<int, 4>> colors;
    for (int v = 0; v < (kMeshCells + 1) * (kMeshCells + 1); ++v) {
        const std::uint32_t c = core::lowbias32(static_cast<std::uint32_t>(v + 1000));
        colors.push_back({static_cast<int>(c & 255), static_cast<int>((c >> 8) & 255),
                          static_cast<int>((c >> 16) & 255), static_cast<int>(c >> 24)});
    }
    in.mesh = ref::gridMesh(0, 0, w, h, kMeshCells, colors);
    const auto kept = placedOnce(ctx, draw);
    for (const auto& p : *kept) in.tested.push_back(p.stage);
    return in;
}

Verdict lattice(CaseContext& ctx, const LatticeDraw& draw, const char* what) {
    const bool onUnit0 = draw.unit == 0;
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    LatticeInputs in;
    {
        auto t = ctx.phase(Phase::Setup);
        in = latticeInputs(ctx, draw, w, h);
    }
    const core::Image8 &tex0 = in.tex0, &tex1 = in.tex1;
    const ref::Mesh& mesh = in.mesh;
    const std::vector<ref::Stage>& tested = in.tested;
    // Unit 0 makes PREVIOUS differ from every other source: texture 0 times the primary color.
    ref::Stage first;
    first.rgbArgs[1] = first.alphaArgs[1] = {ref::Source::PrimaryColor, ref::Operand::SrcColor};
    first.alphaArgs[1].operand = ref::Operand::SrcAlpha;
    // Tested on unit 0: unit 1 (its texture read as TEXTURE1) only passes the result on.
    ref::Stage pass;
    pass.rgb = pass.alpha = ref::Function::Replace;
    pass.rgbArgs[0] = {ref::Source::Previous, ref::Operand::SrcColor};
    pass.alphaArgs[0] = {ref::Source::Previous, ref::Operand::SrcAlpha};
    const int kRows = (static_cast<int>(tested.size()) + kColumns - 1) / kColumns;
    std::vector<std::vector<ref::Stage>> chains;
    for (const auto& s : tested)
        chains.push_back(onUnit0 ? std::vector<ref::Stage>{s, pass}
                                 : std::vector<ref::Stage>{first, s});

    auto tileRect = [&](int k) {
        const int c = k % kColumns, r = k / kColumns;
        return Span{c * w / kColumns, r * h / kRows, (c + 1) * w / kColumns - c * w / kColumns,
                    (r + 1) * h / kRows - r * h / kRows};
    };
    // Tile column of each x and row of each y, looked up per pixel instead of divided out.
    std::vector<int> columnOf(static_cast<std::size_t>(w)), rowOf(static_cast<std::size_t>(h));
    for (int x = 0, c = 0; x < w; ++x) {
        while (c + 1 < kColumns && x >= (c + 1) * w / kColumns) ++c;
        columnOf[x] = c;
    }
    for (int y = 0, r = 0; y < h; ++y) {
        while (r + 1 < kRows && y >= (r + 1) * h / kRows) ++r;
        rowOf[y] = r;
    }
    auto tileAt = [&](int x, int y) { return rowOf[y] * kColumns + columnOf[x]; };

    core::Image8 actual;
    {
        auto t = ctx.phase(Phase::Render);
        windowProjection(gl, w, h);
        gl::Texture t0 = bindTexture(gl, 0, tex0), t1 = bindTexture(gl, 1, tex1);
        applyStage(gl, onUnit0 ? 1 : 0, onUnit0 ? pass : first);
        gl.Enable(GL_SCISSOR_TEST);
        for (int k = 0; k < static_cast<int>(tested.size()); ++k) {
            const Span r = tileRect(k);
            gl.Scissor(r.x0, r.y0, r.w, r.h);
            applyStage(gl, draw.unit, tested[k]);
            drawMesh(gl, mesh, 2, {0, 0, w, h});
        }
        gl.Disable(GL_SCISSOR_TEST);
        actual = ctx.readColor();
    }
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        const ref::MeshIndex located(mesh, 0, 0, w, h);
        const ref::NearestTexels texels0(tex0, {0, 0, w, h}, w, h),
            texels1(tex1, {0, 0, w, h}, w, h);
        bounds = ref::expectChain(w, h,
                                  [&](int x, int y) {
                                      ref::PixelSetup p;
                                      const auto primary = located.primaryColorAt(x, y, false);
                                      if (!primary) return p;
                                      const int k = tileAt(x, y);
                                      if (k >= static_cast<int>(chains.size())) return p;
                                      p.stages = &chains[k];
                                      p.fragment.primary = *primary;
                                      p.fragment.textures[0] = texels0.at(x, y);
                                      p.fragment.textures[1] = texels1.at(x, y);
                                      return p;
                                  },
                                  {});
    }
    Judgement j;
    j.rule = fmt::format(
        "the combiner lattice ({}: RGB functions x operands, alpha functions, scales 1/2/4, in {} "
        "tiles) matches tables 3.23-3.25",
        what, tested.size());
    j.section =
        "glspec21 3.8.13 tables 3.20, 3.23, 3.24, 3.25; ARB_texture_env_combine; "
        "ARB_texture_env_dot3; ARB_texture_env_crossbar";
    j.drawnAt = [&](int x, int y) {
        const int k = tileAt(x, y);
        if (k >= static_cast<int>(tested.size())) return std::string("no tile (left clear)");
        return fmt::format("tile {} (column {}, row {}): {} {}", k, k % kColumns, k / kColumns,
                           describeStage(tested[k]),
                           onUnit0
                               ? "on unit 0 (PREVIOUS = PRIMARY_COLOR), unit 1 REPLACE(PREVIOUS)"
                               : "on unit 1 after MODULATE(TEXTURE, PRIMARY_COLOR)");
    };
    Verdict v = judge(ctx, actual, bounds, j);
    int missing = 0;
    {
        auto t = ctx.phase(Phase::Reference);  // what the lattice covers, by construction
        v.tables.push_back(coverageTable(ctx, draw, missing));
    }
    // Zero by construction; a change to the lattice that loses a pair shows here.
    v.metrics["lattice_pairs_missing"] = missing;
    return v;
}

}  // namespace

void addDot3Lattice(Registry& r) {
    r.add({"dot3.lattice.combine",
           "Every COMBINE function x operand x source (TEXTURE, CONSTANT, PRIMARY_COLOR, PREVIOUS) "
           "x scale pairwise, 25 environments in one image, per pixel",
           combineDot3Requirements()},
          [](CaseContext& ctx) {
              return lattice(ctx, kCombinePool,
                             "sources TEXTURE, CONSTANT, PRIMARY_COLOR, PREVIOUS");
          });
    r.add({"dot3.lattice.crossbar",
           "The lattice with crossbar sources TEXTURE0 and TEXTURE1 beside TEXTURE, CONSTANT and "
           "PREVIOUS on unit 1, per pixel",
           crossbarRequirements()},
          [](CaseContext& ctx) {
              return lattice(ctx, kCrossbarPool,
                             "sources TEXTURE0, TEXTURE1, TEXTURE, CONSTANT, PREVIOUS");
          });
    r.add({"dot3.lattice.unit0",
           "The lattice on texture unit 0, where PREVIOUS is the primary color, with TEXTURE, "
           "CONSTANT and crossbar TEXTURE1, per pixel",
           crossbarRequirements()},
          [](CaseContext& ctx) {
              return lattice(ctx, kUnit0Pool,
                             "on unit 0: sources PREVIOUS (= PRIMARY_COLOR), TEXTURE, CONSTANT, "
                             "TEXTURE1");
          });
}

}  // namespace glassay::cases
