#include "cases/stencil/lattice_case.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "analysis/stencil/lattice_compare.hpp"
#include "analysis/stencil/stencil_compare.hpp"
#include "cases/stencil/lattice_draw.hpp"
#include "reference/stencil/lattice.hpp"

namespace glassay::cases::stencil {

namespace rs = reference::stencil;
namespace as = analysis::stencil;

namespace {

constexpr std::array<std::uint8_t, 4> kWhite{255, 255, 255, 255}, kClear{0, 0, 0, 0};

rs::Op opOf(const rs::FaceState& s, rs::Slot slot) {
    return slot == rs::Slot::Sfail ? s.sfail : slot == rs::Slot::Dpfail ? s.dpfail : s.dppass;
}

// "dpfail op INCR gives the wrong value at 256 of 512 pixels (first at 40,0: start 0, got 0,
// expected 1)"; then what the colour buffer shows.
std::string describeTile(const as::TileDiff& t, const rs::FaceState& s,
                         const rs::LatticeExpectation& e) {
    std::string out;
    if (t.stencilMismatches) {
        const auto slot = static_cast<rs::Slot>(e.slot.at(t.firstX, t.firstY));
        out = fmt::format(
            "stencil wrong at {} of {} pixels (first at {},{}: start {}, {} op {} under {}, got "
            "{}, expected {})",
            t.stencilMismatches, t.pixels, t.firstX, t.firstY,
            rs::Lattice::start(t.firstX, t.firstY), rs::slotName(slot), rs::opName(opOf(s, slot)),
            rs::funcName(s.func), t.firstActual, t.firstExpected);
    }
    if (t.wroteWhenRejected || t.missingWrites) {
        if (!out.empty()) out += "; ";
        out += fmt::format(
            "colour: {} fragments the stencil or depth test rejects wrote colour, {} that pass "
            "did not (first at {},{}: start {})",
            t.wroteWhenRejected, t.missingWrites, t.colorX, t.colorY,
            rs::Lattice::start(t.colorX, t.colorY));
    }
    return out;
}

std::string hex(std::uint32_t v) {
    return fmt::format("{:#x}", v);
}

}  // namespace

std::string describe(const rs::FaceState& s) {
    return fmt::format("StencilFunc({}, {}, {}); StencilOp({}, {}, {}); StencilMask({})",
                       rs::funcName(s.func), s.ref, hex(s.valueMask), rs::opName(s.sfail),
                       rs::opName(s.dpfail), rs::opName(s.dppass), hex(s.writeMask));
}

TileDraw plainDraw(const rs::FaceState& s) {
    TileDraw d;
    d.label = describe(s);
    d.expected = s;
    d.set = [s](const gl::Api& gl) { setBothFaces(gl, s); };
    return d;
}

namespace {

// What every draw of a case showed, summed over the rounds and written into the verdict at once.
struct LatticeTally {
    std::size_t badDraws = 0, stencilBad = 0, colorBad = 0, compared = 0;
    std::string first;        // the first draw that broke a rule, and how
    std::vector<int> choice;  // per draw with replaceChoice: the ReplaceRef it matched, else -1
    reports::Table table{"draws that broke a rule", {"draw", "state", "what differs"}, {}};

    void add(std::size_t i, const TileDraw& d, const as::TileDiff& t,
             const rs::LatticeExpectation& e) {
        compared += t.pixels;
        if (t.ok()) return;
        ++badDraws;
        stencilBad += t.stencilMismatches;
        colorBad += t.wroteWhenRejected + t.missingWrites;
        const std::string what = describeTile(t, d.expected, e);
        if (first.empty())
            first = fmt::format("draw {} ({}{}): {}", i, d.label,
                                d.clockwise ? ", wound clockwise" : "", what);
        table.rows.push_back({std::to_string(i), d.label, what});
    }

    // Each draw that had the choice reports which answer it gave. Agreement is not demanded: a
    // driver converting ref to unsigned before clamping writes 255 for -1 and for 300 alike.
    void writeChoice(Verdict& v) const {
        int madeChoice = -1;
        bool mixed = false;
        for (int c : choice) {
            if (c < 0) continue;
            if (madeChoice >= 0 && madeChoice != c) mixed = true;
            madeChoice = c;
        }
        if (madeChoice >= 0)
            v.info["choice.replace_out_of_range_ref"] =
                mixed             ? "clamped for some references, low 8 bits for others"
                : madeChoice == 0 ? "clamped to [0, 255]"
                                  : "low 8 bits of ref";
    }

    Verdict verdict(std::size_t n, const std::string& source) {
        Verdict v;
        writeChoice(v);
        v.metrics["draws"] = static_cast<double>(n);
        v.metrics["mismatched_pixels"] = static_cast<double>(stencilBad);
        v.metrics["color_mismatched_pixels"] = static_cast<double>(colorBad);
        if (!badDraws) {
            v.message = fmt::format(
                "{} draws over every starting value along sfail, dpfail and dppass: all {} "
                "stencil values and colour writes match",
                n, compared);
            return v;
        }
        v.status = Status::Fail;
        v.message = fmt::format(
            "{} of {} draws break the stencil rules ({} stencil values, {} colour writes wrong); "
            "first {}; {}",
            badDraws, n, stencilBad, colorBad, first, source);
        v.tables.push_back(std::move(table));
        return v;
    }
};

// One round: the draws [begin, end), one per tile.
struct Round {
    std::size_t begin, end;
    std::vector<rs::FaceState> states;
    std::vector<as::TileRect> rects;
    bool anyChoice = false;  // a draw of the round accepts either ReplaceRef
};
Round roundOf(const LatticeCase& c, const rs::Lattice& lattice, std::size_t begin,
              std::size_t end) {
    Round round{begin, end, {}, {}, false};
    for (std::size_t i = begin; i < end; ++i) {
        round.states.push_back(c.draws[i].expected);
        const core::Rect r = lattice.tile(static_cast<int>(i - begin));
        round.rects.push_back({r.x, r.y, r.width, r.height});
        round.anyChoice = round.anyChoice || c.draws[i].replaceChoice;
    }
    return round;
}

void renderRound(CaseContext& ctx, const Painter& p, const LatticeCase& c,
                 const rs::Lattice& lattice, const Round& round) {
    const auto& gl = ctx.gl;
    auto t = ctx.phase(Phase::Render);
    c.reset(gl);
    prepareLattice(p, lattice);
    for (std::size_t i = round.begin; i < round.end; ++i) {
        c.reset(gl);
        c.draws[i].set(gl);
        drawTile(p, lattice.tile(static_cast<int>(i - round.begin)), c.draws[i].clockwise);
    }
    c.reset(gl);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);
}

void saveFirstRound(CaseContext& ctx, const rs::Lattice& lattice, const core::Image8& stencil,
                    const core::Image8& color, const rs::LatticeExpectation& expected,
                    const as::LatticeDiff& diff) {
    ctx.savePng("actual", as::falseColor(stencil));
    ctx.savePng("expected", as::falseColor(expected.stencil));
    ctx.savePng("error", diff.errorMap);
    // Opaque, so untouched pixels (cleared to alpha 0) show black rather than transparent.
    core::Image8 opaque = color;
    for (std::size_t p = 0; p < opaque.pixelCount(); ++p) opaque.data[4 * p + 3] = 255;
    ctx.savePng("color", opaque);
    ctx.savePng("start", as::falseColor(lattice.startImage()));
}

// Draws, reads back and judges one round; a draw with the choice of ReplaceRef passes with the
// answer it matches.
void runRound(CaseContext& ctx, const Painter& p, const LatticeCase& c, const rs::Lattice& lattice,
              const Round& round, LatticeTally& tally) {
    renderRound(ctx, p, c, lattice, round);
    // Colour first: on ES 1.1 reading the stencil draws over the colour buffer.
    const core::Image8 color = ctx.readColor();
    const core::Image8 stencil = ctx.readStencil();
    rs::LatticeExpectation clamped, lowBits;
    {
        auto t = ctx.phase(Phase::Reference);
        clamped = rs::expectLattice(lattice, round.states, rs::ReplaceRef::Clamped);
        if (round.anyChoice)
            lowBits = rs::expectLattice(lattice, round.states, rs::ReplaceRef::LowBits);
    }
    as::LatticeDiff diff, diffLow;
    {
        auto t = ctx.phase(Phase::Analysis);
        diff = as::compareLattice(stencil, clamped.stencil, color, clamped.written, round.rects,
                                  kWhite, kClear);
        if (round.anyChoice)
            diffLow = as::compareLattice(stencil, lowBits.stencil, color, lowBits.written,
                                         round.rects, kWhite, kClear);
    }
    for (std::size_t i = round.begin; i < round.end; ++i) {
        const as::TileDiff* t = &diff.tiles[i - round.begin];
        if (c.draws[i].replaceChoice) {
            if (t->ok()) {
                tally.choice[i] = 0;
            } else if (diffLow.tiles[i - round.begin].ok()) {
                tally.choice[i] = 1;
                t = &diffLow.tiles[i - round.begin];
            }
        }
        tally.add(i, c.draws[i], *t, clamped);
    }
    if (round.begin == 0) saveFirstRound(ctx, lattice, stencil, color, clamped, diff);
}

}  // namespace

Verdict runLatticeCase(CaseContext& ctx, const LatticeCase& c) {
    const rs::Lattice lattice{ctx.width(), ctx.height()};
    const int perRound = lattice.tileCount();
    if (perRound == 0)
        return Verdict::skip(fmt::format("the framebuffer is smaller than one {}x{} tile",
                                         rs::kTileWidth, rs::kTileHeight));
    const Painter painter(ctx);
    if (auto failed = painter.failure(ctx)) return *failed;
    const std::size_t n = c.draws.size();
    LatticeTally tally;
    tally.choice.assign(n, -1);
    for (std::size_t begin = 0; begin < n; begin += perRound)
        runRound(ctx, painter, c, lattice,
                 roundOf(c, lattice, begin, std::min(n, begin + perRound)), tally);
    return tally.verdict(n, c.source);
}

}  // namespace glassay::cases::stencil
