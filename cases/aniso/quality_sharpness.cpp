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
#include "cases/aniso/quality_verdict.hpp"
#include "cases/aniso/textured_bands.hpp"
#include "reference/aniso/ideal_image.hpp"

namespace glassay::cases::aniso {

namespace {

namespace aq = analysis::aniso;

constexpr int kTextureSize = kSharpnessTextureSize;
constexpr int kCycles = 32;  // an 8-texel period
struct Plane {
    double minor, ratio;  // Px, Py / Px
};
const Plane kPlanes[] = {{1, 1}, {2, 1}, {1, 2}, {1, 4}, {1, 8}, {1, 16}};
// Levels between two rendered ones: a fraction, and a rate that is not a power of two.
struct Fractional {
    float level, lower, upper;
};
const Fractional kFractional[] = {{1.5f, 1.0f, 2.0f}, {3.0f, 2.0f, 4.0f}};

std::string planeName(const Plane& p) {
    return p.minor == 1 ? fmt::format("k{}", p.ratio) : fmt::format("k{}_px{}", p.ratio, p.minor);
}
double tiltDeg(double ratio) {
    return std::acos(1.0 / ratio) * 180.0 / M_PI;
}

// The bars (stated, not derived: quality is not specified).
constexpr double kSharperBar = 0.15;  // aniso must keep this much more of the ideal's modulation
constexpr double kWorseBar = 2.0;     // RMS units a higher level may lose before a warning
constexpr double kFaceOnBar = 1.0;    // RMS units between levels on the isotropic plane
constexpr double kHelpsBar = 0.02;    // sharpness a higher level must add where k exceeds it
// Two levels whose images differ by less than this RMS where k exceeds the lower one rendered
// alike: the level the application asked for had no effect (half a unit: below any change a
// filter with another tap count makes, above nothing the readback can add to both alike).
constexpr double kAlikeBar = 0.5;

core::Image8 toImage8(const core::ImageF& f) {
    core::Image8 out(f.width, f.height, 4, 0);
    for (std::size_t i = 0; i < f.data.size(); ++i)
        out.data[i] = static_cast<std::uint8_t>(std::clamp(std::lround(f.data[i]), 0L, 255L));
    return out;
}

// The levels of TEXTURE_MAX_ANISOTROPY rendered, in order: the judged ones, then the fractional
// and non-power-of-two ones, reported only: the extension lets an implementation round N up to a
// rate it supports (3.8.5).
struct Levels {
    std::vector<float> judged;  // 1 and the powers of two up to the maximum
    std::vector<Fractional> fractional;
    std::vector<float> all() const {
        std::vector<float> out = judged;
        for (const Fractional& f : fractional) out.push_back(f.level);
        return out;
    }
};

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

// A fractional level against the judged levels around it.
struct FractionalChoice {
    Fractional level;
    double rmsLower = 0, rmsUpper = 0;  // over every judged row

    // Which neighbour it renders like.
    std::string description() const {
        const float lo = level.lower, hi = level.upper;
        const std::string like =
            rmsLower <= kAlikeBar && rmsUpper <= kAlikeBar
                ? fmt::format("renders as {} and {}, which render alike", lo, hi)
            : rmsUpper <= kAlikeBar && rmsUpper < rmsLower ? fmt::format("renders as {}", hi)
            : rmsLower <= kAlikeBar && rmsLower < rmsUpper
                ? fmt::format("renders as {}", lo)
                : fmt::format("renders between {} and {}", lo, hi);
        return fmt::format("{} (RMS {:.2f} from level {}, {:.2f} from level {})", like, rmsLower,
                           lo, rmsUpper, hi);
    }
};

// Everything the case measures; writeTo puts what it reports into the verdict.
struct SharpnessMetrics {
    Levels levels;
    std::vector<double> renderMs;                       // [level of levels.all()]
    std::vector<std::vector<aq::BandQuality>> quality;  // [level of levels.all()][band]
    // RMS between renderings over one band's judged rows: [judged level][band] against the
    // judged level below (row 0 unused) and against level 1.
    std::vector<std::vector<double>> vsLevelBelow, vsLevel1;
    std::vector<FractionalChoice> fractional;  // [levels.fractional]

    void writeTo(Verdict& v) const {
        const std::vector<float> all = levels.all();
        for (std::size_t l = 0; l < all.size(); ++l) {
            v.metrics[fmt::format("aniso{}_render_ms", all[l])] = renderMs[l];
            for (std::size_t b = 0; b < quality[l].size(); ++b) {
                const std::string name = planeName(kPlanes[b]);
                v.metrics[fmt::format("sharpness_{}_aniso{}", name, all[l])] =
                    quality[l][b].sharpness;
                v.metrics[fmt::format("rms_error_{}_aniso{}", name, all[l])] =
                    quality[l][b].rmsError;
            }
        }
        // Face-on the footprint is isotropic: every level should look like level 1.
        for (std::size_t l = 1; l < levels.judged.size(); ++l)
            for (std::size_t b = 0; b < vsLevel1[l].size(); ++b)
                if (kPlanes[b].ratio == 1)
                    v.metrics[fmt::format("face_on_rms_vs_level1_{}_aniso{}", planeName(kPlanes[b]),
                                          levels.judged[l])] = vsLevel1[l][b];
        for (const FractionalChoice& c : fractional) {
            const Fractional& f = c.level;
            v.metrics[fmt::format("fractional_aniso{}_rms_vs_aniso{}", f.level, f.lower)] =
                c.rmsLower;
            v.metrics[fmt::format("fractional_aniso{}_rms_vs_aniso{}", f.level, f.upper)] =
                c.rmsUpper;
            v.info[fmt::format("choice.anisotropy_{}", f.level)] = c.description();
        }
    }
};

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

// Levels that rendered alike where the footprint's ratio exceeds the lower one, whatever the
// sharpness: the application cannot trade quality for fill rate.
void missedAlike(const SharpnessMetrics& m, std::vector<std::string>& missed) {
    const std::vector<float>& levels = m.levels.judged;
    for (std::size_t l = 1; l < levels.size(); ++l) {
        std::string ratios;
        double worst = 0;
        for (std::size_t b = 0; b < m.vsLevelBelow[l].size(); ++b) {
            if (kPlanes[b].ratio <= levels[l - 1]) continue;
            const double d = m.vsLevelBelow[l][b];
            if (d >= kAlikeBar) continue;
            ratios += (ratios.empty() ? "" : ", ") + fmt::format("{}", kPlanes[b].ratio);
            worst = std::max(worst, d);
        }
        if (!ratios.empty())
            missed.push_back(fmt::format(
                "anisotropy {} and {} rendered alike (RMS {:.2f} or less, bar {}) at footprint "
                "ratio {}, though the ratio exceeds {}: the level asked for had no effect",
                levels[l - 1], levels[l], worst, kAlikeBar, ratios, levels[l - 1]));
    }
}

// The bars on one band between successive levels.
void missedBetweenLevels(const SharpnessMetrics& m, std::size_t b, const std::string& where,
                         std::vector<std::string>& missed) {
    const std::vector<float>& levels = m.levels.judged;
    const auto& q = m.quality;
    const Plane& plane = kPlanes[b];
    const double k = plane.ratio;
    for (std::size_t l = 1; l < levels.size(); ++l) {
        if (q[l][b].rmsError > q[l - 1][b].rmsError + kWorseBar)
            missed.push_back(
                fmt::format("at {} raising anisotropy {} to {} made the RMS error "
                            "{:.2f} from {:.2f} (bar + {})",
                            where, levels[l - 1], levels[l], q[l][b].rmsError, q[l - 1][b].rmsError,
                            kWorseBar));
        // A higher level must help where the ratio exceeds the lower one, the grating is still
        // resolvable at the higher level's lambda' = log2(k / level) (a period of at least 2
        // texels there) and the lower level left room (below 0.9 of the ideal).
        const bool canHelp =
            k > levels[l - 1] && 8.0 * levels[l] / k >= 2.0 && q[l - 1][b].sharpness < 0.9;
        if (canHelp && q[l][b].sharpness < q[l - 1][b].sharpness + kHelpsBar)
            missed.push_back(fmt::format(
                "at footprint ratio {} anisotropy {} and {} rendered alike (sharpness {:.2f} "
                "and {:.2f}) though the ratio exceeds {}",
                k, levels[l - 1], levels[l], q[l - 1][b].sharpness, q[l][b].sharpness,
                levels[l - 1]));
        const double rms = m.vsLevel1[l][b];
        if (k == 1 && rms > kFaceOnBar)
            missed.push_back(fmt::format(
                "face-on (Px = Py = {}, lambda {}), anisotropy {} differs from level 1 by "
                "RMS {:.2f} (bar {}): RMS {:.2f} from the ideal against level 1's {:.2f}, "
                "keeping {:.3f} of the ideal's modulation against level 1's {:.3f}",
                plane.minor, std::log2(plane.minor), levels[l], rms, kFaceOnBar, q[l][b].rmsError,
                q[0][b].rmsError, q[l][b].sharpness, q[0][b].sharpness));
    }
}

std::vector<std::string> missedBars(const SharpnessMetrics& m) {
    std::vector<std::string> missed;
    missedAlike(m, missed);
    const std::vector<float>& levels = m.levels.judged;
    const std::size_t top = levels.size() - 1;
    const auto& q = m.quality;
    for (std::size_t b = 0; b < std::size(kPlanes); ++b) {
        const double k = kPlanes[b].ratio;
        const std::string where =
            kPlanes[b].minor == 1 ? fmt::format("footprint ratio {}", k)
                                  : fmt::format("footprint ratio {} (Px {})", k, kPlanes[b].minor);
        if (k >= 4 && top > 0 && q[top][b].sharpness < q[0][b].sharpness + kSharperBar)
            missed.push_back(fmt::format(
                "at {} anisotropy {} keeps {:.2f} of the ideal's modulation, "
                "trilinear {:.2f}: not sharper by the bar {}",
                where, levels[top], q[top][b].sharpness, q[0][b].sharpness, kSharperBar));
        if (top > 0 && q[top][b].rmsError > q[0][b].rmsError + kWorseBar)
            missed.push_back(
                fmt::format("at {} anisotropy {} is further from the ideal (RMS {:.2f}) than "
                            "trilinear ({:.2f}; bar + {})",
                            where, levels[top], q[top][b].rmsError, q[0][b].rmsError, kWorseBar));
        missedBetweenLevels(m, b, where, missed);
    }
    return missed;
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
    const std::vector<std::string> missed = missedBars(m);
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
