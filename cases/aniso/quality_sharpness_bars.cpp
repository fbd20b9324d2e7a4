// The bars of aniso.quality.sharpness_vs_ideal, grouped into the rules they test, and the
// metrics it reports with the rule and noise band of each.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cases/aniso/quality_sharpness_metrics.hpp"

namespace glassay::cases::aniso::sharpness {

namespace {

// The rules the bars test, each a row "<id>@<rule>" (public: never rename one).
constexpr const char* kTakesEffect = "level_takes_effect";
constexpr const char* kSharper = "sharper_than_trilinear";
constexpr const char* kNoFurther = "no_further_from_ideal";
constexpr const char* kNotWorse = "error_not_worse_than_level_below";
constexpr const char* kHelps = "level_helps";
constexpr const char* kFaceOn = "face_on_matches_level1";

QualityBars declaredRules() {
    QualityBars bars;
    bars.rule(kTakesEffect, fmt::format("each level renders unlike the one below (RMS {} or more) "
                                        "where the footprint's ratio exceeds the lower one",
                                        kAlikeBar));
    bars.rule(kSharper, fmt::format("at footprint ratio 4 and more the highest level keeps {} more "
                                    "of the ideal's modulation than trilinear",
                                    kSharperBar));
    bars.rule(kNoFurther, fmt::format("the highest level is no further from the ideal than "
                                      "trilinear (RMS error + {})",
                                      kWorseBar));
    bars.rule(kNotWorse, fmt::format("raising the level adds at most {} to the RMS error against "
                                     "the ideal",
                                     kWorseBar));
    bars.rule(kHelps, fmt::format("a higher level adds {} sharpness where the ratio exceeds the "
                                  "lower one and the grating is still resolvable",
                                  kHelpsBar));
    bars.rule(kFaceOn, fmt::format("face-on (an isotropic footprint) every level renders like "
                                   "level 1 (RMS {})",
                                   kFaceOnBar));
    return bars;
}

// The noise bands of the quality metrics. Readbacks are RGBA8: a conforming rendering that rounds
// another way differs by at most one code value per pixel, which moves an RMS of the image
// against a fixed ideal by at most 1 (triangle inequality), and an RMS between two such
// renderings by at most 2. Sharpness is std(actual) / std(ideal) (analysis/aniso/band_quality):
// std is a norm of the centred pixels, so one code value per pixel moves std(actual) by at most
// 1 and sharpness by at most 1 / std(ideal) of that band.
constexpr double kRmsBand = 1.0, kRmsBetweenBand = 2.0;
double sharpnessBand(const aq::BandQuality& q) {
    return q.idealModulation > 0 ? 1.0 / q.idealModulation : 1.0;
}

}  // namespace

std::string planeName(const Plane& p) {
    return p.minor == 1 ? fmt::format("k{}", p.ratio) : fmt::format("k{}_px{}", p.ratio, p.minor);
}

std::string FractionalChoice::description() const {
    const float lo = level.lower, hi = level.upper;
    const std::string like = rmsLower <= kAlikeBar && rmsUpper <= kAlikeBar
                                 ? fmt::format("renders as {} and {}, which render alike", lo, hi)
                             : rmsUpper <= kAlikeBar && rmsUpper < rmsLower
                                 ? fmt::format("renders as {}", hi)
                             : rmsLower <= kAlikeBar && rmsLower < rmsUpper
                                 ? fmt::format("renders as {}", lo)
                                 : fmt::format("renders between {} and {}", lo, hi);
    return fmt::format("{} (RMS {:.2f} from level {}, {:.2f} from level {})", like, rmsLower, lo,
                       rmsUpper, hi);
}

SharpnessMetrics::MetricRules SharpnessMetrics::rulesOf(std::size_t l, std::size_t b) const {
    if (l == 0) return {};
    if (kPlanes[b].ratio == 1) return {kFaceOn, kFaceOn};
    if (l + 1 == levels.judged.size()) return {kSharper, kNoFurther};
    return {kHelps, kNotWorse};
}

void SharpnessMetrics::writeTo(Verdict& v) const {
    using reports::Better;
    const std::vector<float> all = levels.all();
    for (std::size_t l = 0; l < all.size(); ++l) {
        v.metrics[fmt::format("aniso{}_render_ms", all[l])] = renderMs[l];
        for (std::size_t b = 0; b < quality[l].size(); ++b) {
            const std::string name = planeName(kPlanes[b]);
            const std::string sharp = fmt::format("sharpness_{}_aniso{}", name, all[l]);
            const std::string error = fmt::format("rms_error_{}_aniso{}", name, all[l]);
            const aq::BandQuality& q = quality[l][b];
            // Fractional levels are reported only: an implementation may round them up.
            if (l >= levels.judged.size()) {
                v.metrics[sharp] = q.sharpness;
                v.metrics[error] = q.rmsError;
                continue;
            }
            const MetricRules r = rulesOf(l, b);
            v.addQuality(sharp, q.sharpness, Better::Higher, sharpnessBand(q), r.sharpness);
            v.addQuality(error, q.rmsError, Better::Lower, kRmsBand, r.error);
        }
    }
    // Face-on the footprint is isotropic: every level should look like level 1.
    for (std::size_t l = 1; l < levels.judged.size(); ++l)
        for (std::size_t b = 0; b < vsLevel1[l].size(); ++b)
            if (kPlanes[b].ratio == 1)
                v.addQuality(fmt::format("face_on_rms_vs_level1_{}_aniso{}", planeName(kPlanes[b]),
                                         levels.judged[l]),
                             vsLevel1[l][b], Better::Lower, kRmsBetweenBand, kFaceOn);
    for (const FractionalChoice& c : fractional) {
        const Fractional& f = c.level;
        v.metrics[fmt::format("fractional_aniso{}_rms_vs_aniso{}", f.level, f.lower)] = c.rmsLower;
        v.metrics[fmt::format("fractional_aniso{}_rms_vs_aniso{}", f.level, f.upper)] = c.rmsUpper;
        v.info[fmt::format("choice.anisotropy_{}", f.level)] = c.description();
    }
}

namespace {

// Levels that rendered alike where the footprint's ratio exceeds the lower one, whatever the
// sharpness: the application cannot trade quality for fill rate.
void missedAlike(const SharpnessMetrics& m, QualityBars& bars) {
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
            bars.miss(
                kTakesEffect,
                fmt::format(
                    "anisotropy {} and {} rendered alike (RMS {:.2f} or less, bar {}) at footprint "
                    "ratio {}, though the ratio exceeds {}: the level asked for had no effect",
                    levels[l - 1], levels[l], worst, kAlikeBar, ratios, levels[l - 1]));
    }
}

// The bars on one band between successive levels.
void missedBetweenLevels(const SharpnessMetrics& m, std::size_t b, const std::string& where,
                         QualityBars& bars) {
    const std::vector<float>& levels = m.levels.judged;
    const auto& q = m.quality;
    const Plane& plane = kPlanes[b];
    const double k = plane.ratio;
    for (std::size_t l = 1; l < levels.size(); ++l) {
        if (q[l][b].rmsError > q[l - 1][b].rmsError + kWorseBar)
            bars.miss(kNotWorse, fmt::format("at {} raising anisotropy {} to {} made the RMS error "
                                             "{:.2f} from {:.2f} (bar + {})",
                                             where, levels[l - 1], levels[l], q[l][b].rmsError,
                                             q[l - 1][b].rmsError, kWorseBar));
        // A higher level must help where the ratio exceeds the lower one, the grating is still
        // resolvable at the higher level's lambda' = log2(k / level) (a period of at least 2
        // texels there) and the lower level left room (below 0.9 of the ideal).
        const bool canHelp =
            k > levels[l - 1] && 8.0 * levels[l] / k >= 2.0 && q[l - 1][b].sharpness < 0.9;
        if (canHelp && q[l][b].sharpness < q[l - 1][b].sharpness + kHelpsBar)
            bars.miss(
                kHelps,
                fmt::format(
                    "at footprint ratio {} anisotropy {} and {} rendered alike (sharpness {:.2f} "
                    "and {:.2f}) though the ratio exceeds {}",
                    k, levels[l - 1], levels[l], q[l - 1][b].sharpness, q[l][b].sharpness,
                    levels[l - 1]));
        const double rms = m.vsLevel1[l][b];
        if (k == 1 && rms > kFaceOnBar)
            bars.miss(
                kFaceOn,
                fmt::format(
                    "face-on (Px = Py = {}, lambda {}), anisotropy {} differs from level 1 by "
                    "RMS {:.2f} (bar {}): RMS {:.2f} from the ideal against level 1's {:.2f}, "
                    "keeping {:.3f} of the ideal's modulation against level 1's {:.3f}",
                    plane.minor, std::log2(plane.minor), levels[l], rms, kFaceOnBar,
                    q[l][b].rmsError, q[0][b].rmsError, q[l][b].sharpness, q[0][b].sharpness));
    }
}

}  // namespace

QualityBars missedBars(const SharpnessMetrics& m) {
    QualityBars bars = declaredRules();
    missedAlike(m, bars);
    const std::vector<float>& levels = m.levels.judged;
    const std::size_t top = levels.size() - 1;
    const auto& q = m.quality;
    for (std::size_t b = 0; b < std::size(kPlanes); ++b) {
        const double k = kPlanes[b].ratio;
        const std::string where =
            kPlanes[b].minor == 1 ? fmt::format("footprint ratio {}", k)
                                  : fmt::format("footprint ratio {} (Px {})", k, kPlanes[b].minor);
        if (k >= 4 && top > 0 && q[top][b].sharpness < q[0][b].sharpness + kSharperBar)
            bars.miss(kSharper,
                      fmt::format("at {} anisotropy {} keeps {:.2f} of the ideal's modulation, "
                                  "trilinear {:.2f}: not sharper by the bar {}",
                                  where, levels[top], q[top][b].sharpness, q[0][b].sharpness,
                                  kSharperBar));
        if (top > 0 && q[top][b].rmsError > q[0][b].rmsError + kWorseBar)
            bars.miss(
                kNoFurther,
                fmt::format("at {} anisotropy {} is further from the ideal (RMS {:.2f}) than "
                            "trilinear ({:.2f}; bar + {})",
                            where, levels[top], q[top][b].rmsError, q[0][b].rmsError, kWorseBar));
        missedBetweenLevels(m, b, where, bars);
    }
    return bars;
}

}  // namespace glassay::cases::aniso::sharpness
