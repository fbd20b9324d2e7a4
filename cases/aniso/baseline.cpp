// The isotropic filters anisotropic filtering is compared against (NEAREST, LINEAR,
// LINEAR_MIPMAP_NEAREST, LINEAR_MIPMAP_LINEAR), each checked pixel by pixel against its
// definition in glspec21 3.8.8 and 3.8.9, within the freedom the spec gives the level of detail.
// The texture's levels hold unrelated random texels, so a wrong level, a wrong pair of levels or
// a nearest-level pick in place of the blend moves a pixel by tens of units.
#include <cctype>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "cases/aniso/filter_bounds.hpp"
#include "cases/aniso/requirements.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::aniso {

namespace {

constexpr int kTextureSize = 64;

// Magnified, isotropic, rotated, and tilted footprints whose axes are aligned with the texture:
// where one axis dominates, the freedom in rho is narrow (log2(1 + minor / major)) and lambda is
// pinned to within a fraction of a level.
const std::vector<Footprint> kFootprints = {
    {0.6, 0.6, 0}, {1.5, 1.5, 30}, {2.5, 2.5, 0},  {1.5, 5.0, 0},
    {6.0, 1.2, 0}, {3.0, 11.0, 0}, {9.0, 9.0, 45}, {1.0, 3.0, 0},
};

// Footprints whose freedom in rho is narrowest (one axis dominates, aligned with the texture):
// there the allowed lambda is pinned to within a few hundredths of a level, and the blend of
// LINEAR_MIPMAP_LINEAR shows any error in log2.
const std::vector<Footprint> kNarrowFootprints = {
    {1.0, 6.0, 0},  {1.25, 10.0, 0}, {7.0, 1.0, 0},  {1.0, 4.5, 0},
    {1.0, 11.0, 0}, {13.0, 1.0, 0},  {1.0, 2.75, 0}, {1.0, 5.5, 0},
};

Verdict baseline(CaseContext& ctx, ref::MinFilter filter, const std::vector<Footprint>& footprints,
                 double lambdaSlack) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const ref::MipChain chain =
        ref::randomMipChain(kTextureSize, 0xA5150 + static_cast<int>(filter));
    const auto bands = layoutBands(footprints, w, h);
    ref::Sampling sampling;
    sampling.minFilter = filter;
    {
        auto t = ctx.phase(Phase::Setup);
        gl::Texture tex = uploadFilteredMipChain(gl, chain, filter);
        auto r = ctx.phase(Phase::Render);
        drawBands(gl, bands, w, h, kTextureSize, kTextureSize);
    }
    const core::Image8 actual = ctx.readColor();
    FilterExpectation expected;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = filterExpectation(chain, sampling, bands, w, h, lambdaSlack);
    }
    analysis::aniso::RangeDiff diff;
    {
        auto t = ctx.phase(Phase::Analysis);
        diff = analysis::aniso::compareRange(actual, expected.bounds);
    }
    ctx.savePng("actual", actual);
    ctx.savePng("expected", expected.ideal,
                "expected: the filter at eq. 3.21's level of detail with no error; the allowed "
                "interval spans every level of detail the spec allows");
    ctx.savePng("error", diff.errorMap);
    ctx.saveExr("difference", analysis::difference(actual, expected.ideal));

    const char* name = ref::minFilterName(filter);
    Verdict v;
    if (diff.outside == 0) {
        v = Verdict::pass(fmt::format("{} matches glspec21 3.8.8 at every judged pixel ({})", name,
                                      analysis::aniso::describe(diff)));
    } else {
        const Band* b = judgedBand(bands, diff.firstY);
        const ref::LambdaRange lambda = ref::lambdaRange(b->map, lambdaSlack);
        v = Verdict::fail(fmt::format(
            "{} gives values no level of detail the spec allows can give: {}; first offender's "
            "plane has Px {} Py {} turned {} deg, lambda allowed in [{:.3f}, {:.3f}]; glspec21 "
            "3.8.8 (eq. 3.21 and the bounds on f, 3.26, 3.27, 3.28-3.29), 3.8.9",
            name, analysis::aniso::describe(diff), b->footprint.scaleX, b->footprint.scaleY,
            b->footprint.angleDeg, lambda.lo, lambda.hi));
    }
    v.metrics["pixels_outside"] = static_cast<double>(diff.outside);
    v.metrics["worst_excess"] = diff.worstExcess;
    v.info["precision assumed"] = fmt::format(
        "filter weights and frac(lambda) to {} bits, lambda to {} of a level, coordinates to 1e-5 "
        "(glspec21 2.1.1), one unit per filter stage kept at 8 bits",
        ref::kWeightBits, lambdaSlack);
    return v;
}

// One isotropic filter on the eight tilts, or (narrowest) LINEAR_MIPMAP_LINEAR where the
// spec's freedom in lambda is narrowest, judged to 1/256 of a level.
struct BaselineCase {
    ref::MinFilter filter;
    bool narrowest = false;

    std::string id() const {
        if (narrowest) return "aniso.baseline.lambda_precision";
        std::string variant = ref::minFilterName(filter);
        for (auto& ch : variant) ch = static_cast<char>(std::tolower(ch));
        return "aniso.baseline." + variant;
    }
    std::string description() const {
        if (narrowest)
            return "LINEAR_MIPMAP_LINEAR where rho's freedom is narrowest: lambda = log2(rho) to "
                   "1/256 of a level (glspec21 3.8.8 eq. 3.18, 2.1.1)";
        return fmt::format("{} on planes at eight tilts matches glspec21 3.8.8 pixel by pixel",
                           ref::minFilterName(filter));
    }
    Requirements requirements() const { return kGl12; }
    // Mipmapped 2D textures and REPLACE are core ES 1.1 (es_full_spec_1.1 3.7.7, 3.7.12): the
    // same filters, the same equations.
    std::vector<ClientApi> apis() const { return apisOf(true); }
    Requirements requirements(ClientApi a) const { return a == ClientApi::Gles1 ? kEsCore : kGl12; }
};

constexpr BaselineCase kBaseline[] = {
    {ref::MinFilter::Nearest},
    {ref::MinFilter::Linear},
    {ref::MinFilter::LinearMipmapNearest},
    {ref::MinFilter::LinearMipmapLinear},
    {ref::MinFilter::LinearMipmapLinear, true},
};

Verdict checkBaseline(CaseContext& ctx, const BaselineCase& c) {
    if (!c.narrowest) return baseline(ctx, c.filter, kFootprints, ref::kLambdaApproximateLog2);
    Verdict v = baseline(ctx, c.filter, kNarrowFootprints, ref::kLambdaStrict);
    if (v.status == Status::Fail)
        v.message +=
            "\nThe allowed lambda interval here is log2 of [max(mu, mv), mu + mv], a few "
            "hundredths of a level wide; an implementation whose log2 is an approximation (for "
            "example a linear mantissa) lands below it. aniso.baseline.linear_mipmap_linear "
            "allows 1/16 of a level for that.";
    return v;
}

}  // namespace

void addBaseline(Registry& r) {
    addRows(r, kBaseline, checkBaseline);
}

}  // namespace glassay::cases::aniso
