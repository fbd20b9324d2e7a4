// Quality of anisotropic filtering against the ideal image (reference/aniso/ideal_image.hpp):
// the scheme is implementation-defined (EXT_texture_filter_anisotropic 3.8.5), so the case
// reports metrics and warns below a stated bar; it never fails.
//
// The planes are tilted away from the viewer by ratio k (Px = 1, Py = k base texels per pixel;
// tilt acos(1 / k)) and carry a grating across the tilt (8 texels a period, along the minor
// axis): the ideal keeps it at every tilt, trilinear filtering, choosing its level from the major
// axis, blurs it away. Two planes face the viewer: one at lambda 0 (Px = Py = 1, where
// glspec21 3.8.8 switches between magnification and minification) and one minified (Px = Py =
// 2, lambda 1), so that a face-on difference is not an artefact of the boundary.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/aniso/band_quality.hpp"
#include "cases/aniso/quality_cases.hpp"
#include "cases/aniso/quality_sharpness_metrics.hpp"
#include "cases/aniso/quality_verdict.hpp"
#include "cases/aniso/textured_bands.hpp"
#include "reference/aniso/ideal_image.hpp"

namespace glassay::cases::aniso {

namespace {

using namespace sharpness;

constexpr int kTextureSize = kSharpnessTextureSize;
constexpr int kCycles = 32;  // an 8-texel period

double tiltDeg(double ratio) {
    return std::acos(1.0 / ratio) * 180.0 / M_PI;
}

core::Image8 toImage8(const core::ImageF& f) {
    core::Image8 out(f.width, f.height, 4, 0);
    for (std::size_t i = 0; i < f.data.size(); ++i)
        out.data[i] = static_cast<std::uint8_t>(std::clamp(std::lround(f.data[i]), 0L, 255L));
    return out;
}

Levels levelsToRender(const gl::Api& gl) {
    GLfloat max = 1;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max);
    Levels levels;
    levels.judged = {1};
    for (float l : {2.0f, 4.0f, 8.0f, 16.0f})
        if (l <= max) levels.judged.push_back(l);
    for (const Fractional& f : kFractional)
        if (f.upper <= max) levels.fractional.push_back(f);
    return levels;
}

std::shared_ptr<const core::ImageF> idealOf(CaseContext& ctx, const ref::MipLevel& base,
                                            const std::vector<Band>& bands) {
    auto t = ctx.phase(Phase::Reference);
    const int w = ctx.width(), h = ctx.height();
    std::vector<ref::IdealBand> ib;
    for (const Band& b : bands) ib.push_back({b.map, b.y0, b.y1});
    // Cases scoring against the same plane share it through the worker's memo.
    const MemoKey key = MemoKey("aniso.idealImage")
                            .add(base.width)
                            .add(base.height)
                            .add(base.rgba)
                            .add(ib)
                            .add(w)
                            .add(h);
    return ctx.memo().get(
        key, [&] { return ref::idealImage(base, ib, w, h); },
        [](const core::ImageF& i) { return i.data.size() * sizeof(float); });
}

// One image per level of `all`, and what drawing it cost.
struct Renderings {
    std::vector<core::Image8> images;
    std::vector<double> renderMs;
};

Renderings renderLevels(CaseContext& ctx, const ref::MipChain& chain, const std::vector<float>& all,
                        const std::function<void()>& draw) {
    const auto& gl = ctx.gl;
    gl::Texture tex = uploadMipChain(gl, chain);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    Renderings r;
    for (float level : all) {
        {
            auto t = ctx.phase(Phase::Render);
            gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, level);
            gl.Clear(GL_COLOR_BUFFER_BIT);
            r.renderMs.push_back(renderMs(ctx, draw));
        }
        r.images.push_back(ctx.readColor());
        ctx.savePng(fmt::format("aniso_{}", level), r.images.back());
    }
    return r;
}

std::size_t indexOf(const std::vector<float>& levels, float level) {
    return static_cast<std::size_t>(std::find(levels.begin(), levels.end(), level) -
                                    levels.begin());
}

SharpnessMetrics measure(const Levels& levels, const Renderings& r, const core::ImageF& ideal,
                         const std::vector<Band>& bands) {
    SharpnessMetrics m;
    m.levels = levels;
    m.renderMs = r.renderMs;
    const std::vector<aq::RowSpan> everyBand = judgedRows(bands);
    for (const core::Image8& image : r.images) {
        std::vector<aq::BandQuality> row;
        for (const aq::RowSpan& rows : everyBand)
            row.push_back(aq::bandQuality(image, ideal, rows.y0, rows.y1));
        m.quality.push_back(row);
    }
    const auto& img = r.images;
    const std::size_t judged = levels.judged.size();
    m.vsLevelBelow.assign(judged, std::vector<double>(bands.size(), 0.0));
    m.vsLevel1 = m.vsLevelBelow;
    for (std::size_t l = 1; l < judged; ++l)
        for (std::size_t b = 0; b < bands.size(); ++b) {
            m.vsLevelBelow[l][b] = aq::rmsDifference(img[l - 1], img[l], {judgedRows(bands[b])});
            m.vsLevel1[l][b] = aq::rmsDifference(img[l], img[0], {judgedRows(bands[b])});
        }
    for (std::size_t e = 0; e < levels.fractional.size(); ++e) {
        const Fractional& f = levels.fractional[e];
        const core::Image8& image = img[judged + e];
        m.fractional.push_back(
            {f, aq::rmsDifference(image, img[indexOf(levels.judged, f.lower)], everyBand),
             aq::rmsDifference(image, img[indexOf(levels.judged, f.upper)], everyBand)});
    }
    return m;
}

// Sharpness per plane and judged level, a line per plane, each line starting with a newline.
std::string sharpnessTable(const SharpnessMetrics& m) {
    std::string table;
    for (std::size_t b = 0; b < std::size(kPlanes); ++b) {
        table += fmt::format("\n{:>7}: sharpness", planeName(kPlanes[b]));
        for (std::size_t l = 0; l < m.levels.judged.size(); ++l)
            table += fmt::format(" {}:{:.2f}", m.levels.judged[l], m.quality[l][b].sharpness);
    }
    return table;
}

// Error and sharpness against tilt for each judged level, and the cost of each level.
std::vector<reports::Plot> sharpnessPlots(const SharpnessMetrics& m) {
    reports::Plot err{"Error against the ideal versus tilt",
                      "tilt (degrees, acos(1 / ratio))",
                      "RMS error (8-bit units)",
                      {}};
    reports::Plot sharp{"Sharpness versus tilt",
                        "tilt (degrees, acos(1 / ratio))",
                        "modulation kept (1 = ideal)",
                        {}};
    reports::Plot cost{"Cost per level (one draw each: includes any compile for a new state)",
                       "TEXTURE_MAX_ANISOTROPY",
                       "render ms",
                       {}};
    reports::Series costSeries{"render time", {}};
    const std::vector<float> all = m.levels.all();
    for (std::size_t l = 0; l < all.size(); ++l) {
        costSeries.points.push_back({all[l], m.renderMs[l]});
        if (l >= m.levels.judged.size()) continue;
        reports::Series e{fmt::format("anisotropy {}", all[l]), {}}, s = e;
        for (std::size_t b = 0; b < std::size(kPlanes); ++b) {
            if (kPlanes[b].minor != 1) continue;
            e.points.push_back({tiltDeg(kPlanes[b].ratio), m.quality[l][b].rmsError});
            s.points.push_back({tiltDeg(kPlanes[b].ratio), m.quality[l][b].sharpness});
        }
        err.series.push_back(e);
        sharp.series.push_back(s);
    }
    std::sort(costSeries.points.begin(), costSeries.points.end());
    cost.series.push_back(costSeries);
    cost.times = true;
    return {err, sharp, cost};
}

Verdict sharpnessVerdict(const SharpnessMetrics& m) {
    Verdict v;
    m.writeTo(v);
    v.plots = sharpnessPlots(m);
    const std::string table = sharpnessTable(m);
    const QualityBars bars = missedBars(m);
    bars.addRulesTo(v);
    const std::vector<std::string>& missed = bars.missed();
    if (missed.empty()) {
        v.status = Status::Pass;
        v.message = fmt::format(
            "anisotropic filtering is sharper than trilinear by at least {} where the footprint "
            "ratio is 4 or more, and no level is worse than the one below it{}",
            kSharperBar, table);
    } else {
        warnQualityMissed(v, "", missed, table.substr(1));
    }
    return v;
}

}  // namespace

std::vector<Band> sharpnessBands(int width, int height) {
    std::vector<Footprint> footprints;
    for (const Plane& p : kPlanes) footprints.push_back({p.minor, p.minor * p.ratio, 0});
    return layoutBands(footprints, width, height);
}

Verdict sharpnessVsIdeal(CaseContext& ctx) {
    const std::vector<Band> bands = sharpnessBands(ctx.width(), ctx.height());
    return sharpnessVsIdeal(ctx, [&] {
        drawBands(ctx.gl, bands, ctx.width(), ctx.height(), kSharpnessTextureSize,
                  kSharpnessTextureSize);
    });
}

Verdict sharpnessVsIdeal(CaseContext& ctx, const std::function<void()>& draw) {
    const ref::MipChain chain = ref::sineMipChain(kTextureSize, kCycles);
    const std::vector<Band> bands = sharpnessBands(ctx.width(), ctx.height());
    const std::shared_ptr<const core::ImageF> ideal = idealOf(ctx, chain.levels[0], bands);
    const Levels levels = levelsToRender(ctx.gl);
    const Renderings rendered = renderLevels(ctx, chain, levels.all(), draw);
    ctx.savePng("ideal", toImage8(*ideal));
    ctx.saveExr("ideal", *ideal);
    SharpnessMetrics m;
    {
        auto t = ctx.phase(Phase::Analysis);
        m = measure(levels, rendered, *ideal, bands);
    }
    return sharpnessVerdict(m);
}

}  // namespace glassay::cases::aniso
