// Which mip levels anisotropic filtering may read, and what TEXTURE_MAX_ANISOTROPY 1.0 means:
// "the anisotropic texture filtering scheme may only access mipmap levels if the minification
// filter is one that requires mipmaps ... only levels between TEXTURE_BASE_LEVEL and
// TEXTURE_MAX_LEVEL, inclusive", and at 1.0 "the GL uses an isotropic texture filtering approach"
// (EXT_texture_filter_anisotropic 3.8.5). Each level is one colour; the levels the filter may not
// read carry blue, so any weight given to one shows as blue in that pixel.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "cases/aniso/requirements.hpp"
#include "cases/aniso/textured_bands.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::aniso {

namespace {

constexpr const char* kLevelSource = "EXT_texture_filter_anisotropic 3.8.5 (levels it may access)";
constexpr int kTextureSize = 64;
constexpr int kInitialMaxLevel = 1000;  // TEXTURE_MAX_LEVEL's initial value (glspec21 table 6.16)

// Footprints in base-level texels: magnified (lambda below 0, where a shifted base shows), up to
// 16:1 tilts, and isotropic minification far past the last allowed level (where reading past
// MAX_LEVEL shows).
const std::vector<Footprint> kFootprints = {
    {0.5, 0.5, 0},  {1.0, 8.0, 0},   {16.0, 1.0, 20}, {2.0, 24.0, -30},
    {6.0, 6.0, 10}, {40.0, 40.0, 0}, {3.0, 40.0, 0},  {90.0, 90.0, 30},
};

float anisotropyToUse(const gl::Api& gl) {
    GLfloat max = 1;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max);
    return std::min(16.0f, max);
}

// Blue above what the harmless one-unit readback change can make of 0.
constexpr int kBlueTolerance = 1;

struct LevelRun {
    ref::MinFilter filter;
    int base, max;  // TEXTURE_BASE_LEVEL, TEXTURE_MAX_LEVEL
};

// What one rendering read: the pixels that carry a forbidden level's blue.
struct LevelScan {
    core::Image8 actual, forbidden;
    std::size_t count = 0, judged = 0;
    int fx = -1, fy = -1, fBlue = 0, worst = 0;
    std::set<int> pureLevels;  // forbidden levels read alone (blue 255), decoded from red
};

LevelScan renderAndScan(CaseContext& ctx, const LevelRun& run, const ref::MipChain& chain,
                        const std::vector<Band>& bands, float aniso) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const int baseSize = chain.levels[run.base].width;
    {
        auto t = ctx.phase(Phase::Render);
        gl::Texture tex = uploadMipChain(gl, chain);
        // Anisotropy first: a driver that changes its level handling once anisotropy is on sees
        // the level parameters after it.
        if (aniso > 1) gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, aniso);
        // ES 1.1 has neither parameter (es_full_spec_1.1 table 3.13): its runs are those whose
        // range is the initial 0 .. 1000.
        if (!gl.es()) {
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, run.base);
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, run.max);
        }
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                         static_cast<GLint>(glMinFilter(run.filter)));
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        drawBands(gl, bands, w, h, baseSize, baseSize);
    }
    LevelScan scan;
    scan.actual = ctx.readColor();
    scan.forbidden = core::Image8(w, h, 1, 0);
    auto t = ctx.phase(Phase::Analysis);
    for (int y = 0; y < h; ++y) {
        if (!judgedBand(bands, y)) continue;
        for (int x = 0; x < w; ++x) {
            ++scan.judged;
            const int blue = scan.actual.at(x, y, 2);
            if (blue <= kBlueTolerance) continue;
            scan.forbidden.at(x, y) = 255;
            scan.worst = std::max(scan.worst, blue);
            if (blue >= ref::kForbiddenBlue - 1)
                scan.pureLevels.insert(ref::levelOfRed(scan.actual.at(x, y, 0)));
            if (scan.count++ == 0) scan.fx = x, scan.fy = y, scan.fBlue = blue;
        }
    }
    return scan;
}

Verdict levelRange(CaseContext& ctx, const LevelRun& run) {
    const bool mip = ref::mipmaps(run.filter);
    // Without a mipmapping filter only the base level may be read (3.8.8, NEAREST and LINEAR use
    // levelbase), whatever the other levels hold.
    const int first = run.base, last = mip ? run.max : run.base;
    const ref::MipChain chain = ref::levelColouredMipChain(kTextureSize, first, last);
    const auto bands = layoutBands(kFootprints, ctx.width(), ctx.height());
    const float aniso = anisotropyToUse(ctx.gl);
    // The same draws without anisotropy first: the control that tells an anisotropic bug from
    // a general one.
    const LevelScan control = renderAndScan(ctx, run, chain, bands, 1.0f);
    const LevelScan scan = renderAndScan(ctx, run, chain, bands, aniso);
    ctx.savePng("actual", scan.actual);
    ctx.savePng("error", scan.forbidden);
    ctx.savePng("isotropic", control.actual);

    const std::string levels =
        first == last ? fmt::format("level {}", first) : fmt::format("levels {}..{}", first, last);
    const std::string controlText =
        control.count == 0
            ? "without anisotropy the same draws read only those levels"
            : fmt::format("without anisotropy too, at {} pixels (not an anisotropic bug alone)",
                          control.count);
    Verdict v;
    if (scan.count == 0) {
        v = Verdict::pass(fmt::format(
            "with TEXTURE_MAX_ANISOTROPY {} and {} (BASE_LEVEL {}, MAX_LEVEL {}) only {} were read "
            "at all {} judged pixels",
            aniso, ref::minFilterName(run.filter), run.base, run.max, levels, scan.judged));
        if (control.count != 0)
            v = Verdict::fail(fmt::format(
                "{} (BASE_LEVEL {}, MAX_LEVEL {}) without anisotropy read a level outside {} at {} "
                "of {} judged pixels (first at {},{}); glspec21 3.8.8",
                ref::minFilterName(run.filter), run.base, run.max, levels, control.count,
                control.judged, control.fx, control.fy));
    } else {
        const Band* b = judgedBand(bands, scan.fy);
        std::string pure;
        for (int l : scan.pureLevels) pure += (pure.empty() ? "" : ", ") + std::to_string(l);
        v = Verdict::fail(fmt::format(
            "with TEXTURE_MAX_ANISOTROPY {} and {} (BASE_LEVEL {}, MAX_LEVEL {}) the filter read a "
            "level outside {} at {} of {} judged pixels (first at {},{}: blue {} where those "
            "levels have 0, the weight of forbidden levels {:.0f}%; worst {:.0f}%; plane Px {} Py "
            "{}; levels read alone, by their colour: {}); {}; {}",
            aniso, ref::minFilterName(run.filter), run.base, run.max, levels, scan.count,
            scan.judged, scan.fx, scan.fy, scan.fBlue, 100.0 * scan.fBlue / 255,
            100.0 * scan.worst / 255, b->footprint.scaleX, b->footprint.scaleY,
            pure.empty() ? "none" : pure, controlText, kLevelSource));
    }
    v.metrics["forbidden_pixels"] = static_cast<double>(scan.count);
    v.metrics["forbidden_pixels_isotropic"] = static_cast<double>(control.count);
    v.metrics["max_anisotropy_used"] = aniso;
    return v;
}

// The same planes with the parameter never set and with it set to 4 and then back to 1.0
// explicitly: both are the isotropic filter of 3.8.8, so the images are identical bit for bit.
Verdict explicitOne(CaseContext& ctx, ref::MinFilter filter) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const ref::MipChain chain = ref::randomMipChain(kTextureSize, 0x0E1);
    const auto bands = layoutBands(kFootprints, w, h);
    auto render = [&](bool setExplicitly) {
        auto t = ctx.phase(Phase::Render);
        gl::Texture tex = uploadFilteredMipChain(gl, chain, filter);
        if (setExplicitly) {
            gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY,
                             std::min(4.0f, anisotropyToUse(gl)));
            gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 1.0f);
        }
        gl.Clear(GL_COLOR_BUFFER_BIT);
        drawBands(gl, bands, w, h, kTextureSize, kTextureSize);
    };
    render(false);
    const core::Image8 plain = ctx.readColor();
    render(true);
    const core::Image8 one = ctx.readColor();
    const analysis::ExactDiff diff = analysis::compareExact(one, plain);
    ctx.savePng("actual", one);
    ctx.savePng("expected", plain);
    ctx.savePng("error", diff.errorMap);
    Verdict v = diff.mismatches == 0
                    ? Verdict::pass(fmt::format(
                          "{} with TEXTURE_MAX_ANISOTROPY set to 1.0 is bit-identical to the "
                          "parameter never set ({} pixels)",
                          ref::minFilterName(filter), diff.compared))
                    : Verdict::fail(fmt::format(
                          "{} with TEXTURE_MAX_ANISOTROPY set back to 1.0 differs from the "
                          "parameter never set at {}: at 1.0 the GL must use the isotropic filter; "
                          "EXT_texture_filter_anisotropic 3.8.5",
                          ref::minFilterName(filter), analysis::describe(diff)));
    v.metrics["mismatched_pixels"] = static_cast<double>(diff.mismatches);
    return v;
}

// One check of the levels a filter reads: that only BASE_LEVEL .. MAX_LEVEL are (levelRange), or
// that anisotropy set back to 1.0 is the isotropic filter (explicitOne, base and max unused).
struct LevelsCase {
    enum class Check { ReadsOnlyAllowedLevels, ExplicitOneIsIsotropic };
    Check check;
    LevelRun run;
    // ES 1.1's form of a desktop row whose BASE_LEVEL it cannot set: the same rule at level 0.
    bool esTwin = false;

    // The filter as the ids name it.
    std::string filterName() const {
        switch (run.filter) {
            case ref::MinFilter::Nearest:
                return "nearest";
            case ref::MinFilter::Linear:
                return "linear";
            case ref::MinFilter::LinearMipmapNearest:
                return "nearest_level";
            case ref::MinFilter::LinearMipmapLinear:
                return "trilinear";
        }
        return "?";
    }
    std::string id() const {
        if (check == Check::ExplicitOneIsIsotropic)
            return "aniso.levels.explicit_one_is_isotropic_" + filterName();
        return fmt::format("aniso.levels.{}_{}", filterName(),
                           ref::mipmaps(run.filter) ? "base_to_max" : "reads_base_only");
    }
    std::string description() const {
        const char* name = ref::minFilterName(run.filter);
        if (check == Check::ExplicitOneIsIsotropic)
            return fmt::format(
                "{} with TEXTURE_MAX_ANISOTROPY set to 1.0 is bit-identical to it never set", name);
        if (ref::mipmaps(run.filter))
            return fmt::format("Anisotropic {} reads only levels BASE_LEVEL {} .. MAX_LEVEL {}",
                               name, run.base, run.max);
        return fmt::format(
            "Anisotropic {} (no mipmapping) reads only {}", name,
            run.base == 0 ? std::string("level 0") : fmt::format("BASE_LEVEL {}", run.base));
    }
    Requirements requirements() const { return kAnyAniso; }
    // On ES 1.1 the level range is always 0 .. the last level (no BASE_LEVEL / MAX_LEVEL, table
    // 3.13): the run that keeps the initial range, and the explicit 1.0, which needs no range.
    std::vector<ClientApi> apis() const {
        if (esTwin) return {ClientApi::Gles1};
        return apisOf(check == Check::ExplicitOneIsIsotropic ||
                      (run.base == 0 && run.max == kInitialMaxLevel));
    }
    Requirements requirements(ClientApi a) const {
        return a == ClientApi::Gles1 ? kEsAniso : kAnyAniso;
    }
};

using Check = LevelsCase::Check;
constexpr LevelsCase kLevels[] = {
    {Check::ReadsOnlyAllowedLevels, {ref::MinFilter::LinearMipmapLinear, 1, 3}},
    {Check::ReadsOnlyAllowedLevels, {ref::MinFilter::LinearMipmapNearest, 2, 4}},
    {Check::ReadsOnlyAllowedLevels, {ref::MinFilter::Linear, 0, kInitialMaxLevel}},
    {Check::ReadsOnlyAllowedLevels, {ref::MinFilter::Nearest, 1, kInitialMaxLevel}},
    {Check::ReadsOnlyAllowedLevels, {ref::MinFilter::Nearest, 0, kInitialMaxLevel}, true},
    {Check::ExplicitOneIsIsotropic, {ref::MinFilter::LinearMipmapLinear, 0, 0}},
    {Check::ExplicitOneIsIsotropic, {ref::MinFilter::Linear, 0, 0}},
};

Verdict checkLevels(CaseContext& ctx, const LevelsCase& c) {
    return c.check == Check::ExplicitOneIsIsotropic ? explicitOne(ctx, c.run.filter)
                                                    : levelRange(ctx, c.run);
}

}  // namespace

void addLevels(Registry& r) {
    addRows(r, kLevels, checkLevels);
}

}  // namespace glassay::cases::aniso
