// Anisotropy through sampler objects, seen in the image, and which names the context accepts for
// it, on OpenGL ES 3 and the core profile.
//
// sampler.overrides_texture: a sampler object bound to a unit supplies the sampling state in
// place of the texture's, TEXTURE_MAX_ANISOTROPY included, and unbinding it gives the texture's
// own back (glspec46.core 2.6.7, 8.2, table 23.18; es_spec_3.2 8.2; EXT_texture_filter_anisotropic
// issue 1). Judged on images, not queries: a driver can store the sampler's value and read it
// back while its draws still filter at the texture's.
//
// tokens.core_or_extension: TEXTURE_MAX_ANISOTROPY and MAX_TEXTURE_MAX_ANISOTROPY are core in
// GL 4.6 (glspec46.core 8.14, tables 23.16, 23.18, 23.54: minimum 16); before 4.6, and on every
// OpenGL ES, they exist only as ARB_texture_filter_anisotropic's (minimum 16) or
// EXT_texture_filter_anisotropic's (minimum 2.0) names, the same values 0x84FE / 0x84FF. Without
// any of them the names are unknown enums (INVALID_ENUM).
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/compare.hpp"
#include "cases/aniso/quality_cases.hpp"
#include "cases/aniso/requirements.hpp"
#include "cases/aniso/shader_draw.hpp"
#include "cases/common/glsl.hpp"
#include "cases/common/rules.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::aniso {

namespace {

static_assert(GL_TEXTURE_MAX_ANISOTROPY == GL_TEXTURE_MAX_ANISOTROPY_EXT &&
              GL_MAX_TEXTURE_MAX_ANISOTROPY == GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT);

std::string samplerRule(const CaseContext& ctx) {
    return fmt::format(
        "{}; EXT_texture_filter_anisotropic issue 1 (the sampler object's state overrides the "
        "texture's)",
        ctx.es() ? "es_spec_3.2 8.2" : "glspec46.core 2.6.7, 8.2 and table 23.18");
}

// One draw of the tilted planes: the texture's own degree, and the bound sampler's (none: no
// sampler bound, BindSampler(0, 0)).
struct Draw {
    float texture;
    std::optional<float> sampler;
    std::string describe() const {
        return sampler ? fmt::format(
                             "a sampler of TEXTURE_MAX_ANISOTROPY {} bound over a "
                             "texture whose own is {}",
                             *sampler, texture)
                       : fmt::format(
                             "the sampler unbound (BindSampler(0, 0)), the texture's "
                             "own {}",
                             texture);
    }
};

core::Image8 render(CaseContext& ctx, const GradientBands& bands, GLuint sampler, const Draw& d) {
    const auto& gl = ctx.gl;
    {
        auto t = ctx.phase(Phase::Render);
        gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, d.texture);
        if (d.sampler) gl.SamplerParameterf(sampler, GL_TEXTURE_MAX_ANISOTROPY, *d.sampler);
        gl.BindSampler(0, d.sampler ? sampler : 0);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        bands.draw(kSharpnessTextureSize, kSharpnessTextureSize);
    }
    return ctx.readColor();
}

// The sampler carries the texture's other sampling state, so only the degree differs.
gl::Sampler trilinearSampler(const gl::Api& gl) {
    gl::Sampler s(gl);
    gl.SamplerParameteri(s.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.SamplerParameteri(s.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.SamplerParameteri(s.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.SamplerParameteri(s.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    return s;
}

Verdict samplerOverridesTexture(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const GradientBands bands(ctx, sharpnessBands(ctx.width(), ctx.height()));
    if (!bands.build()) return buildFailure(ctx, bands.build(), "the textureGrad program");
    GLfloat max = 1;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max);
    const float high = std::min(16.0f, max);
    gl::Texture tex = uploadMipChain(gl, ref::sineMipChain(kSharpnessTextureSize, 32));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    const gl::Sampler sampler = trilinearSampler(gl);
    // The two degrees with no sampler ever bound: what each draw below must reproduce.
    const core::Image8 low = render(ctx, bands, sampler.id(), {1.0f, std::nullopt});
    const core::Image8 hi = render(ctx, bands, sampler.id(), {high, std::nullopt});
    ctx.savePng("texture_1", low);
    ctx.savePng(fmt::format("texture_{}", high), hi);
    const analysis::ExactDiff apart = analysis::compareExact(hi, low);
    Verdict v;
    v.metrics["pixels_differing_between_degrees"] = static_cast<double>(apart.mismatches);
    if (apart.mismatches == 0) {
        v.status = Status::Warn;
        v.message = fmt::format(
            "TEXTURE_MAX_ANISOTROPY {} and 1 render these planes (footprint ratio up to 16) "
            "identically, so whether a sampler's degree overrides the texture's cannot be seen "
            "(allowed: the scheme is implementation-defined, EXT_texture_filter_anisotropic "
            "3.8.5)",
            high);
        return v;
    }
    // Bound over the other degree, then unbound: the sampler's degree, then the texture's again.
    const struct {
        Draw draw;
        bool wantsHigh;
    } steps[] = {{{1.0f, high}, true},
                 {{1.0f, std::nullopt}, false},
                 {{high, 1.0f}, false},
                 {{high, std::nullopt}, true}};
    Rules rules(gl);
    for (const auto& s : steps) {
        const core::Image8 image = render(ctx, bands, sampler.id(), s.draw);
        const core::Image8& wanted = s.wantsHigh ? hi : low;
        const analysis::ExactDiff diff = analysis::compareExact(image, wanted);
        if (diff.mismatches == 0) continue;
        const float wantedDegree = s.wantsHigh ? high : 1.0f;
        const analysis::ExactDiff other = analysis::compareExact(image, s.wantsHigh ? low : hi);
        ctx.savePng(fmt::format("step_{}", &s - steps), image);
        rules.expectTrue(
            false,
            fmt::format("with {}, the image differs from the texture drawn at {} at {}; it is "
                        "the image of degree {} {}",
                        s.draw.describe(), wantedDegree, analysis::describe(diff),
                        s.wantsHigh ? 1.0f : high,
                        other.mismatches == 0
                            ? "exactly"
                            : fmt::format("except at {} pixels", other.mismatches)),
            samplerRule(ctx));
    }
    Verdict r = rules.verdict(fmt::format(
        "a bound sampler's TEXTURE_MAX_ANISOTROPY ({} over 1, 1 over {}) replaced the texture's "
        "and unbinding it gave the texture's back, image for image ({} pixels tell the degrees "
        "apart)",
        high, high, apart.mismatches));
    r.metrics = v.metrics;
    return r;
}

// Which rule names the context's anisotropy, and the minimum it sets for the maximum.
struct TokenRule {
    std::string source;  // empty: no rule, the names are unknown
    float minimum = 0;
};

TokenRule tokenRule(const CaseContext& ctx) {
    const gl::Info& info = ctx.glInfo;
    if (!info.es() && info.atLeast(4, 6)) return {"glspec46.core 8.14, table 23.54", 16.0f};
    if (!info.es() && info.has("GL_ARB_texture_filter_anisotropic"))
        return {"ARB_texture_filter_anisotropic (New Implementation Dependent State)", 16.0f};
    if (info.has("GL_EXT_texture_filter_anisotropic"))
        return {"EXT_texture_filter_anisotropic (New Implementation Dependent State)", 2.0f};
    return {};
}

// The names are unknown: each command that takes one gives INVALID_ENUM.
Verdict tokensUnknown(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    const std::string source = fmt::format(
        "{} 2.3.1 (an enum the command does not accept gives INVALID_ENUM): {} without "
        "GL_ARB_texture_filter_anisotropic or GL_EXT_texture_filter_anisotropic",
        ctx.es() ? "es_spec_3.2" : "glspec46.core", ctx.glInfo.versionText());
    GLfloat v = 0;
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &v),
                         source);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 2.0f), source);
    return rules.verdict(
        fmt::format("{} has no anisotropy and rejects its names with "
                    "INVALID_ENUM",
                    ctx.glInfo.versionText()));
}

Verdict coreOrExtensionTokens(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const TokenRule rule = tokenRule(ctx);
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    if (rule.source.empty()) return tokensUnknown(ctx);
    Rules rules(gl);
    GLfloat max = 0;
    GLASSAY_EXPECT_NO_ERROR(rules, gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max), rule.source);
    rules.expectTrue(
        max >= rule.minimum,
        fmt::format("MAX_TEXTURE_MAX_ANISOTROPY is {}, below the minimum {}", max, rule.minimum),
        rule.source);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 2.0f),
                            rule.source);
    GLfloat got = 0;
    gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &got);
    rules.expectFloat("GetTexParameterfv(TEXTURE_MAX_ANISOTROPY) after 2.0", got, 2.0f,
                      rule.source);
    // Sampler objects are core on both APIs (GL 3.3, ES 3.0) and take the same name.
    gl::Sampler s(gl);
    GLASSAY_EXPECT_NO_ERROR(rules, gl.SamplerParameterf(s.id(), GL_TEXTURE_MAX_ANISOTROPY, 2.0f),
                            "EXT_texture_filter_anisotropic issue 1");
    got = 0;
    gl.GetSamplerParameterfv(s.id(), GL_TEXTURE_MAX_ANISOTROPY, &got);
    rules.expectFloat("GetSamplerParameterfv(TEXTURE_MAX_ANISOTROPY) after 2.0", got, 2.0f,
                      "EXT_texture_filter_anisotropic issue 1");
    Verdict v = rules.verdict(fmt::format(
        "{} names anisotropy through {}: the maximum {} (at least {}), and the texture and "
        "sampler parameter set and read back",
        ctx.glInfo.versionText(), rule.source, max, rule.minimum));
    v.info["anisotropy names from"] = rule.source;
    v.metrics["max_texture_max_anisotropy"] = max;
    return v;
}

struct SamplerRulesCase {
    const char* group;
    const char* variant;
    const char* summary;
    bool needsAniso;
    Verdict (*run)(CaseContext&);

    std::string id() const { return fmt::format("aniso.{}.{}", group, variant); }
    std::string description() const { return summary; }
    Requirements requirements() const { return needsAniso ? kAnyAniso : kEsCore; }
    std::vector<ClientApi> apis() const { return shaderApis(); }
    Requirements requirements(ClientApi a) const {
        if (!needsAniso) return kEsCore;
        return a == ClientApi::Gles3 ? kEsAniso : kAnyAniso;
    }
};

const SamplerRulesCase kSamplerRules[] = {
    {"sampler", "overrides_texture",
     "A bound sampler's TEXTURE_MAX_ANISOTROPY replaces the texture's in the image (16 over 1, "
     "1 over 16), and unbinding it restores the texture's",
     true, samplerOverridesTexture},
    {"tokens", "core_or_extension",
     "TEXTURE_MAX_ANISOTROPY / MAX_TEXTURE_MAX_ANISOTROPY as GL 4.6 core names them, or as the "
     "ARB / EXT extension the context lists (same values, their minimums), or INVALID_ENUM "
     "without any",
     false, coreOrExtensionTokens},
};

}  // namespace

void addSamplerRules(Registry& r) {
    addRows(r, kSamplerRules,
            [](CaseContext& ctx, const SamplerRulesCase& c) { return c.run(ctx); });
}

}  // namespace glassay::cases::aniso
