// The limits and queries anisotropic filtering depends on (EXT_texture_filter_anisotropic,
// ARB_texture_filter_anisotropic / GL 4.6).
#include <algorithm>

#include <fmt/format.h>

#include "cases/all_cases.hpp"
#include "cases/common/rules.hpp"
#include "harness/gl/objects.hpp"
#include "reference/spec_minimums.hpp"

namespace glassay::cases {

namespace {

const std::vector<Requirement> kExt = {{{1, 0}, {"GL_EXT_texture_filter_anisotropic"}}};
const std::vector<Requirement> kArb = {{{4, 6}, {}},
                                       {{1, 0}, {"GL_ARB_texture_filter_anisotropic"}}};
const std::vector<Requirement> kAny = {{{4, 6}, {}},
                                       {{1, 0}, {"GL_ARB_texture_filter_anisotropic"}},
                                       {{1, 0}, {"GL_EXT_texture_filter_anisotropic"}}};
constexpr const char* kStateSource = "EXT_texture_filter_anisotropic 3.8.5 and New State";

float maxAnisotropy(const gl::Api& gl) {
    GLfloat v = 0;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &v);
    return v;
}

Verdict maxUnderExt(CaseContext& ctx) {
    const auto& m = reference::kMaxAnisotropyExt;
    return atLeast(m.name, maxAnisotropy(ctx.gl), m.minimum, m.source);
}

Verdict maxUnderArb(CaseContext& ctx) {
    const auto& m = reference::kMaxAnisotropyArb;
    return atLeast(m.name, maxAnisotropy(ctx.gl), m.minimum, m.source);
}

Verdict initialValue(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    Rules rules(gl);
    GLfloat v = -1;
    gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &v);
    rules.expectNoError("GetTexParameterfv(TEXTURE_MAX_ANISOTROPY)", kStateSource);
    rules.expectFloat("GetTexParameterfv(TEXTURE_MAX_ANISOTROPY) of a new texture", v,
                      reference::kInitialMaxAnisotropy, kStateSource);
    Verdict verdict = rules.verdict("a new texture's TEXTURE_MAX_ANISOTROPY is 1.0");
    verdict.metrics["initial_max_anisotropy"] = v;
    return verdict;
}

// Any value of at least 1.0 is accepted and queried back as set; the clamp to the
// implementation's maximum happens when filtering, not in the stored state.
Verdict parameterRoundTrip(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    Rules rules(gl);
    const float wanted = std::max(1.0f, std::min(4.0f, maxAnisotropy(gl)));
    gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, wanted);
    rules.expectNoError(fmt::format("TexParameterf(TEXTURE_MAX_ANISOTROPY, {})", wanted),
                        kStateSource);
    GLfloat got = 0;
    gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &got);
    rules.expectFloat("GetTexParameterfv(TEXTURE_MAX_ANISOTROPY)", got, wanted, kStateSource);
    return rules.verdict(
        fmt::format("TEXTURE_MAX_ANISOTROPY set to {} reads back as {}", wanted, got));
}

Verdict belowOneIsInvalid(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    Rules rules(gl);
    gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 0.5f);
    rules.expectError(GL_INVALID_VALUE, "TexParameterf(TEXTURE_MAX_ANISOTROPY, 0.5)",
                      "EXT_texture_filter_anisotropic, Errors");
    GLfloat got = 0;
    gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &got);
    rules.expectFloat("GetTexParameterfv(TEXTURE_MAX_ANISOTROPY) after the rejected 0.5", got,
                      reference::kInitialMaxAnisotropy,
                      "glspec21 2.5: a command that generates an error has no effect");
    return rules.verdict("TEXTURE_MAX_ANISOTROPY 0.5 is rejected with INVALID_VALUE");
}

}  // namespace

void addAnisoLimits(Registry& r) {
    r.add({"aniso.limits.max_anisotropy_ext",
           "MAX_TEXTURE_MAX_ANISOTROPY_EXT is at least 2.0 under EXT_texture_filter_anisotropic",
           kExt},
          maxUnderExt);
    r.add({"aniso.limits.max_anisotropy_arb",
           "MAX_TEXTURE_MAX_ANISOTROPY is at least 16.0 under ARB_texture_filter_anisotropic / "
           "GL 4.6",
           kArb},
          maxUnderArb);
    r.add({"aniso.limits.initial_value", "A new texture's TEXTURE_MAX_ANISOTROPY is 1.0", kAny},
          initialValue);
    r.add({"aniso.limits.parameter_round_trip",
           "TEXTURE_MAX_ANISOTROPY set with TexParameterf reads back unchanged", kAny},
          parameterRoundTrip);
    r.add({"aniso.limits.below_one_is_invalid",
           "TEXTURE_MAX_ANISOTROPY below 1.0 gives INVALID_VALUE and changes nothing", kAny},
          belowOneIsInvalid);
}

}  // namespace glassay::cases
