// Quality of anisotropic filtering against the ideal image (reference/aniso/ideal_image.hpp):
// the scheme is implementation-defined (EXT_texture_filter_anisotropic 3.8.5), so these cases
// report metrics and warn below a stated bar; they never fail.
//
// The planes are tilted away from the viewer by ratio k (Px = 1, Py = k base texels per pixel)
// and carry a grating across the tilt (8 texels a period, along the minor axis): the ideal keeps
// it at every tilt, trilinear filtering, choosing its level from the major axis, blurs it away.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/aniso/band_quality.hpp"
#include "cases/aniso/groups.hpp"
#include "cases/aniso/requirements.hpp"
#include "cases/aniso/textured_bands.hpp"
#include "reference/aniso/ideal_image.hpp"

namespace glassay::cases {

namespace {

using namespace aniso;

constexpr int kTextureSize = 256;
constexpr int kCycles = 32;  // an 8-texel period
const double kRatios[] = {1, 2, 4, 8, 16};

// The bars (stated, not derived: quality is not specified).
constexpr double kSharperBar = 0.15;  // aniso must keep this much more of the ideal's modulation
constexpr double kWorseBar = 2.0;     // RMS units a higher level may lose before a warning
constexpr double kFaceOnBar = 1.0;    // RMS units between levels on the isotropic plane
constexpr double kHelpsBar = 0.02;    // sharpness a higher level must add where k exceeds it

reference::aniso::IdealCache& idealCache() {
    static reference::aniso::IdealCache cache;  // per process: cases in one worker share ideals
    return cache;
}

analysis::Image8 toImage8(const analysis::ImageF& f) {
    analysis::Image8 out(f.width, f.height, 4, 0);
    for (std::size_t i = 0; i < f.data.size(); ++i)
        out.data[i] = static_cast<std::uint8_t>(std::clamp(std::lround(f.data[i]), 0L, 255L));
    return out;
}

Verdict sharpness(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const ref::MipChain chain = ref::sineMipChain(kTextureSize, kCycles);
    std::vector<Footprint> fps;
    for (double k : kRatios) fps.push_back({1.0, k, 0});
    const auto bands = layoutBands(fps, w, h);
    std::shared_ptr<const analysis::ImageF> ideal;
    {
        auto t = ctx.phase(Phase::Reference);
        std::vector<ref::IdealBand> ib;
        for (const Band& b : bands) ib.push_back({b.map, b.y0, b.y1});
        ideal = idealCache().get(chain.levels[0], ib, w, h);
    }
    GLfloat max = 1;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max);
    std::vector<float> levels = {1};
    for (float l : {2.0f, 4.0f, 8.0f, 16.0f})
        if (l <= max) levels.push_back(l);

    gl::Texture tex = uploadMipChain(gl, chain);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    std::vector<analysis::Image8> images;
    std::vector<std::vector<analysis::aniso::BandQuality>> q;  // [level][band]
    Verdict v;
    for (float level : levels) {
        {
            auto t = ctx.phase(Phase::Render);
            if (level > 1) gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, level);
            gl.Clear(GL_COLOR_BUFFER_BIT);
            const auto start = std::chrono::steady_clock::now();
            drawBands(gl, bands, w, h, kTextureSize, kTextureSize);
            gl.Finish();
            v.metrics[fmt::format("aniso{}_render_ms", level)] =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
        }
        images.push_back(ctx.readColor());
        auto t = ctx.phase(Phase::Analysis);
        std::vector<analysis::aniso::BandQuality> row;
        for (std::size_t b = 0; b < bands.size(); ++b) {
            const auto bq = analysis::aniso::bandQuality(images.back(), *ideal, bands[b].y0 + 2,
                                                         bands[b].y1 - 2);
            row.push_back(bq);
            v.metrics[fmt::format("sharpness_k{}_aniso{}", kRatios[b], level)] = bq.sharpness;
            v.metrics[fmt::format("rms_error_k{}_aniso{}", kRatios[b], level)] = bq.rmsError;
        }
        q.push_back(row);
        ctx.savePng(fmt::format("aniso_{}", level), images.back());
    }
    ctx.savePng("ideal", toImage8(*ideal));
    ctx.saveExr("ideal", *ideal);

    std::vector<std::string> warnings;
    const std::size_t top = levels.size() - 1;
    for (std::size_t b = 0; b < bands.size(); ++b) {
        const double k = kRatios[b];
        if (k >= 4 && top > 0 && q[top][b].sharpness < q[0][b].sharpness + kSharperBar)
            warnings.push_back(fmt::format(
                "at footprint ratio {} anisotropy {} keeps {:.2f} of the ideal's modulation, "
                "trilinear {:.2f}: not sharper by the bar {}",
                k, levels[top], q[top][b].sharpness, q[0][b].sharpness, kSharperBar));
        if (top > 0 && q[top][b].rmsError > q[0][b].rmsError + kWorseBar)
            warnings.push_back(fmt::format(
                "at footprint ratio {} anisotropy {} is further from the ideal (RMS {:.1f}) than "
                "trilinear ({:.1f})",
                k, levels[top], q[top][b].rmsError, q[0][b].rmsError));
        for (std::size_t l = 1; l < levels.size(); ++l) {
            if (q[l][b].rmsError > q[l - 1][b].rmsError + kWorseBar)
                warnings.push_back(fmt::format(
                    "at footprint ratio {} raising anisotropy {} to {} made the RMS error "
                    "{:.1f} from {:.1f}",
                    k, levels[l - 1], levels[l], q[l][b].rmsError, q[l - 1][b].rmsError));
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
                v.metrics[fmt::format("face_on_rms_vs_level1_aniso{}", levels[l])] = rms;
                if (rms > kFaceOnBar)
                    warnings.push_back(fmt::format(
                        "face-on, anisotropy {} differs from level 1 by RMS {:.2f} (bar {})",
                        levels[l], rms, kFaceOnBar));
            }
        }
    }
    std::string table;
    for (std::size_t b = 0; b < bands.size(); ++b) {
        table += fmt::format("\nratio {:>2}: sharpness", kRatios[b]);
        for (std::size_t l = 0; l < levels.size(); ++l)
            table += fmt::format(" {}:{:.2f}", levels[l], q[l][b].sharpness);
    }
    v.info["fractional levels"] = "not rendered; levels 1, 2, 4, 8, 16 up to the maximum";
    if (warnings.empty()) {
        v.status = Status::Pass;
        v.message = fmt::format(
            "anisotropic filtering is sharper than trilinear by at least {} where the footprint "
            "ratio is 4 or more, and no level is worse than the one below it{}",
            kSharperBar, table);
    } else {
        v.status = Status::Warn;
        v.message = fmt::format(
            "{} quality bars missed (allowed: the scheme is implementation-"
            "defined, EXT_texture_filter_anisotropic 3.8.5):\n",
            warnings.size());
        for (const auto& s : warnings) v.message += s + "\n";
        v.message += table.substr(1);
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
