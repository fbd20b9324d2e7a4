// Bilinear, trilinear and anisotropic filtering compared on a plane in motion, measuring the
// claim "bilinear sparkles, trilinear blurs, anisotropic is sharp without sparkle". A plane recedes
// in perspective to a horizon above the framebuffer (reference/aniso/receding_plane.hpp), so the
// footprint's ratio grows from 1 at the bottom to 16 at the top; the pixels are banded by that
// ratio, known from the geometry. The plane slides toward the viewer by half a texel per frame over
// four frames (a sub-pixel step wherever the texture is minified along v), and every filter is
// scored per band against the ideal at the same position: error, the grating's surviving modulation
// (sharpness), the row pattern let through where the ideal is flat (aliasing), and per-pixel
// flicker (sparkle).
//
// The anisotropic scheme is implementation-defined (EXT_texture_filter_anisotropic 3.8.5): these
// are quality bars, so the case warns and never fails.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/aniso/motion_quality.hpp"
#include "cases/aniso/quality_cases.hpp"
#include "cases/aniso/quality_verdict.hpp"
#include "cases/aniso/textured_bands.hpp"
#include "reference/aniso/receding_plane.hpp"

namespace glassay::cases::aniso {

namespace {

namespace aq = analysis::aniso;

constexpr int kTextureSize = kMotionTextureSize;
constexpr int kPeriod = 32;  // grating period in texels: 4 pixels at the top, where Px is 8
constexpr int kGratingAmplitude = 64, kRowAmplitude = 40;
constexpr double kTopRatio = 16, kTopMinor = 8;
constexpr double kSlides[aq::kMotionFrames] = {0, 0.5, 1, 1.5};  // texels along v
// Bands of footprint ratio [edge b, edge b + 1). Px = ratio / 2 and Py = ratio^2 / 2 texels on
// this plane, so from ratio 2 up a pixel spans 2 texels or more along v, and a box over any two
// rows of the pattern is exactly flat: what is left of it in the ideal is the fraction of a
// period at the pixel's ends (reported as ideal_moving_*). Aliasing is judged where that is
// under kFlatIdeal.
const double kEdges[] = {1, 2, 4, 8, 16};
constexpr int kBands = 4;

// The bars (stated, not derived: quality is not specified).
constexpr double kFlatIdeal = 1.0;     // RMS units of the row pattern left in the ideal
constexpr double kAliasBar = 2.0;      // RMS units of row pattern beyond trilinear's
constexpr double kRecoveredBar = 0.5;  // of the grating trilinear loses, the share to win back
constexpr double kWorseBar = 2.0;      // RMS units of error beyond trilinear's

// The rules the bars test, each a row "<id>@<rule>" (public: never rename one).
constexpr const char* kNoMoreAliasing = "no_more_aliasing_than_trilinear";
constexpr const char* kWinsBack = "wins_back_sharpness";
constexpr const char* kNoFurther = "no_further_from_ideal";

QualityBars declaredRules() {
    QualityBars bars;
    bars.rule(kNoMoreAliasing,
              fmt::format("where the ideal averages the row pattern flat, no level of anisotropy "
                          "lets more of it through than trilinear (+{} RMS)",
                          kAliasBar));
    bars.rule(kWinsBack,
              fmt::format("the highest level wins back {} of the grating trilinear loses",
                          kRecoveredBar));
    bars.rule(kNoFurther, fmt::format("the highest level is no further from the ideal than "
                                      "trilinear (RMS error + {})",
                                      kWorseBar));
    return bars;
}

// The noise bands of the quality metrics. Readbacks are RGBA8: a conforming rendering that rounds
// another way differs by at most one code value per pixel and frame. The error, the aliasing (the
// RMS of (frame 0 - frame 2) / 2 against the ideal's) and the sparkle (the RMS over pixels of
// each pixel's deviation over the frames) are norms of something such a change moves by at most
// 1 per pixel, so each moves by at most 1 (triangle inequality). Sharpness is the least-squares
// gain cov(static, ideal static) / var(ideal static) (analysis/aniso/motion_quality): by
// Cauchy-Schwarz a change of at most 1 per pixel moves it by at most 1 / std(ideal static) of the
// band.
constexpr double kRmsBand = 1.0;

struct FilterRun {
    std::string name;  // for metrics, images and the table
    GLenum minFilter;
    float level;  // TEXTURE_MAX_ANISOTROPY
};

void drawPlane(const gl::Api& gl, const ref::RecedingPlane& p, int w, int h, double slide) {
    setUpWindowTexturing(gl, w, h);
    WindowQuads quad;
    quad.stSize = 4;
    const double xs[4] = {0, static_cast<double>(w), static_cast<double>(w), 0};
    const double ys[4] = {0, 0, static_cast<double>(h), static_cast<double>(h)};
    for (int k = 0; k < 4; ++k) {
        // (u w, v w, w) is affine in window coordinates, so the GL's interpolation of (s, t, q)
        // and division per fragment reproduce the homography exactly.
        const glm::dvec3 hc = p.homogeneous(xs[k], ys[k], slide);
        quad.corner(static_cast<float>(xs[k]), static_cast<float>(ys[k]),
                    {static_cast<float>(hc.x / kTextureSize),
                     static_cast<float>(hc.y / kTextureSize), 0.0f, static_cast<float>(hc.z)});
    }
    drawWindowQuads(gl, quad);
    gl.Disable(GL_TEXTURE_2D);
}

core::Image8 grey(const core::ImageF& f) {
    core::Image8 out(f.width, f.height, 4, 255);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x)
            for (int c = 0; c < 3; ++c)
                out.at(x, y, c) =
                    static_cast<std::uint8_t>(std::clamp(std::lround(f.at(x, y)), 0L, 255L));
    return out;
}

// |actual - ideal| x 8, so that a few units show.
core::Image8 errorMap(const core::Image8& a, const core::ImageF& ideal) {
    core::Image8 out(a.width, a.height, 4, 255);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const double d = std::abs(a.at(x, y, 0) - ideal.at(x, y));
            const auto v = static_cast<std::uint8_t>(std::min(255.0, 8 * d));
            out.at(x, y, 0) = v, out.at(x, y, 1) = v, out.at(x, y, 2) = v;
        }
    return out;
}

std::string bandName(int b) {
    return fmt::format("{}-{}", kEdges[b], kEdges[b + 1]);
}

// The pixels by band of footprint ratio at each pixel's centre, and their pooled union: ratio 2
// and up.
struct Banding {
    core::Image<int> band, pooled;
};

Banding bandsOf(const ref::RecedingPlane& plane, int w, int h) {
    Banding out{core::Image<int>(w, h, 1, -1), core::Image<int>(w, h, 1, -1)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double r = plane.ratioAt(x + 0.5, y + 0.5);
            for (int b = 0; b < kBands; ++b)
                if (r >= kEdges[b] && (r < kEdges[b + 1] || b == kBands - 1)) out.band.at(x, y) = b;
            if (r >= 2) out.pooled.at(x, y) = 0;
        }
    return out;
}

// Per band, the standard deviation over its pixels of the ideal's static image (the mean of the
// frames): the scale of the sharpness gain's noise band.
std::vector<double> staticDeviation(const std::vector<core::ImageF>& ideals,
                                    const core::Image<int>& band) {
    std::vector<double> n(kBands, 0), s(kBands, 0), s2(kBands, 0);
    for (int y = 0; y < band.height; ++y)
        for (int x = 0; x < band.width; ++x) {
            const int b = band.at(x, y);
            if (b < 0 || b >= kBands) continue;
            double mean = 0;
            for (const core::ImageF& f : ideals) mean += f.at(x, y, 0) / ideals.size();
            n[b] += 1, s[b] += mean, s2[b] += mean * mean;
        }
    std::vector<double> out(kBands, 0);
    for (int b = 0; b < kBands; ++b)
        if (n[b] > 0)
            out[b] = std::sqrt(std::max(0.0, s2[b] / n[b] - (s[b] / n[b]) * (s[b] / n[b])));
    return out;
}

std::vector<FilterRun> filterRuns(const gl::Api& gl) {
    GLfloat max = 1;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max);
    std::vector<FilterRun> runs = {{"bilinear", GL_LINEAR, 1},
                                   {"trilinear", GL_LINEAR_MIPMAP_LINEAR, 1}};
    for (float l : {2.0f, 4.0f, 8.0f, 16.0f})
        if (l <= max) runs.push_back({fmt::format("aniso{}", l), GL_LINEAR_MIPMAP_LINEAR, l});
    return runs;
}

// One filter's frames, and the render time of the fastest: the first one also pays for whatever
// the driver compiles for a new sampler state.
struct RunFrames {
    std::vector<core::Image8> frames;
    double fastestMs = 1e300;
};

RunFrames renderRun(CaseContext& ctx, const FilterRun& run,
                    const std::function<void(double)>& draw) {
    const auto& gl = ctx.gl;
    RunFrames r;
    for (double s : kSlides) {
        {
            auto t = ctx.phase(Phase::Render);
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                             static_cast<GLint>(run.minFilter));
            gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, run.level);
            gl.Clear(GL_COLOR_BUFFER_BIT);
            const double ms = renderMs(ctx, [&] { draw(s); });
            r.fastestMs = std::min(r.fastestMs, ms);
        }
        r.frames.push_back(ctx.readColor());
    }
    return r;
}

// Everything the case measures, per filter run; writeTo puts the metrics into the verdict.
struct MotionMetrics {
    std::vector<FilterRun> runs;
    std::vector<double> renderMs;                       // [run]: the fastest frame
    std::vector<std::vector<aq::MotionQuality>> bands;  // [run][band]
    std::vector<aq::MotionQuality> pooled;              // [run]: ratio 2 and up
    std::vector<double> idealStaticDeviation;           // [band]: std of the ideal's static image

    void writeTo(Verdict& v) const {
        using reports::Better;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            v.metrics[runs[r].name + "_render_ms"] = renderMs[r];
            // Bilinear and trilinear are the case's own; the anisotropic runs are their rules'.
            const bool aniso = r >= 2;
            const std::string alias = aniso ? kNoMoreAliasing : "";
            const std::string sharp = aniso ? kWinsBack : "", error = aniso ? kNoFurther : "";
            for (int b = 0; b < kBands; ++b) {
                const auto& m = bands[r][b];
                const std::string k = fmt::format("{}_ratio{}", runs[r].name, bandName(b));
                const double sd = idealStaticDeviation[b];
                v.addQuality("rms_error_" + k, m.rmsError, Better::Lower, kRmsBand, error);
                v.addQuality("sharpness_" + k, m.sharpness, Better::Higher, sd > 0 ? 1.0 / sd : 1.0,
                             sharp);
                v.addQuality("aliasing_" + k, m.aliasing, Better::Lower, kRmsBand, alias);
                v.addQuality("sparkle_" + k, m.sparkle, Better::Lower, kRmsBand, alias);
            }
        }
        for (int b = 0; b < kBands; ++b)
            v.metrics[fmt::format("ideal_moving_ratio{}", bandName(b))] = bands[0][b].idealMoving;
    }
};

// One row per filter over the pixels of ratio 2 and up, and sparkle / aliasing per band. The cost
// is a plot (motionPlots): tables hold only what the same driver reproduces exactly.
std::vector<reports::Table> motionTables(const MotionMetrics& m) {
    reports::Table table{"The talk's comparison (pixels of footprint ratio 2 to 16)",
                         {"filter", "RMS error vs ideal", "sharpness (1 = ideal)", "aliasing (RMS)",
                          "sparkle (RMS)"},
                         {}};
    for (std::size_t r = 0; r < m.runs.size(); ++r)
        table.rows.push_back({m.runs[r].name, fmt::format("{:.2f}", m.pooled[r].rmsError),
                              fmt::format("{:.3f}", m.pooled[r].sharpness),
                              fmt::format("{:.2f}", m.pooled[r].aliasing),
                              fmt::format("{:.2f}", m.pooled[r].sparkle)});
    reports::Table bandTable{
        "Sparkle / aliasing per band of footprint ratio (RMS 8-bit units)", {"filter"}, {}};
    for (int b = 0; b < kBands; ++b) bandTable.columns.push_back("ratio " + bandName(b));
    for (std::size_t r = 0; r < m.runs.size(); ++r) {
        std::vector<std::string> row = {m.runs[r].name};
        for (int b = 0; b < kBands; ++b)
            row.push_back(
                fmt::format("{:.2f} / {:.2f}", m.bands[r][b].sparkle, m.bands[r][b].aliasing));
        bandTable.rows.push_back(row);
    }
    std::vector<std::string> idealRow = {"(ideal's own row pattern)"};
    for (int b = 0; b < kBands; ++b)
        idealRow.push_back(fmt::format("{:.2f}", m.bands[0][b].idealMoving));
    bandTable.rows.push_back(idealRow);
    return {table, bandTable};
}

// Each quality per band for every filter, then the cost of each level.
std::vector<reports::Plot> motionPlots(const MotionMetrics& m) {
    std::vector<reports::Plot> plots;
    const auto perBand = [&](const char* title, const char* y, double aq::MotionQuality::*field) {
        reports::Plot p{title, "footprint ratio (band's geometric middle)", y, {}};
        for (std::size_t r = 0; r < m.runs.size(); ++r) {
            reports::Series s{m.runs[r].name, {}};
            for (int b = 0; b < kBands; ++b)
                s.points.push_back({std::sqrt(kEdges[b] * kEdges[b + 1]), m.bands[r][b].*field});
            p.series.push_back(s);
        }
        plots.push_back(p);
    };
    perBand("Sparkle per filter", "sparkle (RMS 8-bit units)", &aq::MotionQuality::sparkle);
    perBand("Aliasing per filter", "row pattern let through (RMS)", &aq::MotionQuality::aliasing);
    perBand("Error against the ideal per filter", "RMS error", &aq::MotionQuality::rmsError);
    perBand("Sharpness per filter", "grating kept (1 = ideal)", &aq::MotionQuality::sharpness);
    reports::Plot cost{"Cost per level (fastest of the frames)",
                       "TEXTURE_MAX_ANISOTROPY",
                       "render ms per frame",
                       {}};
    reports::Series tri{"LINEAR_MIPMAP_LINEAR", {}},
        bi{"LINEAR (bilinear)", {{1.0, m.renderMs[0]}}};
    for (std::size_t r = 1; r < m.runs.size(); ++r)
        tri.points.push_back({m.runs[r].level, m.renderMs[r]});
    cost.series = {tri, bi};
    cost.times = true;
    plots.push_back(cost);
    return plots;
}

// The bars, where the ideal is flat for the row pattern (ratio 2 and up).
QualityBars missedBars(const MotionMetrics& m) {
    QualityBars bars = declaredRules();
    const auto& q = m.bands;
    const auto& runs = m.runs;
    const std::size_t top = runs.size() - 1;
    for (int b = 1; b < kBands; ++b) {
        const auto &bi0 = q[0][b], &tr = q[1][b];
        for (std::size_t r = 2; r < runs.size(); ++r)
            if (bi0.idealMoving < kFlatIdeal && q[r][b].aliasing > tr.aliasing + kAliasBar)
                bars.miss(
                    kNoMoreAliasing,
                    fmt::format("at footprint ratio {} anisotropy {} lets through RMS {:.2f} of a "
                                "row pattern "
                                "the ideal averages flat (ideal {:.2f}; trilinear {:.2f}, bilinear "
                                "{:.2f}; bar "
                                "trilinear + {}): sparkle {:.2f} against trilinear's {:.2f}",
                                bandName(b), runs[r].level, q[r][b].aliasing, bi0.idealMoving,
                                tr.aliasing, bi0.aliasing, kAliasBar, q[r][b].sparkle, tr.sparkle));
        const double needed = tr.sharpness + kRecoveredBar * (1 - tr.sharpness);
        if (top >= 2 && q[top][b].sharpness < needed)
            bars.miss(
                kWinsBack,
                fmt::format(
                    "at footprint ratio {} anisotropy {} keeps {:.3f} of the ideal's grating, "
                    "trilinear {:.3f}: wins back less than {} of what trilinear loses (bar {:.3f})",
                    bandName(b), runs[top].level, q[top][b].sharpness, tr.sharpness, kRecoveredBar,
                    needed));
        if (top >= 2 && q[top][b].rmsError > tr.rmsError + kWorseBar)
            bars.miss(kNoFurther, fmt::format("at footprint ratio {} anisotropy {} is further from "
                                              "the ideal (RMS {:.2f}) than "
                                              "trilinear ({:.2f}; bar + {})",
                                              bandName(b), runs[top].level, q[top][b].rmsError,
                                              tr.rmsError, kWorseBar));
    }
    return bars;
}

Verdict motionVerdict(const MotionMetrics& m) {
    Verdict v;
    m.writeTo(v);
    v.tables = motionTables(m);
    v.plots = motionPlots(m);
    std::string summary;
    for (std::size_t r = 0; r < m.runs.size(); ++r)
        summary += fmt::format(
            "\n{}: error {:.2f}, sharpness {:.3f}, aliasing {:.2f}, sparkle "
            "{:.2f}",
            m.runs[r].name, m.pooled[r].rmsError, m.pooled[r].sharpness, m.pooled[r].aliasing,
            m.pooled[r].sparkle);
    const QualityBars bars = missedBars(m);
    bars.addRulesTo(v);
    const std::vector<std::string>& missed = bars.missed();
    if (missed.empty()) {
        v.status = Status::Pass;
        v.message = fmt::format(
            "on the receding plane (footprint ratio 2 to 16) anisotropic filtering lets through "
            "no more of the flat row pattern than trilinear (+{}) and wins back at least {} of "
            "the grating trilinear loses:{}",
            kAliasBar, kRecoveredBar, summary);
    } else {
        warnQualityMissed(v, " on the receding plane", missed, "ratio 2 to 16:" + summary);
    }
    return v;
}

}  // namespace

ref::RecedingPlane motionPlane(int width, int height) {
    return ref::RecedingPlane::forFramebuffer(width, height, kTopRatio, kTopMinor);
}

Verdict filterComparison(CaseContext& ctx) {
    const auto plane = motionPlane(ctx.width(), ctx.height());
    return filterComparison(
        ctx, [&](double slide) { drawPlane(ctx.gl, plane, ctx.width(), ctx.height(), slide); });
}

Verdict filterComparison(CaseContext& ctx, const std::function<void(double)>& draw) {
    const int w = ctx.width(), h = ctx.height();
    const auto tex = ref::gratingAndRows(kTextureSize, kPeriod, kGratingAmplitude, kRowAmplitude);
    const auto plane = motionPlane(w, h);
    const Banding banding = bandsOf(plane, w, h);
    std::vector<core::ImageF> ideals;
    {
        auto t = ctx.phase(Phase::Reference);
        ideals = ref::idealsOfPlane(tex, plane, w, h, {std::begin(kSlides), std::end(kSlides)});
    }
    MotionMetrics m;
    m.runs = filterRuns(ctx.gl);
    m.idealStaticDeviation = staticDeviation(ideals, banding.band);
    gl::Texture glTex = uploadMipChain(ctx.gl, ref::mipChainOf(tex));
    ctx.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (std::size_t r = 0; r < m.runs.size(); ++r) {
        const FilterRun& run = m.runs[r];
        const RunFrames rendered = renderRun(ctx, run, draw);
        m.renderMs.push_back(rendered.fastestMs);
        {
            auto t = ctx.phase(Phase::Analysis);
            // The bands and their pooled union in one pass over the frames.
            const auto scored = aq::motionQuality(rendered.frames, ideals,
                                                  {{&banding.band, kBands}, {&banding.pooled, 1}});
            m.bands.push_back(scored[0]);
            m.pooled.push_back(scored[1][0]);
        }
        if (run.name == "bilinear" || run.name == "trilinear" || r + 1 == m.runs.size()) {
            ctx.savePng(run.name, rendered.frames[0]);
            ctx.savePng("error_" + run.name, errorMap(rendered.frames[0], ideals[0]));
        }
    }
    ctx.savePng("ideal", grey(ideals[0]));
    return motionVerdict(m);
}

}  // namespace glassay::cases::aniso
