// The combiner lattice's environments: every function meets every operand, source and scale at
// least pairwise over the three lattice draws, and what they cover, computed once per worker.
#include "cases/dot3/lattice_plan.hpp"

#include "core/hash.hpp"
#include "reference/dot3/coverage.hpp"

namespace glassay::cases::dot3 {

namespace {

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
            const std::uint32_t c = core::lowbias32(static_cast<std::uint32_t>(f * 4 + o + 77));
            s.constant = ref::bytesColor(c & 255, (c >> 8) & 255, (c >> 16) & 255, c >> 24);
            out.push_back(s);
        }
    return out;
}

// A pool of sources and the unit its environments are tested on.
struct SourcePool {
    std::vector<ref::Argument> pool;
    int unit;
};

// The pools of the three draws; Unit0Second is the second pool the unit-0 draw picks from.
enum class Pool { Combine, Crossbar, Unit0, Unit0Second };

SourcePool sourcePool(Pool p) {
    switch (p) {
        case Pool::Combine:
            return {{{ref::Source::Texture},
                     {ref::Source::Constant},
                     {ref::Source::PrimaryColor},
                     {ref::Source::Previous}},
                    1};
        case Pool::Crossbar:
            return {{{ref::Source::TextureUnit, ref::Operand::SrcColor, 0},
                     {ref::Source::Constant},
                     {ref::Source::TextureUnit, ref::Operand::SrcColor, 1},
                     {ref::Source::Previous},
                     {ref::Source::Texture}},
                    1};
        case Pool::Unit0:
            // On unit 0 PREVIOUS is the primary color (3.8.13); TEXTURE1 reads unit 1 through
            // crossbar. The unit-0 draw picks its environments from the lattice over this pool
            // and over Unit0Second.
            return {{{ref::Source::Previous},
                     {ref::Source::Texture},
                     {ref::Source::Constant},
                     {ref::Source::TextureUnit, ref::Operand::SrcColor, 1}},
                    0};
        case Pool::Unit0Second:
            break;
    }
    return {{{ref::Source::Previous},
             {ref::Source::PrimaryColor},
             {ref::Source::Texture},
             {ref::Source::Constant}},
            0};
}

Pool poolOf(LatticeDraw d) {
    switch (d) {
        case LatticeDraw::Combine:
            return Pool::Combine;
        case LatticeDraw::Crossbar:
            return Pool::Crossbar;
        case LatticeDraw::Unit0:
            break;
    }
    return Pool::Unit0;
}

int coveredPairs(const std::vector<ref::PlacedStage>& draws) {
    int n = 0;
    for (const auto& c : ref::pairwiseCoverage(draws)) n += c.covered;
    return n;
}

std::vector<ref::PlacedStage> placedAll(Pool p) {
    const SourcePool d = sourcePool(p);
    std::vector<ref::PlacedStage> out;
    for (const auto& s : latticeStages(d.pool)) out.push_back({s, d.unit});
    return out;
}

// The environments a draw tests. The unit-0 draw keeps, in order, only those that add a pair the
// two unit-1 draws (and its environments kept so far) leave uncovered: every environment costs
// llvmpipe a shader compile.
std::vector<ref::PlacedStage> placed(LatticeDraw d) {
    if (d != LatticeDraw::Unit0) return placedAll(poolOf(d));
    std::vector<ref::PlacedStage> so = placedAll(Pool::Combine), kept;
    const auto crossbar = placedAll(Pool::Crossbar);
    so.insert(so.end(), crossbar.begin(), crossbar.end());
    int covered = coveredPairs(so);
    std::vector<ref::PlacedStage> candidates = placedAll(Pool::Unit0);
    const auto second = placedAll(Pool::Unit0Second);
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
MemoKey& addPool(MemoKey& k, Pool p) {
    const SourcePool d = sourcePool(p);
    return k.add(d.pool).add(d.unit);
}

std::shared_ptr<const std::vector<ref::PairCoverage>> familyCoverage(CaseContext& ctx) {
    MemoKey k("dot3.lattice.family_coverage");
    for (Pool p : {Pool::Combine, Pool::Crossbar, Pool::Unit0, Pool::Unit0Second}) addPool(k, p);
    return ctx.memo().get(
        k,
        [&] {
            std::vector<ref::PlacedStage> all;
            for (LatticeDraw d :
                 {LatticeDraw::Combine, LatticeDraw::Crossbar, LatticeDraw::Unit0}) {
                const auto p = placedOnce(ctx, d);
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

}  // namespace

int testedUnit(LatticeDraw d) {
    return sourcePool(poolOf(d)).unit;
}

std::shared_ptr<const std::vector<ref::PlacedStage>> placedOnce(CaseContext& ctx, LatticeDraw d) {
    MemoKey k("dot3.lattice.placed");
    addPool(k, poolOf(d));
    if (d == LatticeDraw::Unit0)
        for (Pool o : {Pool::Combine, Pool::Crossbar, Pool::Unit0Second}) addPool(k, o);
    return ctx.memo().get(
        k, [&] { return placed(d); },
        [](const std::vector<ref::PlacedStage>& v) { return v.size() * sizeof(ref::PlacedStage); });
}

// Which pairs of function, operand, source and scale this draw and the three lattice draws
// together exercise (the lattice is built to cover every pair at least once across the three).
reports::Table coverageTable(CaseContext& ctx, LatticeDraw self, int& missingPairs) {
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

}  // namespace glassay::cases::dot3
