// TEXTURE_MAX_ANISOTROPY through the fixed-point commands of OpenGL ES 1.1. The extension says
// nothing of them: it lists the f and i forms of TexParameter and GetTexParameter only, being
// written against desktop GL 1.2, and the ES registry took it over unchanged (OpenGL ES extension
// #41). Its parameter is a float (EXT_texture_filter_anisotropic, the entry it adds to the texture
// parameter table), and ES 1.1 gives every float command a fixed-point twin that takes the value
// as 16.16 (es_full_spec_1.1 2.3, appendix C table C.1: TexParameterx/xv for TexParameterf/fv,
// GetTexParameterxv for GetTexParameterfv, GetFixedv for GetFloatv); only enums go unscaled.
// So TexParameterx(TEXTURE_MAX_ANISOTROPY, 0x1C000) sets 1.75, and the fixed-point queries return
// the value times 2^16 (6.1.2, 6.1.3).
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cases/aniso/requirements.hpp"
#include "cases/common/portable.hpp"
#include "cases/common/rules.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/spec_minimums.hpp"

namespace glassay::cases::aniso {

namespace {

constexpr const char* kFixedSetSource =
    "es_full_spec_1.1 2.3 and table C.1 (TexParameterx{,v} is TexParameterf{,v} with a 16.16 "
    "value; only enums are unscaled); EXT_texture_filter_anisotropic New State";
constexpr const char* kFixedGetSource =
    "es_full_spec_1.1 6.1.2-6.1.3 and table C.1 (GetTexParameterxv and GetFixedv return a float "
    "state value times 2^16); EXT_texture_filter_anisotropic New State";
constexpr const char* kErrorSource =
    "EXT_texture_filter_anisotropic, Errors (a value below 1.0, whatever the command's type)";

GLfloat storedFloat(const gl::Api& gl) {
    GLfloat v = -1;
    gl.GetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &v);
    return v;
}

// What the float query must say after a 16.16 value was set: the value / 2^16.
void expectStored(Rules& rules, const gl::Api& gl, const std::string& after, double wanted) {
    rules.expectFloat(fmt::format("GetTexParameterfv(TEXTURE_MAX_ANISOTROPY) after {}", after),
                      storedFloat(gl), static_cast<float>(wanted), kFixedSetSource);
}

// TexParameterx and TexParameterxv set the degree as 16.16 values, read back through the float
// query; below 1.0 (0.5, one 2^-16 under 1.0, zero) they give INVALID_VALUE and keep the value.
Verdict fixedPointSetters(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    Rules rules(gl);
    // Each value is at most 2.0, the least maximum any implementation has: none may be clamped.
    rules.rule("setters_take_16_16",
               "TexParameterx{,v}(TEXTURE_MAX_ANISOTROPY) set the degree "
               "from a 16.16 value, read back by GetTexParameterfv");
    GLASSAY_EXPECT_NO_ERROR(
        rules, gl.TexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, toFixed(1.75)),
        kFixedSetSource);
    expectStored(rules, gl, "TexParameterx(0x1C000 = 1.75)", 1.75);
    const GLfixed oneAndHalf = toFixed(1.5);
    GLASSAY_EXPECT_NO_ERROR(
        rules, gl.TexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &oneAndHalf),
        kFixedSetSource);
    expectStored(rules, gl, "TexParameterxv({0x18000 = 1.5})", 1.5);
    rules.rule("getiv_rounds",
               "GetTexParameteriv(TEXTURE_MAX_ANISOTROPY) rounds the degree to "
               "the nearest integer");
    GLint asInt = -1;
    gl.GetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &asInt);
    rules.expectInt("GetTexParameteriv(TEXTURE_MAX_ANISOTROPY) after TexParameterxv(1.5)", asInt, 2,
                    "es_full_spec_1.1 6.1.2 (a float is rounded to the nearest integer)");

    rules.rule("below_one_rejected",
               "TexParameterx{,v} of a degree below 1.0 give INVALID_VALUE "
               "and leave the degree as it was");
    for (const GLfixed below : {toFixed(0.5), toFixed(1.0) - 1, GLfixed{0}}) {
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE,
                                gl.TexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, below),
                                fmt::format("param = {:#x} ({})", below, below / 65536.0),
                                kErrorSource);
        expectStored(rules, gl, fmt::format("the rejected TexParameterx({:#x})", below), 1.5);
    }
    const GLfixed half = toFixed(0.5);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_VALUE,
                         gl.TexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &half),
                         kErrorSource);
    expectStored(rules, gl, "the rejected TexParameterxv({0x8000})", 1.5);

    // Back to exactly 1.0: the value that selects the isotropic filter (3.8.5).
    rules.rule("setters_take_16_16");
    GLASSAY_EXPECT_NO_ERROR(
        rules, gl.TexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, toFixed(1.0)),
        kFixedSetSource);
    expectStored(rules, gl, "TexParameterx(0x10000 = 1.0)", 1.0);
    return rules.verdict(
        "TexParameterx{,v}(TEXTURE_MAX_ANISOTROPY) take 16.16 values and reject those below 1.0 "
        "with INVALID_VALUE");
}

// GetTexParameterxv reads the degree back as 16.16 (initially 1.0, then what TexParameterf set),
// and GetFixedv the implementation's maximum as GetFloatv's value times 2^16.
Verdict fixedPointQueries(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    Rules rules(gl);
    rules.rule("getxv_degree",
               "GetTexParameterxv(TEXTURE_MAX_ANISOTROPY) returns the degree times 2^16");
    GLfixed initial = -1;
    GLASSAY_EXPECT_NO_ERROR(
        rules, gl.GetTexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &initial),
        kFixedGetSource);
    rules.expectInt("GetTexParameterxv(TEXTURE_MAX_ANISOTROPY) of a new texture", initial,
                    toFixed(reference::kInitialMaxAnisotropy), kFixedGetSource);
    gl.TexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 1.75f);
    GLfixed set = -1;
    GLASSAY_EXPECT_NO_ERROR(rules,
                            gl.GetTexParameterxv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &set),
                            kFixedGetSource);
    rules.expectInt("GetTexParameterxv(TEXTURE_MAX_ANISOTROPY) after TexParameterf(1.75)", set,
                    toFixed(1.75), kFixedGetSource);

    rules.rule("getfixedv_max",
               "GetFixedv(MAX_TEXTURE_MAX_ANISOTROPY) returns GetFloatv's maximum times 2^16");
    GLfloat maxFloat = 0;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &maxFloat);
    GLfixed maxFixed = -1;
    GLASSAY_EXPECT_NO_ERROR(rules, gl.GetFixedv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &maxFixed),
                            kFixedGetSource);
    // "converted to an integer representation": truncated or rounded, either is allowed.
    const double scaled = maxFloat * 65536.0;
    rules.expectTrue(std::abs(maxFixed - scaled) < 1.0,
                     fmt::format("GetFixedv(MAX_TEXTURE_MAX_ANISOTROPY) returned {:#x} ({}) where "
                                 "GetFloatv returned {} ({:#x} as 16.16)",
                                 maxFixed, maxFixed / 65536.0, maxFloat, toFixed(maxFloat)),
                     kFixedGetSource);
    Verdict v = rules.verdict(
        "GetTexParameterxv(TEXTURE_MAX_ANISOTROPY) and GetFixedv(MAX_TEXTURE_MAX_ANISOTROPY) "
        "return 16.16 values");
    v.metrics["max_texture_max_anisotropy"] = maxFloat;
    return v;
}

// One ES-only check of the fixed-point commands.
struct FixedPointCase {
    const char* variant;
    const char* summary;
    Verdict (*check)(CaseContext&);

    std::string id() const { return fmt::format("aniso.state.{}", variant); }
    std::string description() const { return summary; }
    Requirements requirements() const { return kEsAniso; }
    std::vector<ClientApi> apis() const { return {ClientApi::Gles1}; }
    Requirements requirements(ClientApi) const { return kEsAniso; }
};

const FixedPointCase kFixedPoint[] = {
    {"texture_fixed_point_set",
     "TexParameterx{,v}(TEXTURE_MAX_ANISOTROPY) take 16.16 values, read back through "
     "GetTexParameterfv; below 1.0 they give INVALID_VALUE and change nothing",
     fixedPointSetters},
    {"texture_fixed_point_query",
     "GetTexParameterxv(TEXTURE_MAX_ANISOTROPY) and GetFixedv(MAX_TEXTURE_MAX_ANISOTROPY) return "
     "the float state as 16.16",
     fixedPointQueries},
};

}  // namespace

void addStateFixedPoint(Registry& r) {
    addRows(r, kFixedPoint, [](CaseContext& ctx, const FixedPointCase& c) { return c.check(ctx); });
}

}  // namespace glassay::cases::aniso
