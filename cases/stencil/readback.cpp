// stencil.readback.*: the stencil buffer read through the colour buffer (CaseContext::
// readStencilThroughColor: one pass per bit, StencilFunc(EQUAL, bit, bit), glspec21 and
// es_full_spec_1.1 4.1.5), which is how every stencil case reads on OpenGL ES 1.1, since ES 1.1
// cannot read stencil (es_full_spec_1.1 4.3.1). On desktop GL the same patterns are compared
// pixel for pixel with ReadPixels(STENCIL_INDEX) (glspec21 4.3.2), which proves the method on the
// driver; on both APIs they are compared with the values the writes must leave.
#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "analysis/stencil/stencil_compare.hpp"
#include "cases/stencil/citations.hpp"
#include "cases/stencil/lattice_draw.hpp"
#include "cases/stencil/requirements.hpp"
#include "harness/registry.hpp"
#include "reference/stencil/lattice.hpp"
#include "reference/stencil_write.hpp"

namespace glassay::cases::stencil {

namespace {

namespace rs = reference::stencil;

// Every value 0..255, each in 2 x 2 pixels of every 16 x 16 block: the lattice's start values,
// written one bit plane at a time.
void allValues(const Painter& p, int w, int h) {
    writeStartValues(p, rs::Lattice{w, h});
}
core::Image8 allValuesExpected(int w, int h) {
    return rs::Lattice{w, h}.startImage();
}

// Scissored clears under write masks, overlapping; one of a single pixel.
struct MaskedClear {
    core::Rect scissor;
    std::uint8_t value, mask;
};
std::vector<MaskedClear> clearsFor(int w, int h) {
    return {{{0, 0, w / 2, h}, 0xA5, 0xFF},
            {{w / 4, h / 4, w / 2, h / 3}, 0x3C, 0x0F},
            {{w / 8, h / 2, w / 3, h / 3}, 0xFF, 0xF0},
            {{3 * w / 5, h / 8, w / 4, 3 * h / 4}, 0x00, 0x81},
            {{7, 5, 1, 1}, 0x80, 0xFF}};
}
void scissoredClears(const Painter& p, int w, int h) {
    const gl::Api& gl = p.gl;
    gl.Enable(GL_SCISSOR_TEST);
    for (const MaskedClear& c : clearsFor(w, h)) {
        gl.Scissor(c.scissor.x, c.scissor.y, c.scissor.width, c.scissor.height);
        gl.StencilMask(c.mask);
        gl.ClearStencil(c.value);
        gl.Clear(GL_STENCIL_BUFFER_BIT);
    }
    gl.Disable(GL_SCISSOR_TEST);
    gl.StencilMask(0xFF);
    gl.ClearStencil(0);
}
core::Image8 scissoredClearsExpected(int w, int h) {
    core::Image8 e(w, h, 1, 0);
    for (const MaskedClear& c : clearsFor(w, h))
        reference::clearStencil(e, c.scissor, c.value, c.mask);
    return e;
}
// Which clear set the pixel last, over what: the value, mask and old value a driver developer
// needs to tell a mask bug from a scissor bug.
std::string scissoredClearAt(int w, int h, int x, int y, int got) {
    core::Image8 pixel(1, 1, 1, 0);
    std::string last;
    for (const MaskedClear& c : clearsFor(w, h)) {
        const core::Rect& r = c.scissor;
        if (x < r.x || y < r.y || x >= r.x + r.width || y >= r.y + r.height) continue;
        const int before = pixel.at(0, 0);
        reference::clearStencil(pixel, {0, 0, 1, 1}, c.value, c.mask);
        last = fmt::format(
            "; there 0x{:02X} cleared with 0x{:02X} under StencilMask 0x{:02X} "
            "must give 0x{:02X}, read 0x{:02X}",
            before, c.value, c.mask, pixel.at(0, 0), got);
    }
    return last;
}

// Over every value 0..255, eight vertical bands drawn with INVERT or REPLACE under a different
// write mask each.
struct MaskedDraw {
    GLenum op;  // INVERT or REPLACE
    std::uint8_t ref, mask;
};
constexpr MaskedDraw kBands[] = {
    {GL_INVERT, 0, 0x01},     {GL_INVERT, 0, 0x80},     {GL_REPLACE, 0xA5, 0xFF},
    {GL_REPLACE, 0x5A, 0x3C}, {GL_INVERT, 0, 0xFF},     {GL_REPLACE, 0xFF, 0x81},
    {GL_INVERT, 0, 0x00},     {GL_REPLACE, 0x00, 0xF0},
};
core::Rect band(int i, int w, int h) {
    const int n = static_cast<int>(std::size(kBands));
    return {i * w / n, 0, (i + 1) * w / n - i * w / n, h};
}
void maskedWrites(const Painter& p, int w, int h) {
    const gl::Api& gl = p.gl;
    writeStartValues(p, rs::Lattice{w, h});
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.Enable(GL_STENCIL_TEST);
    for (int i = 0; i < static_cast<int>(std::size(kBands)); ++i) {
        const MaskedDraw& d = kBands[i];
        gl.StencilFunc(GL_ALWAYS, d.ref, 0xFF);
        gl.StencilOp(d.op, d.op, d.op);
        gl.StencilMask(d.mask);
        drawWindowRect(p, w, h, band(i, w, h));
    }
    gl.StencilMask(0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    gl.StencilFunc(GL_ALWAYS, 0, 0xFF);
    gl.Disable(GL_STENCIL_TEST);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}
core::Image8 maskedWritesExpected(int w, int h) {
    core::Image8 e = allValuesExpected(w, h);
    for (int i = 0; i < static_cast<int>(std::size(kBands)); ++i) {
        const MaskedDraw& d = kBands[i];
        const core::Rect r = band(i, w, h);
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x) {
                const std::uint8_t old = e.at(x, y);
                const auto value = static_cast<std::uint8_t>(d.op == GL_INVERT ? ~old : d.ref);
                e.at(x, y) = reference::maskedStencilWrite(old, value, d.mask);
            }
    }
    return e;
}

struct ReadbackCase {
    const char* name;
    const char* text;
    void (*fill)(const Painter&, int w, int h);
    core::Image8 (*expected)(int w, int h);
    const char* source;        // the rules the pattern's values rest on, desktop GL
    const char* esSource;      // and OpenGL ES 1.1
    const char* shaderSource;  // and ES 3 and the core profile, sections in braces
    // What the pattern wrote at a wrong pixel, appended to the message (none: nothing to add).
    std::string (*explain)(int w, int h, int x, int y, int got) = nullptr;

    std::string id() const { return std::string("stencil.readback.") + name; }
    std::string description() const { return text; }
    Requirements requirements() const { return none(); }
    // On ES 3 and the core profile too: NV_read_stencil decides on ES 3 whether the ReadPixels
    // half runs, not whether the case does.
    std::vector<ClientApi> apis() const { return apisOf(true, true); }
    Requirements requirements(ClientApi api) const { return needsOn(api, none, none, shaderCore); }
};

constexpr ReadbackCase kReadbackCases[] = {
    {"all_values", "Every stencil value 0..255, written a bit plane at a time, reads back exactly",
     allValues, allValuesExpected, "glspec21 4.1.5 (REPLACE), 4.2.2 (StencilMask)",
     "es_full_spec_1.1 4.1.5 (REPLACE), 4.2.2 (StencilMask)",
     "{stencil} (REPLACE), {masks} (StencilMask)"},
    {"scissored_clears", "Overlapping scissored stencil clears under write masks read back exactly",
     scissoredClears, scissoredClearsExpected,
     "glspec21 4.2.2 (StencilMask), 4.2.3 (Clear honours scissor and mask)",
     "es_full_spec_1.1 4.2.2 (StencilMask), 4.2.3 (Clear honours scissor and mask)",
     "{masks} (StencilMask), {clear} (Clear honours scissor and mask)", scissoredClearAt},
    {"masked_writes",
     "INVERT and REPLACE under eight write masks over every value read back exactly", maskedWrites,
     maskedWritesExpected,
     "glspec21 4.1.5 (INVERT, REPLACE), 4.2.2 (only the bits set in StencilMask are written)",
     "es_full_spec_1.1 4.1.5 (INVERT, REPLACE), 4.2.2 (only the bits set in StencilMask are "
     "written)",
     "{stencil} (INVERT, REPLACE), {masks} (only the bits set in StencilMask are written)"},
};

constexpr const char* kMethod =
    "the colour-pass readback: StencilFunc(EQUAL, 2^i, 2^i) passes where bit i is set, "
    "glspec21 4.1.5";
constexpr const char* kMethodEs =
    "the colour-pass readback: StencilFunc(EQUAL, 2^i, 2^i) passes where bit i is set, "
    "es_full_spec_1.1 4.1.5; ES 1.1 reads RGBA only, 4.3.1";

// The first comparison that breaks, as the verdict's message.
struct Check {
    const char* what;
    analysis::ExactDiff diff;
    bool againstWritten = true;  // false: two readbacks compared with each other
};

// The result of the checks: the first that breaks, as the verdict's message, or a pass.
Verdict judgeChecks(const std::vector<Check>& checks, const ReadbackCase& c, int w, int h,
                    const std::string& failSuffix, const std::string& passMessage) {
    std::size_t mismatches = 0;
    const Check* first = nullptr;
    for (const Check& k : checks) {
        mismatches += k.diff.mismatches;
        if (k.diff.mismatches && !first) first = &k;
    }
    const std::string explained =
        first && first->againstWritten && c.explain
            ? c.explain(w, h, first->diff.firstX, first->diff.firstY, first->diff.firstActual)
            : "";
    Verdict v =
        first ? Verdict::fail(fmt::format("{} at {}{}; {}", first->what,
                                          analysis::describe(first->diff), explained, failSuffix))
              : Verdict::pass(passMessage);
    v.metrics["mismatched_pixels"] = static_cast<double>(mismatches);
    return v;
}

// What a failing readback message cites: the row's rule and the readback method, in the
// sections of the API the case ran on.
std::string citation(const CaseContext& ctx, const ReadbackCase& c) {
    if (shaderOnly(ctx.api()))
        return citedForShaders(ctx.api(), std::string(c.shaderSource) + "; " +
                                              "the GLSL colour-pass readback: StencilFunc(EQUAL, "
                                              "2^i, 2^i) passes where bit i is set, {stencil}; "
                                              "ReadPixels(STENCIL_INDEX), {read}");
    return fmt::format("{}; {}", ctx.es() ? c.esSource : c.source, ctx.es() ? kMethodEs : kMethod);
}

// The colour passes against the values written and against a second read: ReadPixels
// (STENCIL_INDEX) where the context has it (desktop; core: glspec46.core 18.2; ES 3 only with
// NV_read_stencil, es_spec_3.2 16.1), else the colour passes again (ES 1.1, es_full_spec_1.1
// 4.3.1), which must find the stencil as the first passes left it.
Verdict runReadback(CaseContext& ctx, const ReadbackCase& c) {
    const int w = ctx.width(), h = ctx.height();
    const Painter painter(ctx);
    if (auto failed = painter.failure(ctx)) return *failed;
    {
        auto t = ctx.phase(Phase::Render);
        c.fill(painter, w, h);
    }
    core::Image8 expected;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = c.expected(w, h);
    }
    const bool pixels = ctx.readsStencilPixels();
    const core::Image8 through = ctx.readStencilThroughColor();
    const core::Image8 again = ctx.readStencil();
    std::vector<Check> checks;
    {
        auto t = ctx.phase(Phase::Analysis);
        if (pixels)
            checks.push_back({"ReadPixels(STENCIL_INDEX) differs from the values written",
                              analysis::compareExact(again, expected)});
        checks.push_back(
            {"the stencil read through the colour buffer differs from the values "
             "written",
             analysis::compareExact(through, expected)});
        checks.push_back({pixels ? "the colour-pass readback differs from "
                                   "ReadPixels(STENCIL_INDEX)"
                                 : "a second colour-pass readback differs from the first (the "
                                   "readback changed the stencil)",
                          analysis::compareExact(through, again), false});
    }
    ctx.savePng("expected", analysis::stencil::falseColor(expected));
    ctx.savePng("through_color", analysis::stencil::falseColor(through));
    ctx.savePng(pixels ? "read_pixels" : "through_color_again",
                analysis::stencil::falseColor(again));
    const bool esWithoutReadPixels = ctx.api() == ClientApi::Gles3 && !pixels;
    Verdict v = judgeChecks(
        checks, c, w, h, citation(ctx, c),
        fmt::format("{}: the colour-pass readback matches {} at all {} pixels{}", c.name,
                    pixels ? "ReadPixels(STENCIL_INDEX) and the values written"
                           : "the values written and itself read again",
                    expected.pixelCount(),
                    esWithoutReadPixels
                        ? "; the ReadPixels(STENCIL_INDEX) half is skipped: the context has no "
                          "GL_NV_read_stencil, without which ES 3 reads no stencil "
                          "(es_spec_3.2 16.1)"
                        : ""));
    if (shaderOnly(ctx.api()))
        v.info["readback.read_pixels"] = pixels
                                             ? "ReadPixels(STENCIL_INDEX) compared pixel for pixel"
                                             : "skipped: no NV_read_stencil";
    return v;
}

}  // namespace

void addReadback(Registry& r) {
    addRows(r, kReadbackCases, runReadback);
}

}  // namespace glassay::cases::stencil
