// The limits and queries anisotropic filtering depends on (EXT_texture_filter_anisotropic,
// ARB_texture_filter_anisotropic / GL 4.6).
#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cases/aniso/requirements.hpp"
#include "cases/common/rules.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/spec_minimums.hpp"

namespace glassay::cases::aniso {

namespace {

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
    GLASSAY_EXPECT_NO_ERROR(
        rules, gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &v), kStateSource);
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
    GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR,
                            gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, wanted),
                            fmt::format("wanted = {}", wanted), kStateSource);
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
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_VALUE,
                         gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 0.5f),
                         "EXT_texture_filter_anisotropic, Errors");
    GLfloat got = 0;
    gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &got);
    rules.expectFloat("GetTexParameterfv(TEXTURE_MAX_ANISOTROPY) after the rejected 0.5", got,
                      reference::kInitialMaxAnisotropy,
                      "glspec21 2.5: a command that generates an error has no effect");
    return rules.verdict("TEXTURE_MAX_ANISOTROPY 0.5 is rejected with INVALID_VALUE");
}

// One limit or query, checked by `check` where `needs` holds (on OpenGL ES where `esNeeds` does;
// a row without it runs on desktop GL only, compatibility and core profile:
// ARB_texture_filter_anisotropic is no ES extension). The queries are the same on every API.
struct LimitsCase {
    const char* variant;
    const char* summary;
    const Requirements* needs;
    Verdict (*check)(CaseContext&);
    const Requirements* esNeeds = nullptr;

    std::string id() const { return fmt::format("aniso.limits.{}", variant); }
    std::string description() const { return summary; }
    Requirements requirements() const { return *needs; }
    std::vector<ClientApi> apis() const {
        std::vector<ClientApi> a = apisOf(esNeeds != nullptr);
        if (esNeeds) a.push_back(ClientApi::Gles3);
        a.push_back(ClientApi::GlCore);
        return a;
    }
    Requirements requirements(ClientApi a) const { return isEs(a) ? *esNeeds : *needs; }
};

const LimitsCase kLimits[] = {
    {"max_anisotropy_ext",
     "MAX_TEXTURE_MAX_ANISOTROPY_EXT is at least 2.0 under EXT_texture_filter_anisotropic",
     &kExtAniso, maxUnderExt, &kEsAniso},
    {"max_anisotropy_arb",
     "MAX_TEXTURE_MAX_ANISOTROPY is at least 16.0 under ARB_texture_filter_anisotropic / GL 4.6",
     &kArbAniso, maxUnderArb},
    {"initial_value", "A new texture's TEXTURE_MAX_ANISOTROPY is 1.0", &kAnyAniso, initialValue,
     &kEsAniso},
    {"parameter_round_trip", "TEXTURE_MAX_ANISOTROPY set with TexParameterf reads back unchanged",
     &kAnyAniso, parameterRoundTrip, &kEsAniso},
    {"below_one_is_invalid",
     "TEXTURE_MAX_ANISOTROPY below 1.0 gives INVALID_VALUE and changes nothing", &kAnyAniso,
     belowOneIsInvalid, &kEsAniso},
};

}  // namespace

void addLimits(Registry& r) {
    addRows(r, kLimits, [](CaseContext& ctx, const LimitsCase& c) { return c.check(ctx); });
}

}  // namespace glassay::cases::aniso
