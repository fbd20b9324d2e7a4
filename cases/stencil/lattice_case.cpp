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

Verdict runLatticeCase(CaseContext& ctx, const LatticeCase& c) {
    const auto& gl = ctx.gl;
    const rs::Lattice lattice{ctx.width(), ctx.height()};
    const int perRound = lattice.tileCount();
    if (perRound == 0)
        return Verdict::skip(fmt::format("the framebuffer is smaller than one {}x{} tile",
                                         rs::kTileWidth, rs::kTileHeight));
    const std::size_t n = c.draws.size();
    std::size_t badDraws = 0, stencilBad = 0, colorBad = 0, compared = 0;
    std::string first;
    std::vector<int> choice(n, -1);  // per draw with replaceChoice: the ReplaceRef it matched
    reports::Table table{"draws that broke a rule", {"draw", "state", "what differs"}, {}};
    for (std::size_t begin = 0; begin < n; begin += perRound) {
        const std::size_t end = std::min(n, begin + perRound);
        std::vector<rs::FaceState> states;
        std::vector<as::TileRect> rects;
        for (std::size_t i = begin; i < end; ++i) {
            states.push_back(c.draws[i].expected);
            const core::Rect r = lattice.tile(static_cast<int>(i - begin));
            rects.push_back({r.x, r.y, r.width, r.height});
        }
        {
            auto t = ctx.phase(Phase::Render);
            c.reset(gl);
            prepareLattice(gl, lattice);
            for (std::size_t i = begin; i < end; ++i) {
                c.reset(gl);
                c.draws[i].set(gl);
                drawTile(gl, lattice.tile(static_cast<int>(i - begin)), c.draws[i].clockwise);
            }
            c.reset(gl);
            gl.Disable(GL_STENCIL_TEST);
            gl.Disable(GL_DEPTH_TEST);
            gl.DepthMask(GL_TRUE);
        }
        const core::Image8 stencil = ctx.readStencil();
        const core::Image8 color = ctx.readColor();
        rs::LatticeExpectation clamped, lowBits;
        const bool anyChoice = std::any_of(c.draws.begin() + begin, c.draws.begin() + end,
                                           [](const TileDraw& d) { return d.replaceChoice; });
        {
            auto t = ctx.phase(Phase::Reference);
            clamped = rs::expectLattice(lattice, states, rs::ReplaceRef::Clamped);
            if (anyChoice) lowBits = rs::expectLattice(lattice, states, rs::ReplaceRef::LowBits);
        }
        as::LatticeDiff diff, diffLow;
        {
            auto t = ctx.phase(Phase::Analysis);
            diff = as::compareLattice(stencil, clamped.stencil, color, clamped.written, rects,
                                      kWhite, kClear);
            if (anyChoice)
                diffLow = as::compareLattice(stencil, lowBits.stencil, color, lowBits.written,
                                             rects, kWhite, kClear);
        }
        for (std::size_t i = begin; i < end; ++i) {
            const as::TileDiff* t = &diff.tiles[i - begin];
            const rs::LatticeExpectation* e = &clamped;
            if (c.draws[i].replaceChoice) {
                if (t->ok()) {
                    choice[i] = 0;
                } else if (diffLow.tiles[i - begin].ok()) {
                    choice[i] = 1;
                    t = &diffLow.tiles[i - begin];
                }
            }
            compared += t->pixels;
            if (t->ok()) continue;
            ++badDraws;
            stencilBad += t->stencilMismatches;
            colorBad += t->wroteWhenRejected + t->missingWrites;
            const std::string what = describeTile(*t, c.draws[i].expected, *e);
            if (first.empty())
                first = fmt::format("draw {} ({}{}): {}", i, c.draws[i].label,
                                    c.draws[i].clockwise ? ", wound clockwise" : "", what);
            table.rows.push_back({std::to_string(i), c.draws[i].label, what});
        }
        if (begin == 0) {
            ctx.savePng("actual", as::falseColor(stencil));
            ctx.savePng("expected", as::falseColor(clamped.stencil));
            ctx.savePng("error", diff.errorMap);
            // Opaque, so untouched pixels (cleared to alpha 0) show black rather than transparent.
            core::Image8 opaque = color;
            for (std::size_t p = 0; p < opaque.pixelCount(); ++p) opaque.data[4 * p + 3] = 255;
            ctx.savePng("color", opaque);
            ctx.savePng("start", as::falseColor(lattice.startImage()));
        }
    }
    Verdict v;
    // Each draw that had the choice reports which answer it gave. Agreement is not demanded: a
    // driver converting ref to unsigned before clamping writes 255 for -1 and for 300 alike.
    int madeChoice = -1;
    bool mixed = false;
    for (std::size_t i = 0; i < n; ++i) {
        if (choice[i] < 0) continue;
        if (madeChoice >= 0 && madeChoice != choice[i]) mixed = true;
        madeChoice = choice[i];
    }
    if (madeChoice >= 0)
        v.info["choice.replace_out_of_range_ref"] =
            mixed             ? "clamped for some references, low 8 bits for others"
            : madeChoice == 0 ? "clamped to [0, 255]"
                              : "low 8 bits of ref";
    v.metrics["draws"] = static_cast<double>(n);
    v.metrics["mismatched_pixels"] = static_cast<double>(stencilBad);
    v.metrics["color_mismatched_pixels"] = static_cast<double>(colorBad);
    if (badDraws) {
        v.status = Status::Fail;
        v.message = fmt::format(
            "{} of {} draws break the stencil rules ({} stencil values, {} "
            "colour writes wrong); first {}; {}",
            badDraws, n, stencilBad, colorBad, first, c.source);
        v.tables.push_back(std::move(table));
    } else {
        v.message = fmt::format(
            "{} draws over every starting value along sfail, dpfail and dppass: all {} stencil "
            "values and colour writes match",
            n, compared);
    }
    return v;
}

}  // namespace glassay::cases::stencil
