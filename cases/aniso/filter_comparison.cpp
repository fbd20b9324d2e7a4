// The talk's comparison, measured: "bilinear sparkles, trilinear blurs, anisotropic is sharp
// without sparkle". A plane recedes in perspective to a horizon above the framebuffer
// (reference/aniso/receding_plane.hpp), so the footprint's ratio grows from 1 at the bottom to
// 16 at the top; the pixels are banded by that ratio, known from the geometry. The plane slides
// toward the viewer by half a texel per frame over four frames (a sub-pixel step wherever the
// texture is minified along v), and every filter is scored per band against the ideal at the
// same position: error, the grating's surviving modulation (sharpness), the row pattern let
// through where the ideal is flat (aliasing), and per-pixel flicker (sparkle).
//
// The anisotropic scheme is implementation-defined (EXT_texture_filter_anisotropic 3.8.5): these
// are quality bars, so the case warns and never fails.
#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "analysis/aniso/motion_quality.hpp"
#include "cases/aniso/groups.hpp"
#include "cases/aniso/quality_verdict.hpp"
#include "cases/aniso/requirements.hpp"
#include "cases/aniso/textured_bands.hpp"
#include "reference/aniso/receding_plane.hpp"

namespace glassay::cases {

namespace {

using namespace aniso;
namespace aq = analysis::aniso;

constexpr int kTextureSize = 256;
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

struct FilterRun {
    std::string name;  // for metrics, images and the table
    GLenum minFilter;
    float level;  // TEXTURE_MAX_ANISOTROPY
};

void drawPlane(const gl::Api& gl, const ref::RecedingPlane& p, int w, int h, double slide) {
    aniso::setUpWindowTexturing(gl, w, h);
    gl.Begin(GL_QUADS);
    const double xs[4] = {0, static_cast<double>(w), static_cast<double>(w), 0};
    const double ys[4] = {0, 0, static_cast<double>(h), static_cast<double>(h)};
    for (int k = 0; k < 4; ++k) {
        // (u w, v w, w) is affine in window coordinates, so the GL's interpolation of (s, t, q)
        // and division per fragment reproduce the homography exactly.
        const glm::dvec3 hc = p.homogeneous(xs[k], ys[k], slide);
        gl.TexCoord4f(static_cast<float>(hc.x / kTextureSize),
                      static_cast<float>(hc.y / kTextureSize), 0.0f, static_cast<float>(hc.z));
        gl.Vertex2f(static_cast<float>(xs[k]), static_cast<float>(ys[k]));
    }
    gl.End();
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

Verdict filterComparison(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const auto tex = ref::gratingAndRows(kTextureSize, kPeriod, kGratingAmplitude, kRowAmplitude);
    const auto plane = ref::RecedingPlane::forFramebuffer(w, h, kTopRatio, kTopMinor);

    // Bands by the footprint ratio at each pixel's centre; the pooled mask: ratio 2 and up.
    core::Image<int> band(w, h, 1, -1), pooled(w, h, 1, -1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double r = plane.ratioAt(x + 0.5, y + 0.5);
            for (int b = 0; b < kBands; ++b)
                if (r >= kEdges[b] && (r < kEdges[b + 1] || b == kBands - 1)) band.at(x, y) = b;
            if (r >= 2) pooled.at(x, y) = 0;
        }

    std::vector<core::ImageF> ideals;
    {
        auto t = ctx.phase(Phase::Reference);
        ideals = ref::idealsOfPlane(tex, plane, w, h, {std::begin(kSlides), std::end(kSlides)});
    }

    GLfloat max = 1;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max);
    std::vector<FilterRun> runs = {{"bilinear", GL_LINEAR, 1},
                                   {"trilinear", GL_LINEAR_MIPMAP_LINEAR, 1}};
    for (float l : {2.0f, 4.0f, 8.0f, 16.0f})
        if (l <= max) runs.push_back({fmt::format("aniso{}", l), GL_LINEAR_MIPMAP_LINEAR, l});

    gl::Texture glTex = uploadMipChain(gl, ref::mipChainOf(tex));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    Verdict v;
    std::vector<std::vector<aq::MotionQuality>> q;  // [run][band]
    std::vector<aq::MotionQuality> all;             // [run], ratio 2 and up
    std::vector<double> ms;
    for (const FilterRun& run : runs) {
        std::vector<core::Image8> frames;
        // The fastest of the frames: the first one also pays for whatever the driver compiles
        // for a new sampler state.
        double fastest = 1e300;
        for (double s : kSlides) {
            {
                auto t = ctx.phase(Phase::Render);
                gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                                 static_cast<GLint>(run.minFilter));
                gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, run.level);
                gl.Clear(GL_COLOR_BUFFER_BIT);
                const auto start = std::chrono::steady_clock::now();
                drawPlane(gl, plane, w, h, s);
                gl.Finish();
                fastest = std::min(fastest, std::chrono::duration<double, std::milli>(
                                                std::chrono::steady_clock::now() - start)
                                                .count());
            }
            frames.push_back(ctx.readColor());
        }
        ms.push_back(fastest);
        v.metrics[run.name + "_render_ms"] = ms.back();
        {
            auto t = ctx.phase(Phase::Analysis);
            // The bands and their pooled union in one pass over the frames.
            const auto scored = aq::motionQuality(frames, ideals, {{&band, kBands}, {&pooled, 1}});
            q.push_back(scored[0]);
            all.push_back(scored[1][0]);
        }
        for (int b = 0; b < kBands; ++b) {
            const auto& m = q.back()[b];
            const std::string k = fmt::format("{}_ratio{}", run.name, bandName(b));
            v.metrics["rms_error_" + k] = m.rmsError;
            v.metrics["sharpness_" + k] = m.sharpness;
            v.metrics["aliasing_" + k] = m.aliasing;
            v.metrics["sparkle_" + k] = m.sparkle;
        }
        if (run.name == "bilinear" || run.name == "trilinear" || &run == &runs.back()) {
            ctx.savePng(run.name, frames[0]);
            ctx.savePng("error_" + run.name, errorMap(frames[0], ideals[0]));
        }
    }
    ctx.savePng("ideal", grey(ideals[0]));
    for (int b = 0; b < kBands; ++b)
        v.metrics[fmt::format("ideal_moving_ratio{}", bandName(b))] = q[0][b].idealMoving;

    // The talk's comparison: one row per filter over the pixels of ratio 2 and up. Its cost column
    // is the plot below: tables hold only what the same driver reproduces exactly.
    reports::Table table{"The talk's comparison (pixels of footprint ratio 2 to 16)",
                         {"filter", "RMS error vs ideal", "sharpness (1 = ideal)", "aliasing (RMS)",
                          "sparkle (RMS)"},
                         {}};
    for (std::size_t r = 0; r < runs.size(); ++r)
        table.rows.push_back({runs[r].name, fmt::format("{:.2f}", all[r].rmsError),
                              fmt::format("{:.3f}", all[r].sharpness),
                              fmt::format("{:.2f}", all[r].aliasing),
                              fmt::format("{:.2f}", all[r].sparkle)});
    v.tables.push_back(table);
    reports::Table bandTable{
        "Sparkle / aliasing per band of footprint ratio (RMS 8-bit units)", {"filter"}, {}};
    for (int b = 0; b < kBands; ++b) bandTable.columns.push_back("ratio " + bandName(b));
    for (std::size_t r = 0; r < runs.size(); ++r) {
        std::vector<std::string> row = {runs[r].name};
        for (int b = 0; b < kBands; ++b)
            row.push_back(fmt::format("{:.2f} / {:.2f}", q[r][b].sparkle, q[r][b].aliasing));
        bandTable.rows.push_back(row);
    }
    std::vector<std::string> idealRow = {"(ideal's own row pattern)"};
    for (int b = 0; b < kBands; ++b) idealRow.push_back(fmt::format("{:.2f}", q[0][b].idealMoving));
    bandTable.rows.push_back(idealRow);
    v.tables.push_back(bandTable);
    const auto perBand = [&](const char* title, const char* y, double aq::MotionQuality::*field) {
        reports::Plot p{title, "footprint ratio (band's geometric middle)", y, {}};
        for (std::size_t r = 0; r < runs.size(); ++r) {
            reports::Series s{runs[r].name, {}};
            for (int b = 0; b < kBands; ++b)
                s.points.push_back({std::sqrt(kEdges[b] * kEdges[b + 1]), q[r][b].*field});
            p.series.push_back(s);
        }
        v.plots.push_back(p);
    };
    perBand("Sparkle per filter", "sparkle (RMS 8-bit units)", &aq::MotionQuality::sparkle);
    perBand("Aliasing per filter", "row pattern let through (RMS)", &aq::MotionQuality::aliasing);
    perBand("Error against the ideal per filter", "RMS error", &aq::MotionQuality::rmsError);
    perBand("Sharpness per filter", "grating kept (1 = ideal)", &aq::MotionQuality::sharpness);
    reports::Plot cost{"Cost per level (fastest of the frames)",
                       "TEXTURE_MAX_ANISOTROPY",
                       "render ms per frame",
                       {}};
    reports::Series tri{"LINEAR_MIPMAP_LINEAR", {}}, bi{"LINEAR (bilinear)", {{1.0, ms[0]}}};
    for (std::size_t r = 1; r < runs.size(); ++r) tri.points.push_back({runs[r].level, ms[r]});
    cost.series = {tri, bi};
    cost.times = true;
    v.plots.push_back(cost);

    // The bars, where the ideal is flat for the row pattern (ratio 2 and up).
    std::vector<std::string> warnings;
    const std::size_t top = runs.size() - 1;
    for (int b = 1; b < kBands; ++b) {
        const auto &bi0 = q[0][b], &tr = q[1][b];
        for (std::size_t r = 2; r < runs.size(); ++r)
            if (bi0.idealMoving < kFlatIdeal && q[r][b].aliasing > tr.aliasing + kAliasBar)
                warnings.push_back(fmt::format(
                    "at footprint ratio {} anisotropy {} lets through RMS {:.2f} of a row pattern "
                    "the ideal averages flat (ideal {:.2f}; trilinear {:.2f}, bilinear {:.2f}; bar "
                    "trilinear + {}): sparkle {:.2f} against trilinear's {:.2f}",
                    bandName(b), runs[r].level, q[r][b].aliasing, bi0.idealMoving, tr.aliasing,
                    bi0.aliasing, kAliasBar, q[r][b].sparkle, tr.sparkle));
        const double needed = tr.sharpness + kRecoveredBar * (1 - tr.sharpness);
        if (top >= 2 && q[top][b].sharpness < needed)
            warnings.push_back(fmt::format(
                "at footprint ratio {} anisotropy {} keeps {:.3f} of the ideal's grating, "
                "trilinear {:.3f}: wins back less than {} of what trilinear loses (bar {:.3f})",
                bandName(b), runs[top].level, q[top][b].sharpness, tr.sharpness, kRecoveredBar,
                needed));
        if (top >= 2 && q[top][b].rmsError > tr.rmsError + kWorseBar)
            warnings.push_back(fmt::format(
                "at footprint ratio {} anisotropy {} is further from the ideal (RMS {:.2f}) than "
                "trilinear ({:.2f}; bar + {})",
                bandName(b), runs[top].level, q[top][b].rmsError, tr.rmsError, kWorseBar));
    }
    std::string summary;
    for (std::size_t r = 0; r < runs.size(); ++r)
        summary += fmt::format(
            "\n{}: error {:.2f}, sharpness {:.3f}, aliasing {:.2f}, sparkle "
            "{:.2f}",
            runs[r].name, all[r].rmsError, all[r].sharpness, all[r].aliasing, all[r].sparkle);
    if (warnings.empty()) {
        v.status = Status::Pass;
        v.message = fmt::format(
            "on the receding plane (footprint ratio 2 to 16) anisotropic filtering lets through "
            "no more of the flat row pattern than trilinear (+{}) and wins back at least {} of "
            "the grating trilinear loses:{}",
            kAliasBar, kRecoveredBar, summary);
    } else {
        aniso::warnQualityMissed(v, " on the receding plane", warnings, "ratio 2 to 16:" + summary);
    }
    return v;
}

}  // namespace

void addAnisoFilterComparison(Registry& r) {
    r.add({"aniso.quality.filter_comparison",
           "The talk's comparison on a receding plane in motion: bilinear, trilinear and "
           "anisotropic levels scored per footprint-ratio band for error, sharpness, aliasing and "
           "sparkle against the ideal (warns, never fails)",
           kAnyAniso},
          filterComparison);
}

}  // namespace glassay::cases
