#pragma once
// What aniso.quality.sharpness_vs_ideal measures and the bars it holds it to, split from the case
// (quality_sharpness.cpp) so that the bars and their rules sit apart from the rendering
// (quality_sharpness_bars.cpp).
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/aniso/band_quality.hpp"
#include "cases/aniso/quality_verdict.hpp"
#include "harness/case.hpp"

namespace glassay::cases::aniso::sharpness {

namespace aq = analysis::aniso;

struct Plane {
    double minor, ratio;  // Px, Py / Px
};
inline const Plane kPlanes[] = {{1, 1}, {2, 1}, {1, 2}, {1, 4}, {1, 8}, {1, 16}};
// Levels between two rendered ones: a fraction, and a rate that is not a power of two.
struct Fractional {
    float level, lower, upper;
};
inline const Fractional kFractional[] = {{1.5f, 1.0f, 2.0f}, {3.0f, 2.0f, 4.0f}};

std::string planeName(const Plane& p);

// The bars (stated, not derived: quality is not specified).
// Aniso must keep this much more of the ideal's modulation than trilinear.
inline constexpr double kSharperBar = 0.15;
inline constexpr double kWorseBar = 2.0;   // RMS units a higher level may lose before a warning
inline constexpr double kFaceOnBar = 1.0;  // RMS units between levels on the isotropic plane
inline constexpr double kHelpsBar = 0.02;  // sharpness a higher level must add where k exceeds it
// Two levels whose images differ by less than this RMS where k exceeds the lower one rendered
// alike: the level the application asked for had no effect (half a unit: below any change a
// filter with another tap count makes, above nothing the readback can add to both alike).
inline constexpr double kAlikeBar = 0.5;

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

// A fractional level against the judged levels around it.
struct FractionalChoice {
    Fractional level;
    double rmsLower = 0, rmsUpper = 0;  // over every judged row

    // Which neighbour it renders like.
    std::string description() const;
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

    // The rule a judged level's sharpness and error on plane `b` measure: level 1 (trilinear)
    // is the case's own; face-on planes are face_on_matches_level1's; on tilted planes the
    // highest level is held against trilinear, the others against their neighbours.
    struct MetricRules {
        std::string sharpness, error;
    };
    MetricRules rulesOf(std::size_t l, std::size_t b) const;
    void writeTo(Verdict& v) const;
};

// The bars the metrics miss, by rule (all declared, missed or not).
QualityBars missedBars(const SharpnessMetrics& m);

}  // namespace glassay::cases::aniso::sharpness
