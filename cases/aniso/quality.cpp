// Quality of anisotropic filtering against the ideal image (reference/aniso/ideal_image.hpp):
// the scheme is implementation-defined (EXT_texture_filter_anisotropic 3.8.5), so these cases
// report metrics and warn below a stated bar; they never fail.
//
// The planes are tilted away from the viewer by ratio k (Px = 1, Py = k base texels per pixel;
// tilt acos(1 / k)) and carry a grating across the tilt (8 texels a period, along the minor
// axis): the ideal keeps it at every tilt, trilinear filtering, choosing its level from the major
// axis, blurs it away. Two planes face the viewer: one at lambda 0 (Px = Py = 1, where
// glspec21 3.8.8 switches between magnification and minification) and one minified (Px = Py =
// 2, lambda 1), so that a face-on difference is not an artefact of the boundary.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/aniso/band_quality.hpp"
#include "cases/aniso/groups.hpp"
#include "cases/aniso/quality_verdict.hpp"
#include "cases/aniso/requirements.hpp"
#include "cases/aniso/textured_bands.hpp"
#include "reference/aniso/ideal_image.hpp"

namespace glassay::cases {

namespace {

using namespace aniso;

constexpr int kTextureSize = 256;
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

// RMS of channel 0 between two renderings over the judged rows of every band.
double rmsOver(const core::Image8& a, const core::Image8& b,
               const std::vector<Band>& bands) {
    double se = 0, n = 0;
    for (const Band& band : bands)
        for (int y = band.y0 + 2; y < band.y1 - 2; ++y)
            for (int x = 0; x < a.width; ++x) {
                const double d = a.at(x, y, 0) - b.at(x, y, 0);
                se += d * d, n += 1;
            }
    return n ? std::sqrt(se / n) : 0;
}

core::Image8 toImage8(const core::ImageF& f) {
    core::Image8 out(f.width, f.height, 4, 0);
    for (std::size_t i = 0; i < f.data.size(); ++i)
        out.data[i] = static_cast<std::uint8_t>(std::clamp(std::lround(f.data[i]), 0L, 255L));
    return out;
}

Verdict sharpness(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const ref::MipChain chain = ref::sineMipChain(kTextureSize, kCycles);
    std::vector<Footprint> fps;
    for (const Plane& p : kPlanes) fps.push_back({p.minor, p.minor * p.ratio, 0});
    const auto bands = layoutBands(fps, w, h);
    std::shared_ptr<const core::ImageF> ideal;
    {
        auto t = ctx.phase(Phase::Reference);
        std::vector<ref::IdealBand> ib;
        for (const Band& b : bands) ib.push_back({b.map, b.y0, b.y1});
        // Cases scoring against the same plane share it through the worker's memo.
        const ref::MipLevel& base = chain.levels[0];
        const MemoKey key = MemoKey("aniso.idealImage")
                                .add(base.width)
                                .add(base.height)
                                .add(base.rgba)
                                .add(ib)
                                .add(w)
                                .add(h);
        ideal = ctx.memo().get(
            key, [&] { return ref::idealImage(base, ib, w, h); },
            [](const core::ImageF& i) { return i.data.size() * sizeof(float); });
    }
    GLfloat max = 1;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max);
    std::vector<float> levels = {1};
    for (float l : {2.0f, 4.0f, 8.0f, 16.0f})
        if (l <= max) levels.push_back(l);
    // Fractional and non-power-of-two levels, rendered after the others and reported only: the
    // extension lets an implementation round N up to a rate it supports (3.8.5).
    std::vector<Fractional> extra;
    for (const Fractional& f : kFractional)
        if (f.upper <= max) extra.push_back(f);
    std::vector<float> all = levels;
    for (const Fractional& f : extra) all.push_back(f.level);

    gl::Texture tex = uploadMipChain(gl, chain);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    std::vector<core::Image8> images;
    std::vector<std::vector<analysis::aniso::BandQuality>> q;  // [level][band]
    Verdict v;
    for (float level : all) {
        {
            auto t = ctx.phase(Phase::Render);
            gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, level);
            gl.Clear(GL_COLOR_BUFFER_BIT);
            const auto start = std::chrono::steady_clock::now();
            drawBands(gl, bands, w, h, kTextureSize, kTextureSize);
            gl.Finish();
            v.metrics[fmt::format("aniso{}_render_ms", level)] =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
        }
        images.push_back(ctx.readColor());
        std::vector<analysis::aniso::BandQuality> row;
        {
            auto t = ctx.phase(Phase::Analysis);
            for (std::size_t b = 0; b < bands.size(); ++b)
                row.push_back(analysis::aniso::bandQuality(images.back(), *ideal, bands[b].y0 + 2,
                                                           bands[b].y1 - 2));
        }
        for (std::size_t b = 0; b < bands.size(); ++b) {
            const std::string name = planeName(kPlanes[b]);
            v.metrics[fmt::format("sharpness_{}_aniso{}", name, level)] = row[b].sharpness;
            v.metrics[fmt::format("rms_error_{}_aniso{}", name, level)] = row[b].rmsError;
        }
        q.push_back(row);
        ctx.savePng(fmt::format("aniso_{}", level), images.back());
    }
    ctx.savePng("ideal", toImage8(*ideal));
    ctx.saveExr("ideal", *ideal);

    std::vector<std::string> warnings;
    const std::size_t top = levels.size() - 1;
    // Levels that rendered alike where the footprint's ratio exceeds the lower one, whatever
    // the sharpness: the application cannot trade quality for fill rate.
    for (std::size_t l = 1; l < levels.size(); ++l) {
        std::string ratios;
        double worst = 0;
        for (std::size_t b = 0; b < bands.size(); ++b) {
            if (kPlanes[b].ratio <= levels[l - 1]) continue;
            const std::vector<Band> one = {bands[b]};
            const double d = rmsOver(images[l - 1], images[l], one);
            if (d >= kAlikeBar) continue;
            ratios += (ratios.empty() ? "" : ", ") + fmt::format("{}", kPlanes[b].ratio);
            worst = std::max(worst, d);
        }
        if (!ratios.empty())
            warnings.push_back(fmt::format(
                "anisotropy {} and {} rendered alike (RMS {:.2f} or less, bar {}) at footprint "
                "ratio {}, though the ratio exceeds {}: the level asked for had no effect",
                levels[l - 1], levels[l], worst, kAlikeBar, ratios, levels[l - 1]));
    }
    for (std::size_t b = 0; b < bands.size(); ++b) {
        const double k = kPlanes[b].ratio;
        const std::string where =
            kPlanes[b].minor == 1 ? fmt::format("footprint ratio {}", k)
                                  : fmt::format("footprint ratio {} (Px {})", k, kPlanes[b].minor);
        if (k >= 4 && top > 0 && q[top][b].sharpness < q[0][b].sharpness + kSharperBar)
            warnings.push_back(fmt::format(
                "at {} anisotropy {} keeps {:.2f} of the ideal's modulation, "
                "trilinear {:.2f}: not sharper by the bar {}",
                where, levels[top], q[top][b].sharpness, q[0][b].sharpness, kSharperBar));
        if (top > 0 && q[top][b].rmsError > q[0][b].rmsError + kWorseBar)
            warnings.push_back(
                fmt::format("at {} anisotropy {} is further from the ideal (RMS {:.2f}) than "
                            "trilinear ({:.2f}; bar + {})",
                            where, levels[top], q[top][b].rmsError, q[0][b].rmsError, kWorseBar));
        for (std::size_t l = 1; l < levels.size(); ++l) {
            if (q[l][b].rmsError > q[l - 1][b].rmsError + kWorseBar)
                warnings.push_back(
                    fmt::format("at {} raising anisotropy {} to {} made the RMS error "
                                "{:.2f} from {:.2f} (bar + {})",
                                where, levels[l - 1], levels[l], q[l][b].rmsError,
                                q[l - 1][b].rmsError, kWorseBar));
            // A higher level must help where the ratio exceeds the lower one, the grating is
            // still resolvable at the higher level's lambda' = log2(k / level) (a period of at
            // least 2 texels there) and the lower level left room (below 0.9 of the ideal).
            const bool canHelp =
                k > levels[l - 1] && 8.0 * levels[l] / k >= 2.0 && q[l - 1][b].sharpness < 0.9;
            if (canHelp && q[l][b].sharpness < q[l - 1][b].sharpness + kHelpsBar)
                warnings.push_back(fmt::format(
                    "at footprint ratio {} anisotropy {} and {} rendered alike (sharpness {:.2f} "
                    "and {:.2f}) though the ratio exceeds {}",
                    k, levels[l - 1], levels[l], q[l - 1][b].sharpness, q[l][b].sharpness,
                    levels[l - 1]));
            if (k == 1) {
                // Face-on: the footprint is isotropic, every level should look like level 1.
                double se = 0, n = 0;
                for (int y = bands[b].y0 + 2; y < bands[b].y1 - 2; ++y)
                    for (int x = 0; x < w; ++x) {
                        const double d = images[l].at(x, y, 0) - images[0].at(x, y, 0);
                        se += d * d, n += 1;
                    }
                const double rms = n ? std::sqrt(se / n) : 0;
                v.metrics[fmt::format("face_on_rms_vs_level1_{}_aniso{}", planeName(kPlanes[b]),
                                      levels[l])] = rms;
                if (rms > kFaceOnBar)
                    warnings.push_back(fmt::format(
                        "face-on (Px = Py = {}, lambda {}), anisotropy {} differs from level 1 by "
                        "RMS {:.2f} (bar {}): RMS {:.2f} from the ideal against level 1's {:.2f}, "
                        "keeping {:.3f} of the ideal's modulation against level 1's {:.3f}",
                        kPlanes[b].minor, std::log2(kPlanes[b].minor), levels[l], rms, kFaceOnBar,
                        q[l][b].rmsError, q[0][b].rmsError, q[l][b].sharpness, q[0][b].sharpness));
            }
        }
    }
    std::string table;
    for (std::size_t b = 0; b < bands.size(); ++b) {
        table += fmt::format("\n{:>7}: sharpness", planeName(kPlanes[b]));
        for (std::size_t l = 0; l < levels.size(); ++l)
            table += fmt::format(" {}:{:.2f}", levels[l], q[l][b].sharpness);
    }
    // Fractional levels: which neighbour each renders like, over every judged row.
    for (std::size_t e = 0; e < extra.size(); ++e) {
        const float f = extra[e].level;
        const auto lo = std::find(levels.begin(), levels.end(), extra[e].lower);
        const auto hi = std::find(levels.begin(), levels.end(), extra[e].upper);
        const auto& img = images[levels.size() + e];
        const double dLo = rmsOver(img, images[lo - levels.begin()], bands);
        const double dHi = rmsOver(img, images[hi - levels.begin()], bands);
        v.metrics[fmt::format("fractional_aniso{}_rms_vs_aniso{}", f, *lo)] = dLo;
        v.metrics[fmt::format("fractional_aniso{}_rms_vs_aniso{}", f, *hi)] = dHi;
        const std::string like =
            dLo <= kAlikeBar && dHi <= kAlikeBar
                ? fmt::format("renders as {} and {}, which render alike", *lo, *hi)
            : dHi <= kAlikeBar && dHi < dLo ? fmt::format("renders as {}", *hi)
            : dLo <= kAlikeBar && dLo < dHi ? fmt::format("renders as {}", *lo)
                                            : fmt::format("renders between {} and {}", *lo, *hi);
        v.info[fmt::format("choice.anisotropy_{}", f)] = fmt::format(
            "{} (RMS {:.2f} from level {}, {:.2f} from level {})", like, dLo, *lo, dHi, *hi);
    }
    // Figures: error and sharpness against tilt for each level, and the cost of each level.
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
    for (std::size_t l = 0; l < all.size(); ++l) {
        costSeries.points.push_back({all[l], v.metrics[fmt::format("aniso{}_render_ms", all[l])]});
        if (l >= levels.size()) continue;
        reports::Series e{fmt::format("anisotropy {}", levels[l]), {}}, s = e;
        for (std::size_t b = 0; b < bands.size(); ++b) {
            if (kPlanes[b].minor != 1) continue;
            e.points.push_back({tiltDeg(kPlanes[b].ratio), q[l][b].rmsError});
            s.points.push_back({tiltDeg(kPlanes[b].ratio), q[l][b].sharpness});
        }
        err.series.push_back(e);
        sharp.series.push_back(s);
    }
    std::sort(costSeries.points.begin(), costSeries.points.end());
    cost.series.push_back(costSeries);
    cost.times = true;
    v.plots = {err, sharp, cost};
    if (warnings.empty()) {
        v.status = Status::Pass;
        v.message = fmt::format(
            "anisotropic filtering is sharper than trilinear by at least {} where the footprint "
            "ratio is 4 or more, and no level is worse than the one below it{}",
            kSharperBar, table);
    } else {
        aniso::warnQualityMissed(v, "", warnings, table.substr(1));
    }
    return v;
}

}  // namespace

void addAnisoQuality(Registry& r) {
    r.add({"aniso.quality.sharpness_vs_ideal",
           "Anisotropic filtering against the ideal at footprint ratios 1..16 and levels 1..16: "
           "error, sharpness, the level's effect (warns, never fails)",
           kAnyAniso},
          sharpness);
}

}  // namespace glassay::cases
