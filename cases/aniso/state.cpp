// TEXTURE_MAX_ANISOTROPY as state: every entry point sets it, both queries read it back, values
// below 1.0 are errors, on texture objects and on sampler objects alike
// (EXT_texture_filter_anisotropic 3.8.5, Errors, New State and issue 1;
// ARB_texture_filter_anisotropic 8.10, New State).
#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "cases/all_cases.hpp"
#include "cases/aniso/requirements.hpp"
#include "cases/common/rules.hpp"
#include "harness/gl/objects.hpp"
#include "reference/spec_minimums.hpp"

namespace glassay::cases {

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

void expectBoth(Rules& rules, const ParameterPath& p, const std::string& after, float wanted) {
    rules.expectFloat(
        fmt::format("Get{}Parameterfv(TEXTURE_MAX_ANISOTROPY) after {}", p.object, after), p.getf(),
        wanted, p.source);
    rules.expectInt(
        fmt::format("Get{}Parameteriv(TEXTURE_MAX_ANISOTROPY) after {}", p.object, after), p.geti(),
        static_cast<GLint>(std::lround(wanted)), kConversionSource);
}

// Each entry point in turn changes the value; every value is at most 2.0, the least maximum any
// implementation has, so none may be clamped. Above the maximum, the stored value may be the one
// set or the maximum ("implementations are free to clamp", Overview): reported, not judged.
Verdict roundTrip(const gl::Api& gl, const ParameterPath& p) {
    Rules rules(gl);
    rules.expectFloat(fmt::format("Get{}Parameterfv(TEXTURE_MAX_ANISOTROPY) initially", p.object),
                      p.getf(), reference::kInitialMaxAnisotropy, p.source);
    p.setf(1.75f);
    rules.expectNoError(fmt::format("{}Parameterf(TEXTURE_MAX_ANISOTROPY, 1.75)", p.object),
                        p.source);
    expectBoth(rules, p, fmt::format("{}Parameterf(1.75)", p.object), 1.75f);
    p.seti(2);
    rules.expectNoError(fmt::format("{}Parameteri(TEXTURE_MAX_ANISOTROPY, 2)", p.object), p.source);
    expectBoth(rules, p, fmt::format("{}Parameteri(2)", p.object), 2.0f);
    p.setfv(1.25f);
    rules.expectNoError(fmt::format("{}Parameterfv(TEXTURE_MAX_ANISOTROPY, {{1.25}})", p.object),
                        p.source);
    expectBoth(rules, p, fmt::format("{}Parameterfv({{1.25}})", p.object), 1.25f);
    p.setiv(2);
    rules.expectNoError(fmt::format("{}Parameteriv(TEXTURE_MAX_ANISOTROPY, {{2}})", p.object),
                        p.source);
    expectBoth(rules, p, fmt::format("{}Parameteriv({{2}})", p.object), 2.0f);

    const float max = maxAnisotropy(gl);
    const float above = max + 3.5f;
    p.setf(above);
    rules.expectNoError(fmt::format("{}Parameterf(TEXTURE_MAX_ANISOTROPY, {}) above the maximum {}",
                                    p.object, above, max),
                        p.source);
    const float stored = p.getf();
    rules.expectTrue(
        stored == above || stored == max,
        fmt::format("Get{}Parameterfv(TEXTURE_MAX_ANISOTROPY) after setting {} above "
                    "the maximum {} returned {}, neither the value set nor the maximum",
                    p.object, above, max, stored),
        p.source);
    Verdict v = rules.verdict(fmt::format(
        "{}Parameter{{f,i,fv,iv}} set TEXTURE_MAX_ANISOTROPY and Get{}Parameter{{fv,iv}} read "
        "it back",
        p.object, p.object));
    v.info["value above the maximum"] =
        stored == above ? "stored as set (clamped when filtering)" : "clamped to the maximum";
    v.metrics["max_texture_max_anisotropy"] = max;
    return v;
}

// Every entry point rejects a value below 1.0 and leaves the value set before (2.0) alone.
Verdict belowOne(const gl::Api& gl, const ParameterPath& p) {
    Rules rules(gl);
    p.seti(2);
    rules.expectNoError(fmt::format("{}Parameteri(TEXTURE_MAX_ANISOTROPY, 2)", p.object), p.source);
    struct Attempt {
        std::string call;
        std::function<void()> run;
    };
    const Attempt attempts[] = {
        {fmt::format("{}Parameterf(TEXTURE_MAX_ANISOTROPY, 0.5)", p.object), [&] { p.setf(0.5f); }},
        {fmt::format("{}Parameterf(TEXTURE_MAX_ANISOTROPY, 0.999)", p.object),
         [&] { p.setf(0.999f); }},
        {fmt::format("{}Parameteri(TEXTURE_MAX_ANISOTROPY, 0)", p.object), [&] { p.seti(0); }},
        {fmt::format("{}Parameterfv(TEXTURE_MAX_ANISOTROPY, {{-1.0}})", p.object),
         [&] { p.setfv(-1.0f); }},
        {fmt::format("{}Parameteriv(TEXTURE_MAX_ANISOTROPY, {{-3}})", p.object),
         [&] { p.setiv(-3); }},
    };
    for (const Attempt& a : attempts) {
        a.run();
        rules.expectError(GL_INVALID_VALUE, a.call, kErrorSource);
        rules.expectFloat(fmt::format("Get{}Parameterfv(TEXTURE_MAX_ANISOTROPY) after the "
                                      "rejected {}",
                                      p.object, a.call),
                          p.getf(), 2.0f,
                          "glspec21 2.5: a command that generates an error has no effect");
    }
    return rules.verdict(fmt::format(
        "{}Parameter{{f,i,fv,iv}} reject TEXTURE_MAX_ANISOTROPY below 1.0 with INVALID_VALUE and "
        "keep the value",
        p.object));
}

Verdict textureRoundTrip(CaseContext& ctx) {
    gl::Texture tex(ctx.gl);
    ctx.gl.BindTexture(GL_TEXTURE_2D, tex.id());
    return roundTrip(ctx.gl, texturePath(ctx.gl));
}

Verdict samplerRoundTrip(CaseContext& ctx) {
    gl::Sampler s(ctx.gl);
    return roundTrip(ctx.gl, samplerPath(ctx.gl, s.id()));
}

Verdict textureBelowOne(CaseContext& ctx) {
    gl::Texture tex(ctx.gl);
    ctx.gl.BindTexture(GL_TEXTURE_2D, tex.id());
    return belowOne(ctx.gl, texturePath(ctx.gl));
}

Verdict samplerBelowOne(CaseContext& ctx) {
    gl::Sampler s(ctx.gl);
    return belowOne(ctx.gl, samplerPath(ctx.gl, s.id()));
}

}  // namespace

void addAnisoState(Registry& r) {
    using namespace aniso;
    r.add({"aniso.state.texture_round_trip",
           "TexParameter{f,i,fv,iv}(TEXTURE_MAX_ANISOTROPY) read back through "
           "GetTexParameter{fv,iv}",
           kAnyAniso},
          textureRoundTrip);
    r.add({"aniso.state.sampler_round_trip",
           "SamplerParameter{f,i,fv,iv}(TEXTURE_MAX_ANISOTROPY) read back through "
           "GetSamplerParameter{fv,iv}; a new sampler's value is 1.0",
           kAnisoWithSamplers},
          samplerRoundTrip);
    r.add({"aniso.state.texture_below_one",
           "TexParameter{f,i,fv,iv}(TEXTURE_MAX_ANISOTROPY) below 1.0 give INVALID_VALUE and "
           "change nothing",
           kAnyAniso},
          textureBelowOne);
    r.add({"aniso.state.sampler_below_one",
           "SamplerParameter{f,i,fv,iv}(TEXTURE_MAX_ANISOTROPY) below 1.0 give INVALID_VALUE and "
           "change nothing",
           kAnisoWithSamplers},
          samplerBelowOne);
}

}  // namespace glassay::cases
