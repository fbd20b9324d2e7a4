// The group dot3.lattice: one image of 25 tiles, each tile a different environment on the tested
// unit, chosen so that every function meets every operand, source and scale at least pairwise
// (lattice_plan.cpp); inside a tile every pixel has other inputs (two random textures, a random
// per-vertex primary color, the previous stage's product), so one image checks tens of thousands
// of input combinations.
#include <fmt/format.h>

#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/lattice_plan.hpp"
#include "cases/dot3/lattice_textures.hpp"
#include "cases/dot3/requirements.hpp"
#include "cases/dot3/rows.hpp"
#include "core/hash.hpp"
#include "harness/registry.hpp"
#include "reference/dot3/expectation.hpp"

namespace glassay::cases::dot3 {

namespace {

constexpr int kColumns = 5, kMeshCells = 8;

struct LatticeCase : GroupRow<LatticeCase> {
    static constexpr const char* kGroup = "lattice";
    LatticeDraw draw;
    const char* what;  // the sources, for the rule the verdict states
};

constexpr LatticeCase kLatticeCases[] = {
    {{"combine",
      "Every COMBINE function x operand x source (TEXTURE, CONSTANT, PRIMARY_COLOR, PREVIOUS) "
      "x scale pairwise, 25 environments in one image, per pixel",
      combineDot3Requirements, esCombineRequirements},
     LatticeDraw::Combine,
     "sources TEXTURE, CONSTANT, PRIMARY_COLOR, PREVIOUS"},
    {{"crossbar",
      "The lattice with crossbar sources TEXTURE0 and TEXTURE1 beside TEXTURE, CONSTANT and "
      "PREVIOUS on unit 1, per pixel",
      crossbarRequirements, esCrossbarRequirements},
     LatticeDraw::Crossbar,
     "sources TEXTURE0, TEXTURE1, TEXTURE, CONSTANT, PREVIOUS"},
    {{"unit0",
      "The lattice on texture unit 0, where PREVIOUS is the primary color, with TEXTURE, "
      "CONSTANT and crossbar TEXTURE1, per pixel",
      crossbarRequirements, esCrossbarRequirements},
     LatticeDraw::Unit0,
     "on unit 0: sources PREVIOUS (= PRIMARY_COLOR), TEXTURE, CONSTANT, TEXTURE1"},
};

// The lattice case's inputs, made on the CPU before anything is drawn: the textures, the mesh
// with its random colors, the tested environments, one chain per tile and the tile layout.
struct LatticeInputs {
    LatticeInputs(CaseContext& ctx, LatticeDraw draw, int w, int h);

    // The environment of the other unit: with unit 1 tested, unit 0 makes PREVIOUS differ from
    // every other source (texture 0 times the primary color); with unit 0 tested, unit 1 (its
    // texture read as TEXTURE1) only passes the result on.
    ref::Stage other() const { return onUnit0 ? pass : first; }
    int tileAt(int x, int y) const { return rowOf[y] * kColumns + columnOf[x]; }
    Span tileRect(int k, int w, int h) const {
        const int c = k % kColumns, r = k / kColumns;
        return Span{c * w / kColumns, r * h / rows, (c + 1) * w / kColumns - c * w / kColumns,
                    (r + 1) * h / rows - r * h / rows};
    }

    bool onUnit0;
    int unit;
    core::Image8 tex0 = byteLattice(3), tex1 = byteLattice(4);
    ref::Mesh mesh;
    std::vector<ref::Stage> tested;
    ref::Stage first, pass;
    std::vector<std::vector<ref::Stage>> chains;  // per tile
    int rows = 0;
    std::vector<int> columnOf, rowOf;  // the tile column of each x, row of each y
};

LatticeInputs::LatticeInputs(CaseContext& ctx, LatticeDraw draw, int w, int h)
    : onUnit0(testedUnit(draw) == 0), unit(testedUnit(draw)) {
    std::vector<std::array<int, 4>> colors;
    for (int v = 0; v < (kMeshCells + 1) * (kMeshCells + 1); ++v) {
        const std::uint32_t c = core::lowbias32(static_cast<std::uint32_t>(v + 1000));
        colors.push_back({static_cast<int>(c & 255), static_cast<int>((c >> 8) & 255),
                          static_cast<int>((c >> 16) & 255), static_cast<int>(c >> 24)});
    }
    mesh = ref::gridMesh(0, 0, w, h, kMeshCells, colors);
    const auto kept = placedOnce(ctx, draw);
    for (const auto& p : *kept) tested.push_back(p.stage);

    first.rgbArgs[1] = first.alphaArgs[1] = {ref::Source::PrimaryColor, ref::Operand::SrcColor};
    first.alphaArgs[1].operand = ref::Operand::SrcAlpha;
    pass.rgb = pass.alpha = ref::Function::Replace;
    pass.rgbArgs[0] = {ref::Source::Previous, ref::Operand::SrcColor};
    pass.alphaArgs[0] = {ref::Source::Previous, ref::Operand::SrcAlpha};
    for (const auto& s : tested)
        chains.push_back(onUnit0 ? std::vector<ref::Stage>{s, pass}
                                 : std::vector<ref::Stage>{first, s});

    rows = (static_cast<int>(tested.size()) + kColumns - 1) / kColumns;
    columnOf.resize(static_cast<std::size_t>(w));
    rowOf.resize(static_cast<std::size_t>(h));
    for (int x = 0, c = 0; x < w; ++x) {
        while (c + 1 < kColumns && x >= (c + 1) * w / kColumns) ++c;
        columnOf[x] = c;
    }
    for (int y = 0, r = 0; y < h; ++y) {
        while (r + 1 < rows && y >= (r + 1) * h / rows) ++r;
        rowOf[y] = r;
    }
}

core::Image8 renderLattice(CaseContext& ctx, const LatticeInputs& in) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    auto t = ctx.phase(Phase::Render);
    windowProjection(gl, w, h);
    gl::Texture t0 = bindTexture(gl, 0, in.tex0), t1 = bindTexture(gl, 1, in.tex1);
    applyStage(gl, in.onUnit0 ? 1 : 0, in.other());
    gl.Enable(GL_SCISSOR_TEST);
    for (int k = 0; k < static_cast<int>(in.tested.size()); ++k) {
        const Span r = in.tileRect(k, w, h);
        gl.Scissor(r.x0, r.y0, r.w, r.h);
        applyStage(gl, in.unit, in.tested[k]);
        drawMesh(gl, in.mesh, 2, {0, 0, w, h});
    }
    gl.Disable(GL_SCISSOR_TEST);
    return ctx.readColor();
}

core::ByteBounds latticeBounds(const LatticeInputs& in, int w, int h) {
    const ref::MeshIndex located(in.mesh, 0, 0, w, h);
    const ref::NearestTexels texels0(in.tex0, {0, 0, w, h}, w, h),
        texels1(in.tex1, {0, 0, w, h}, w, h);
    return ref::expectChain(w, h,
                            [&](int x, int y) {
                                ref::PixelSetup p;
                                const auto primary = located.primaryColorAt(x, y, false);
                                if (!primary) return p;
                                const int k = in.tileAt(x, y);
                                if (k >= static_cast<int>(in.chains.size())) return p;
                                p.stages = &in.chains[k];
                                p.fragment.primary = *primary;
                                p.fragment.textures[0] = texels0.at(x, y);
                                p.fragment.textures[1] = texels1.at(x, y);
                                return p;
                            },
                            {});
}

Judgement latticeJudgement(const LatticeInputs& in, const char* what) {
    Judgement j;
    j.rule = fmt::format(
        "the combiner lattice ({}: RGB functions x operands, alpha functions, scales 1/2/4, in {} "
        "tiles) matches tables 3.23-3.25",
        what, in.tested.size());
    j.section =
        "glspec21 3.8.13 tables 3.20, 3.23, 3.24, 3.25; ARB_texture_env_combine; "
        "ARB_texture_env_dot3; ARB_texture_env_crossbar";
    j.esSection =
        "es_full_spec_1.1 3.7.12 tables 3.17, 3.18, 3.19; OES_texture_env_crossbar (extension "
        "pack, chapter 2, table 2.1) for TEXTUREn";
    j.drawnAt = [&in](int x, int y) {
        const int k = in.tileAt(x, y);
        if (k >= static_cast<int>(in.tested.size())) return std::string("no tile (left clear)");
        return fmt::format("tile {} (column {}, row {}): {} {}", k, k % kColumns, k / kColumns,
                           describeStage(in.tested[k]),
                           in.onUnit0
                               ? "on unit 0 (PREVIOUS = PRIMARY_COLOR), unit 1 REPLACE(PREVIOUS)"
                               : "on unit 1 after MODULATE(TEXTURE, PRIMARY_COLOR)");
    };
    return j;
}

Verdict lattice(CaseContext& ctx, const LatticeCase& c) {
    const int w = ctx.width(), h = ctx.height();
    std::unique_ptr<LatticeInputs> in;
    {
        auto t = ctx.phase(Phase::Setup);
        in = std::make_unique<LatticeInputs>(ctx, c.draw, w, h);
    }
    const core::Image8 actual = renderLattice(ctx, *in);
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        bounds = latticeBounds(*in, w, h);
    }
    Verdict v = judge(ctx, actual, bounds, latticeJudgement(*in, c.what));
    int missing = 0;
    {
        auto t = ctx.phase(Phase::Reference);  // what the lattice covers, by construction
        v.tables.push_back(coverageTable(ctx, c.draw, missing));
    }
    // Zero by construction; a change to the lattice that loses a pair shows here.
    v.metrics["lattice_pairs_missing"] = missing;
    return v;
}

}  // namespace

void addLattice(Registry& r) {
    addRows(r, kLatticeCases, lattice);
}

}  // namespace glassay::cases::dot3
