// The aniso scenes through GLSL on OpenGL ES 3 and the core profile: the quality cases of
// quality.cpp with the same ideal images, metrics and bars, sampled by texture() on the receding
// plane and by textureGrad on the tilted planes; and the isotropic filter through textureGrad,
// judged pixel by pixel like aniso.baseline.* but with the footprint given to the GL exactly.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "cases/aniso/filter_bounds.hpp"
#include "cases/aniso/quality_cases.hpp"
#include "cases/aniso/requirements.hpp"
#include "cases/aniso/shader_draw.hpp"
#include "cases/common/glsl.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::aniso {

namespace {

// The filter rule for a textureGrad fetch: rho from the explicit derivatives, then the
// isotropic filters (the same equations as glspec21 3.8.8 / 3.8.9).
std::string gradientRule(const CaseContext& ctx) {
    return ctx.es() ? "es_spec_3.2 8.14.1 (eq. 8.6-8.9 and the bounds on f), 8.14.2; GLSL ES "
                      "3.20 8.9.2 (textureGrad)"
                    : "glspec46.core 8.14.1 (eq. 8.6-8.9 and the bounds on f), 8.14.2; GLSL "
                      "4.60 8.9.2 (textureGrad)";
}

Verdict recedingPlaneTexture(CaseContext& ctx) {
    const PerspectivePlane plane(ctx, motionPlane(ctx.width(), ctx.height()), kMotionTextureSize);
    if (!plane.build()) return buildFailure(ctx, plane.build(), "the receding-plane program");
    return filterComparison(ctx, [&](double slide) { plane.draw(slide); });
}

Verdict bandsTextureGrad(CaseContext& ctx) {
    const GradientBands bands(ctx, sharpnessBands(ctx.width(), ctx.height()));
    if (!bands.build()) return buildFailure(ctx, bands.build(), "the textureGrad program");
    return sharpnessVsIdeal(ctx, [&] { bands.draw(kSharpnessTextureSize, kSharpnessTextureSize); });
}

// aniso.baseline's tilts, random unrelated levels: a wrong level or a missing blend moves a pixel
// by tens of units.
constexpr int kRuleTextureSize = 64;
const std::vector<Footprint> kRuleFootprints = {
    {0.6, 0.6, 0}, {1.5, 1.5, 30}, {2.5, 2.5, 0},  {1.5, 5.0, 0},
    {6.0, 1.2, 0}, {3.0, 11.0, 0}, {9.0, 9.0, 45}, {1.0, 3.0, 0},
};

// LINEAR_MIPMAP_LINEAR at TEXTURE_MAX_ANISOTROPY 1.0 set explicitly (the isotropic filter,
// glspec46.core 8.14) through textureGrad with the planes' exact derivatives.
Verdict isotropicTextureGrad(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const auto filter = ref::MinFilter::LinearMipmapLinear;
    const ref::MipChain chain = ref::randomMipChain(kRuleTextureSize, 0x6AD);
    const auto bandList = layoutBands(kRuleFootprints, w, h);
    const GradientBands bands(ctx, bandList);
    if (!bands.build()) return buildFailure(ctx, bands.build(), "the textureGrad program");
    {
        auto t = ctx.phase(Phase::Render);
        gl::Texture tex = uploadFilteredMipChain(gl, chain, filter);
        gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 1.0f);
        bands.draw(kRuleTextureSize, kRuleTextureSize);
    }
    const core::Image8 actual = ctx.readColor();
    ref::Sampling sampling;
    sampling.minFilter = filter;
    FilterExpectation expected;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = filterExpectation(chain, sampling, bandList, w, h, ref::kLambdaApproximateLog2,
                                     RhoBounds::Gl46);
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
    Verdict v;
    if (diff.outside == 0) {
        v = Verdict::pass(fmt::format(
            "textureGrad with the planes' exact derivatives under LINEAR_MIPMAP_LINEAR at "
            "anisotropy 1.0 matches the isotropic filter at every judged pixel ({})",
            analysis::aniso::describe(diff)));
    } else {
        const Band* b = judgedBand(bandList, diff.firstY);
        const ref::LambdaRange lambda =
            allowedLambda(b->map, ref::kLambdaApproximateLog2, RhoBounds::Gl46);
        v = Verdict::fail(fmt::format(
            "textureGrad under LINEAR_MIPMAP_LINEAR at TEXTURE_MAX_ANISOTROPY 1.0 gives values "
            "no level of detail the explicit derivatives allow can give: {}; first offender's "
            "plane has Px {} Py {} turned {} deg (dPdx, dPdy passed exactly), lambda allowed in "
            "[{:.3f}, {:.3f}]; {}",
            analysis::aniso::describe(diff), b->footprint.scaleX, b->footprint.scaleY,
            b->footprint.angleDeg, lambda.lo, lambda.hi, gradientRule(ctx)));
    }
    v.metrics["pixels_outside"] = static_cast<double>(diff.outside);
    v.metrics["worst_excess"] = diff.worstExcess;
    v.info["precision assumed"] = fmt::format(
        "filter weights and frac(lambda) to {} bits, lambda to {} of a level, one unit per "
        "filter stage kept at 8 bits",
        ref::kWeightBits, ref::kLambdaApproximateLog2);
    return v;
}

// One GLSL case of the family on OpenGL ES 3 and the core profile.
struct GlslCase {
    const char* group;
    const char* variant;
    const char* summary;
    Verdict (*run)(CaseContext&);

    std::string id() const { return fmt::format("aniso.{}.{}", group, variant); }
    std::string description() const { return summary; }
    Requirements requirements() const { return kAnyAniso; }
    std::vector<ClientApi> apis() const { return shaderApis(); }
    Requirements requirements(ClientApi a) const {
        return a == ClientApi::Gles3 ? kEsAniso : kAnyAniso;
    }
};

const GlslCase kGlsl[] = {
    {"glsl_quality", "receding_plane_texture",
     "texture() on the receding plane in motion (a GLM perspective matrix): bilinear, "
     "trilinear and anisotropic levels against the ideal per footprint-ratio band (warns, never "
     "fails)",
     recedingPlaneTexture},
    {"glsl_quality", "planes_texture_grad",
     "textureGrad with each plane's exact derivatives at footprint ratios 1..16 and levels "
     "1..16 against the ideal: error, sharpness, the level's effect (warns, never fails)",
     bandsTextureGrad},
    {"texture_grad", "isotropic_trilinear",
     "textureGrad with exact derivatives, LINEAR_MIPMAP_LINEAR at anisotropy 1.0, matches the "
     "isotropic filter pixel by pixel within the freedom of rho",
     isotropicTextureGrad},
};

}  // namespace

void addGlsl(Registry& r) {
    addRows(r, kGlsl, [](CaseContext& ctx, const GlslCase& c) { return c.run(ctx); });
}

}  // namespace glassay::cases::aniso
