// Rules only OpenGL ES 1.1 has (ids gles1.cubemap.rules.*). OES_texture_cube_map 2.11.4 keeps
// REFLECTION_MAP_OES and NORMAL_MAP_OES only, set for S, T and R together through
// TEXTURE_GEN_STR_OES: OBJECT_LINEAR, EYE_LINEAR and SPHERE_MAP "are not supported", nor are the
// single coordinates and their TEXTURE_GEN_S/T/R/Q enables. The extension's Errors section lists
// only INVALID_VALUE for non-square faces; an enum a command does not accept is INVALID_ENUM by
// the general rule (es_full_spec_1.1 2.5), so that is what each rejection must raise, leaving
// the state as it was.
#include <fmt/format.h>

#include "cases/common/portable.hpp"
#include "cases/common/rules.hpp"
#include "cases/cubemap/requirements.hpp"
#include "harness/gl/enum_names.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::cubemap {

namespace {

constexpr const char* kTexgenSource = "OES_texture_cube_map 2.11.4; es_full_spec_1.1 2.5";

// The mode stays `expected` after a rejected call.
void expectMode(Rules& rules, const gl::Api& gl, GLenum expected, const std::string& after) {
    GLint got = 0;
    gl.GetTexGeniv(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE, &got);
    rules.expectEnum("glGetTexGenivOES(TEXTURE_GEN_STR_OES) after " + after, got, expected,
                     kTexgenSource);
}

// A texgen mode desktop has and ES 1.1 does not: INVALID_ENUM, the mode unchanged.
Verdict modeRejected(CaseContext& ctx, GLenum mode) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    texGenMode(gl, GL_NORMAL_MAP);
    GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                            gl.TexGeni(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE, GLint(mode)),
                            "mode = " + gl::enumName(mode), kTexgenSource);
    expectMode(rules, gl, GL_NORMAL_MAP, "the rejected " + gl::enumName(mode));
    return rules.verdict(fmt::format(
        "glTexGeniOES(TEXTURE_GEN_STR_OES, TEXTURE_GEN_MODE, {}) is INVALID_ENUM and leaves "
        "NORMAL_MAP_OES set",
        gl::enumName(mode)));
}

Verdict sphereMapRejected(CaseContext& ctx) {
    return modeRejected(ctx, GL_SPHERE_MAP);
}
Verdict eyeLinearRejected(CaseContext& ctx) {
    return modeRejected(ctx, GL_EYE_LINEAR);
}
Verdict objectLinearRejected(CaseContext& ctx) {
    return modeRejected(ctx, GL_OBJECT_LINEAR);
}

// S, T, R and Q are no coordinates of glTexGeniOES, nor TEXTURE_GEN_S/T/R/Q capabilities.
Verdict singleCoordinatesRejected(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    texGenMode(gl, GL_NORMAL_MAP);
    for (GLenum coord : {GL_S, GL_T, GL_R, GL_Q}) {
        rules.rule("texgen_coordinates_rejected",
                   "glTexGeniOES on GL_S, GL_T, GL_R or GL_Q is INVALID_ENUM and changes nothing");
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                                gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP),
                                "coord = " + gl::enumName(coord), kTexgenSource);
        rules.rule("texgen_enables_rejected", "Enable(TEXTURE_GEN_S/T/R/Q) is INVALID_ENUM");
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                                gl.Enable(GL_TEXTURE_GEN_S + (coord - GL_S)),
                                "coord = " + gl::enumName(coord), kTexgenSource);
    }
    rules.rule("texgen_coordinates_rejected");
    expectMode(rules, gl, GL_NORMAL_MAP, "glTexGeniOES on GL_S, GL_T, GL_R and GL_Q");
    return rules.verdict(
        "glTexGeniOES on GL_S, GL_T, GL_R, GL_Q and Enable(TEXTURE_GEN_S/T/R/Q) are "
        "INVALID_ENUM; only TEXTURE_GEN_STR_OES is a coordinate");
}

// The initial texgen mode is REFLECTION_MAP_OES (desktop's is EYE_LINEAR), texgen and cube
// mapping disabled (OES_texture_cube_map 2.11.4 and New State).
Verdict initialState(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "OES_texture_cube_map 2.11.4 and New State";
    GLint mode = 0;
    gl.GetTexGeniv(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE, &mode);
    rules.expectEnum("glGetTexGenivOES(TEXTURE_GEN_STR_OES, TEXTURE_GEN_MODE) in a new context",
                     mode, GL_REFLECTION_MAP, kSource);
    rules.expectTrue(!gl.IsEnabled(GL_TEXTURE_GEN_STR_OES),
                     "TEXTURE_GEN_STR_OES is enabled in a new context", kSource);
    rules.expectTrue(!gl.IsEnabled(GL_TEXTURE_CUBE_MAP),
                     "TEXTURE_CUBE_MAP_OES is enabled in a new context", kSource);
    rules.expectNoError("the queries", kSource);
    return rules.verdict(
        "TEXTURE_GEN_MODE_OES starts REFLECTION_MAP_OES, TEXTURE_GEN_STR_OES and "
        "TEXTURE_CUBE_MAP_OES disabled");
}

// The fixed-point form takes the mode as its enum value, not as 16.16 (es_full_spec_1.1 2.1.2:
// enumerated values are never converted).
Verdict fixedPointMode(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "OES_texture_cube_map 2.11.4; es_full_spec_1.1 2.1.2";
    // Three rules a driver can break apart: the setter accepts the enum, the fixed-point query
    // returns it, and the mode the setter stored is the one the integer query sees.
    for (GLenum mode : {GL_NORMAL_MAP, GL_REFLECTION_MAP}) {
        rules.rule("texgenx_accepted",
                   "glTexGenxOES takes NORMAL_MAP_OES and REFLECTION_MAP_OES "
                   "as enum values without error");
        GLASSAY_EXPECT_ERROR_AT(
            rules, GL_NO_ERROR,
            gl.TexGenxOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE, GLfixed(mode)),
            "mode = " + gl::enumName(mode), kSource);
        GLfixed fixed = 0;
        rules.rule("getxv_reads_mode",
                   "glGetTexGenxvOES returns the mode glTexGenxOES set, as its enum value");
        gl.GetTexGenxvOES(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE, &fixed);
        rules.expectEnum(fmt::format("glGetTexGenxvOES after glTexGenxOES({})", gl::enumName(mode)),
                         GLint(fixed), mode, kSource);
        rules.rule("texgenx_sets_mode", "glGetTexGenivOES sees the mode glTexGenxOES set");
        expectMode(rules, gl, mode, "glTexGenxOES(" + gl::enumName(mode) + ")");
    }
    return rules.verdict(
        "glTexGenxOES sets NORMAL_MAP_OES and REFLECTION_MAP_OES as enum values, read back alike "
        "by glGetTexGenxvOES and glGetTexGenivOES");
}

// CopyTexImage2D onto a face must be square like TexImage2D (OES_texture_cube_map 3.8.2).
Verdict copyMustBeSquare(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
    Rules rules(gl);
    constexpr const char* kSource = "OES_texture_cube_map 3.8.2";
    for (GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X; face <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
         ++face) {
        const std::string where = "face = " + gl::enumName(face);
        rules.rule("non_square_rejected",
                   "CopyTexImage2D of a non-square face image is INVALID_VALUE");
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE,
                                gl.CopyTexImage2D(face, 0, GL_RGBA, 0, 0, 16, 8, 0), where,
                                kSource);
        rules.rule("square_accepted", "CopyTexImage2D of a square face image is accepted");
        GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR,
                                gl.CopyTexImage2D(face, 0, GL_RGBA, 0, 0, 8, 8, 0), where, kSource);
    }
    return rules.verdict(
        "CopyTexImage2D on every face rejects 16x8 with INVALID_VALUE and accepts 8x8");
}

// ES 1.1 has TEXTURE_WRAP_S and _T only, REPEAT and CLAMP_TO_EDGE (plus MIRRORED_REPEAT where
// OES_texture_mirrored_repeat is), no border color (es_full_spec_1.1 3.7.5, table 3.13):
// desktop's TEXTURE_WRAP_R, CLAMP and CLAMP_TO_BORDER are INVALID_ENUM on a cube map.
Verdict desktopWrapsRejected(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
    Rules rules(gl);
    constexpr const char* kSource = "es_full_spec_1.1 3.7.5, table 3.13, and 2.5";
    rules.rule("wrap_r_rejected", "TEXTURE_WRAP_R is no parameter of ES 1.1: INVALID_ENUM");
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE),
                         kSource);
    rules.rule("desktop_wrap_modes_rejected",
               "CLAMP and CLAMP_TO_BORDER for TEXTURE_WRAP_S are "
               "INVALID_ENUM and leave it REPEAT");
    for (GLint wrap : {GL_CLAMP, GL_CLAMP_TO_BORDER})
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                                gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, wrap),
                                "wrap = " + gl::enumName(GLenum(wrap)), kSource);
    GLint s = 0;
    gl.GetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, &s);
    rules.expectEnum("GetTexParameteriv(TEXTURE_CUBE_MAP, TEXTURE_WRAP_S) after the rejected calls",
                     s, GL_REPEAT, kSource);
    return rules.verdict(
        "TEXTURE_WRAP_R, and CLAMP and CLAMP_TO_BORDER for TEXTURE_WRAP_S, are INVALID_ENUM on a "
        "cube map; TEXTURE_WRAP_S stays REPEAT");
}

struct EsRuleCase {
    const char* name;
    const char* what;
    Verdict (*check)(CaseContext&);

    std::string id() const { return std::string("cubemap.rules.") + name; }
    std::string description() const { return what; }
    Requirements requirements() const { return esCubeMaps(); }
    std::vector<ClientApi> apis() const { return {ClientApi::Gles1}; }
    Requirements requirements(ClientApi) const { return esCubeMaps(); }
};

constexpr EsRuleCase kEsRules[] = {
    {"sphere_map_rejected",
     "glTexGeniOES rejects SPHERE_MAP with INVALID_ENUM (ES 1.1 has no sphere maps)",
     sphereMapRejected},
    {"eye_linear_rejected", "glTexGeniOES rejects EYE_LINEAR with INVALID_ENUM", eyeLinearRejected},
    {"object_linear_rejected", "glTexGeniOES rejects OBJECT_LINEAR with INVALID_ENUM",
     objectLinearRejected},
    {"single_coordinates_rejected",
     "glTexGeniOES on GL_S/T/R/Q and Enable(TEXTURE_GEN_S/T/R/Q) are INVALID_ENUM",
     singleCoordinatesRejected},
    {"initial_state",
     "TEXTURE_GEN_MODE starts REFLECTION_MAP_OES; TEXTURE_GEN_STR_OES and TEXTURE_CUBE_MAP_OES "
     "start disabled",
     initialState},
    {"fixed_point_mode", "glTexGenxOES / glGetTexGenxvOES carry the texgen mode as an enum",
     fixedPointMode},
    {"copy_faces_must_be_square",
     "CopyTexImage2D on a cube face rejects width != height with INVALID_VALUE", copyMustBeSquare},
    {"desktop_wraps_rejected",
     "TEXTURE_WRAP_R, CLAMP and CLAMP_TO_BORDER are INVALID_ENUM on an ES 1.1 cube map",
     desktopWrapsRejected},
};

}  // namespace

void addRules(Registry& r) {
    addRows(r, kEsRules, [](CaseContext& ctx, const EsRuleCase& row) { return row.check(ctx); });
}

}  // namespace glassay::cases::cubemap
