// TEXTURE_MAX_ANISOTROPY as state: every entry point sets it, both queries read it back, values
// below 1.0 are errors, on texture objects and on sampler objects alike
// (EXT_texture_filter_anisotropic 3.8.5, Errors, New State and issue 1;
// ARB_texture_filter_anisotropic 8.10, New State).
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cases/aniso/requirements.hpp"
#include "cases/common/rules.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/spec_minimums.hpp"

namespace glassay::cases::aniso {

// The ES-only fixed-point forms (state_fixed_point.cpp).
void addStateFixedPoint(Registry& r);

namespace {

constexpr const char* kTextureSource = "EXT_texture_filter_anisotropic 3.8.5 and New State";
constexpr const char* kSamplerSource =
    "EXT_texture_filter_anisotropic issue 1; ARB_texture_filter_anisotropic New State (table "
    "23.23)";
constexpr const char* kErrorSource = "EXT_texture_filter_anisotropic, Errors";
constexpr const char* kConversionSource =
    "glspec21 6.1.2 (a float is rounded to the nearest integer)";

// The texture-object or sampler-object form of the same eight calls.
struct ParameterPath {
    const char* object;  // "Tex" or "Sampler", for messages
    std::string where;   // which entry points the setters call, for the messages of the rules
    const char* source;
    std::function<void(GLfloat)> setf;
    std::function<void(GLint)> seti;
    std::function<void(GLfloat)> setfv;
    std::function<void(GLint)> setiv;
    std::function<GLfloat()> getf;
    std::function<GLint()> geti;
};

ParameterPath texturePath(const gl::Api& gl) {
    constexpr GLenum t = GL_TEXTURE_2D, p = GL_TEXTURE_MAX_ANISOTROPY;
    return {"Tex",
            "path = TexParameter{f,i,fv,iv}",
            kTextureSource,
            [&gl](GLfloat v) { gl.TexParameterf(t, p, v); },
            [&gl](GLint v) { gl.TexParameteri(t, p, v); },
            [&gl](GLfloat v) { gl.TexParameterfv(t, p, &v); },
            [&gl](GLint v) { gl.TexParameteriv(t, p, &v); },
            [&gl] {
                GLfloat v = -1;
                gl.GetTexParameterfv(t, p, &v);
                return v;
            },
            [&gl] {
                GLint v = -1;
                gl.GetTexParameteriv(t, p, &v);
                return v;
            }};
}

ParameterPath samplerPath(const gl::Api& gl, GLuint s) {
    constexpr GLenum p = GL_TEXTURE_MAX_ANISOTROPY;
    return {"Sampler",
            "path = SamplerParameter{f,i,fv,iv}",
            kSamplerSource,
            [&gl, s](GLfloat v) { gl.SamplerParameterf(s, p, v); },
            [&gl, s](GLint v) { gl.SamplerParameteri(s, p, v); },
            [&gl, s](GLfloat v) { gl.SamplerParameterfv(s, p, &v); },
            [&gl, s](GLint v) { gl.SamplerParameteriv(s, p, &v); },
            [&gl, s] {
                GLfloat v = -1;
                gl.GetSamplerParameterfv(s, p, &v);
                return v;
            },
            [&gl, s] {
                GLint v = -1;
                gl.GetSamplerParameteriv(s, p, &v);
                return v;
            }};
}

float maxAnisotropy(const gl::Api& gl) {
    GLfloat v = 0;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &v);
    return v;
}

// The rules of roundTrip: a driver can store the degree right and convert it wrong for the
// integer query, or clamp above the maximum to something else.
constexpr const char* kInitialRule = "initial_one";
constexpr const char* kSetRule = "set_and_read_back";
constexpr const char* kIntegerRule = "getiv_rounds";
constexpr const char* kAboveRule = "above_maximum_set_or_clamped";

void expectBoth(Rules& rules, const ParameterPath& path, const std::string& after, float wanted) {
    rules.rule(kSetRule);
    rules.expectFloat(
        fmt::format("Get{}Parameterfv(TEXTURE_MAX_ANISOTROPY) after {}", path.object, after),
        path.getf(), wanted, path.source);
    rules.rule(kIntegerRule,
               "Get...Parameteriv(TEXTURE_MAX_ANISOTROPY) returns the degree "
               "rounded to the nearest integer");
    rules.expectInt(
        fmt::format("Get{}Parameteriv(TEXTURE_MAX_ANISOTROPY) after {}", path.object, after),
        path.geti(), static_cast<GLint>(std::lround(wanted)), kConversionSource);
}

// Each entry point in turn changes the value; every value is at most 2.0, the least maximum any
// implementation has, so none may be clamped. Above the maximum, the stored value may be the one
// set or the maximum ("implementations are free to clamp", Overview): reported, not judged.
Verdict roundTrip(const gl::Api& gl, const ParameterPath& path) {
    Rules rules(gl);
    rules.rule(kInitialRule, "TEXTURE_MAX_ANISOTROPY starts at 1.0");
    rules.expectFloat(
        fmt::format("Get{}Parameterfv(TEXTURE_MAX_ANISOTROPY) initially", path.object), path.getf(),
        reference::kInitialMaxAnisotropy, path.source);
    rules.rule(kSetRule,
               "Parameter{f,i,fv,iv} set TEXTURE_MAX_ANISOTROPY without error and "
               "Get...Parameterfv reads it back");
    GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR, path.setf(1.75f), path.where, path.source);
    expectBoth(rules, path, fmt::format("{}Parameterf(1.75)", path.object), 1.75f);
    rules.rule(kSetRule);
    GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR, path.seti(2), path.where, path.source);
    expectBoth(rules, path, fmt::format("{}Parameteri(2)", path.object), 2.0f);
    rules.rule(kSetRule);
    GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR, path.setfv(1.25f), path.where, path.source);
    expectBoth(rules, path, fmt::format("{}Parameterfv({{1.25}})", path.object), 1.25f);
    rules.rule(kSetRule);
    GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR, path.setiv(2), path.where, path.source);
    expectBoth(rules, path, fmt::format("{}Parameteriv({{2}})", path.object), 2.0f);

    const float max = maxAnisotropy(gl);
    const float above = max + 3.5f;
    rules.rule(kAboveRule,
               "a degree above the maximum is accepted and stored as set or as the "
               "maximum");
    GLASSAY_EXPECT_ERROR_AT(
        rules, GL_NO_ERROR, path.setf(above),
        fmt::format("above = {} (the maximum {} + 3.5), {}", above, max, path.where), path.source);
    const float stored = path.getf();
    rules.expectTrue(
        stored == above || stored == max,
        fmt::format("Get{}Parameterfv(TEXTURE_MAX_ANISOTROPY) after setting {} above "
                    "the maximum {} returned {}, neither the value set nor the maximum",
                    path.object, above, max, stored),
        path.source);
    Verdict v = rules.verdict(fmt::format(
        "{}Parameter{{f,i,fv,iv}} set TEXTURE_MAX_ANISOTROPY and Get{}Parameter{{fv,iv}} read "
        "it back",
        path.object, path.object));
    // Either answer is allowed: a choice, listed in the report's table of choices.
    v.info["choice.max_anisotropy_above_maximum"] =
        stored == above ? "stored as set (clamped when filtering)" : "clamped to the maximum";
    v.metrics["max_texture_max_anisotropy"] = max;
    return v;
}

// Every entry point rejects a value below 1.0 and leaves the value set before (2.0) alone.
Verdict belowOne(const gl::Api& gl, const ParameterPath& path) {
    Rules rules(gl);
    GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR, path.seti(2), path.where, path.source);
    const auto keptAfter = [&](const std::string& rejected) {
        rules.expectFloat(
            fmt::format("Get{}Parameterfv(TEXTURE_MAX_ANISOTROPY) after the rejected {}{}",
                        path.object, path.object, rejected),
            path.getf(), 2.0f, "glspec21 2.5: a command that generates an error has no effect");
    };
    for (const float v : {0.5f, 0.999f}) {
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE, path.setf(v),
                                fmt::format("v = {}, {}", v, path.where), kErrorSource);
        keptAfter(fmt::format("Parameterf({})", v));
    }
    GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE, path.seti(0), path.where, kErrorSource);
    keptAfter("Parameteri(0)");
    GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE, path.setfv(-1.0f), path.where, kErrorSource);
    keptAfter("Parameterfv({-1.0})");
    GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE, path.setiv(-3), path.where, kErrorSource);
    keptAfter("Parameteriv({-3})");
    return rules.verdict(fmt::format(
        "{}Parameter{{f,i,fv,iv}} reject TEXTURE_MAX_ANISOTROPY below 1.0 with INVALID_VALUE and "
        "keep the value",
        path.object));
}

// One check on the parameter of one kind of object.
struct StateCase {
    enum class Check { RoundTrip, BelowOne } check;
    enum class Object { Texture, Sampler } object;

    bool onSampler() const { return object == Object::Sampler; }
    const char* entryPoint() const { return onSampler() ? "Sampler" : "Tex"; }
    std::string id() const {
        return fmt::format("aniso.state.{}_{}", onSampler() ? "sampler" : "texture",
                           check == Check::RoundTrip ? "round_trip" : "below_one");
    }
    std::string description() const {
        if (check == Check::BelowOne)
            return fmt::format(
                "{}Parameter{{f,i,fv,iv}}(TEXTURE_MAX_ANISOTROPY) below 1.0 give INVALID_VALUE and "
                "change nothing",
                entryPoint());
        return fmt::format(
            "{0}Parameter{{f,i,fv,iv}}(TEXTURE_MAX_ANISOTROPY) read back through "
            "Get{0}Parameter{{fv,iv}}{1}",
            entryPoint(), onSampler() ? "; a new sampler's value is 1.0" : "");
    }
    Requirements requirements() const { return onSampler() ? kAnisoWithSamplers : kAnyAniso; }
    // ES 1.1 has no sampler objects; the eight texture calls all exist there (es_full_spec_1.1
    // 3.7.5, 6.1.3). ES 3.0 and the core profile have both objects and every call, with the
    // names of the extension (ES) or of GL 4.6 / the extensions (core).
    std::vector<ClientApi> apis() const {
        std::vector<ClientApi> a = apisOf(!onSampler());
        for (ClientApi s : shaderApis()) a.push_back(s);
        return a;
    }
    Requirements requirements(ClientApi a) const { return isEs(a) ? kEsAniso : requirements(); }
};

using Check = StateCase::Check;
using Object = StateCase::Object;
constexpr StateCase kState[] = {{Check::RoundTrip, Object::Texture},
                                {Check::RoundTrip, Object::Sampler},
                                {Check::BelowOne, Object::Texture},
                                {Check::BelowOne, Object::Sampler}};

Verdict checkState(CaseContext& ctx, const StateCase& c) {
    const auto check = c.check == Check::RoundTrip ? roundTrip : belowOne;
    if (c.onSampler()) {
        gl::Sampler s(ctx.gl);
        return check(ctx.gl, samplerPath(ctx.gl, s.id()));
    }
    gl::Texture tex(ctx.gl);
    ctx.gl.BindTexture(GL_TEXTURE_2D, tex.id());
    return check(ctx.gl, texturePath(ctx.gl));
}

}  // namespace

void addState(Registry& r) {
    addRows(r, kState, checkState);
    addStateFixedPoint(r);
}

}  // namespace glassay::cases::aniso
