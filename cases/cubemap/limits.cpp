// The GL limits and queries cube environment mapping depends on (ARB_texture_cube_map,
// NV_texgen_reflection, ARB_seamless_cube_map; glspec21 2.11.4 and 3.8.1).
#include <fmt/format.h>

#include "cases/common/portable.hpp"
#include "cases/common/rules.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/requirements.hpp"
#include "harness/gl/enum_names.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/spec_minimums.hpp"

namespace glassay::cases::cubemap {

namespace {

Verdict maxSize(CaseContext& ctx) {
    GLint size = 0;
    ctx.gl.GetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &size);
    const auto& m = reference::kMaxCubeMapTextureSize;
    // The same minimum on ES 1.1, MAX_CUBE_MAP_TEXTURE_SIZE_OES.
    return atLeast(
        m.name, size, m.minimum,
        ctx.gl.es() ? "OES_texture_cube_map, New Implementation Dependent State" : m.source);
}

// MAX_CUBE_MAP_TEXTURE_SIZE is a promise: a face that large can be specified. The proxy target
// asks without allocating six faces of it (glspec21 3.8.11, proxy state; ARB_texture_cube_map
// adds PROXY_TEXTURE_CUBE_MAP): a supported cube reads back its width, one that is not reads 0,
// without an error. Twice the maximum is never supported (3.8.1). At the maximum itself a driver
// may still lack the memory for six faces (OUT_OF_MEMORY may happen at any time, 2.5): that is
// a warning, not a failure, after trying the largest and the smallest internal format.
Verdict maxSizeFaceDefinable(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    GLint max = 0;
    gl.GetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &max);
    const auto& m = reference::kMaxCubeMapTextureSize;
    rules.expectTrue(max >= m.minimum,
                     fmt::format("{} is {}, below the minimum {}", m.name, max, m.minimum),
                     m.source);
    constexpr const char* kSource = "glspec21 3.8.11 (proxy state), 3.8.1; ARB_texture_cube_map";
    auto proxyWidth = [&](GLint size, GLint format) {
        GLASSAY_EXPECT_ERROR_AT(
            rules, GL_NO_ERROR,
            gl.TexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, format, size, size, 0, GL_RGBA,
                          GL_UNSIGNED_BYTE, nullptr),
            fmt::format("size = {}, format = {}", size, gl::enumName(GLenum(format))), kSource);
        GLint width = -1;
        gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &width);
        return width;
    };
    std::string acceptedAs;
    for (GLint format : {GL_RGBA8, GL_ALPHA8})
        if (max > 0 && acceptedAs.empty() && proxyWidth(max, format) == max)
            acceptedAs = gl::enumName(GLenum(format));
    GLint largest = 0;  // the largest power-of-two-step size the proxy accepts in RGBA8
    for (GLint size = max; size >= 1 && largest == 0; size /= 2)
        if (proxyWidth(size, GL_RGBA8) == size) largest = size;
    if (max > 0 && max <= (1 << 29)) {
        const GLint w = proxyWidth(2 * max, GL_RGBA8);
        rules.expectTrue(w == 0,
                         fmt::format("a {0}x{0} face, twice MAX_CUBE_MAP_TEXTURE_SIZE, is accepted "
                                     "by the proxy (TEXTURE_WIDTH {1}, not 0)",
                                     2 * max, w),
                         kSource);
    }
    Verdict v = rules.verdict(fmt::format(
        "MAX_CUBE_MAP_TEXTURE_SIZE = {} (minimum {}): the proxy accepts a cube of that size ({}) "
        "and refuses one twice as large",
        max, m.minimum, acceptedAs));
    if (v.status == Status::Pass && acceptedAs.empty())
        v = Verdict::warn(fmt::format(
            "MAX_CUBE_MAP_TEXTURE_SIZE is {0}, but the proxy refuses a {0}x{0} cube in RGBA8 and "
            "in ALPHA8 (six faces of {1} MiB at one byte per texel); the largest it accepts is "
            "{2}x{2}: allowed for lack of memory (glspec21 2.5, OUT_OF_MEMORY), but a size that "
            "can never be specified is not a useful maximum; glspec21 3.8.11",
            max, (double(max) * max) / (1 << 20), largest));
    v.metrics["max_cube_map_texture_size"] = max;
    v.metrics["largest_rgba8_cube_accepted"] = largest;
    if (!acceptedAs.empty()) v.info["max_size_accepted_as"] = acceptedAs;
    return v;
}

// Cube faces are square: a face of another shape is an error, not a texture.
Verdict facesMustBeSquare(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
    Rules rules(gl);
    const std::vector<unsigned char> texels(16 * 8 * 4, 0x80);
    const char* source = gl.es() ? "OES_texture_cube_map, Errors and 3.8.1"
                                 : "ARB_texture_cube_map, Errors; glspec21 3.8.1";
    for (GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X; face <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
         ++face) {
        const std::string where = "face = " + gl::enumName(face);
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_VALUE,
                                gl.TexImage2D(face, 0, rgbaFormat(gl), 16, 8, 0, GL_RGBA,
                                              GL_UNSIGNED_BYTE, texels.data()),
                                where, source);
        GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR,
                                gl.TexImage2D(face, 0, rgbaFormat(gl), 8, 8, 0, GL_RGBA,
                                              GL_UNSIGNED_BYTE, texels.data()),
                                where, gl.es() ? "OES_texture_cube_map 3.8.1" : "glspec21 3.8.1");
    }
    return rules.verdict("every face rejects a 16x8 image with INVALID_VALUE and accepts 8x8");
}

// ES 1.1 sets S, T and R together, through TEXTURE_GEN_STR_OES (OES_texture_cube_map 2.11.4);
// what it rejects is the rules group's (rules.cpp).
Verdict texgenModesEs(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "OES_texture_cube_map 2.11.4 and New State";
    for (GLenum mode : {GL_REFLECTION_MAP, GL_NORMAL_MAP}) {
        GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR, texGenMode(gl, GLint(mode)),
                                "coord = TEXTURE_GEN_STR_OES, mode = " + gl::enumName(mode),
                                kSource);
        GLint got = 0;
        gl.GetTexGeniv(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE, &got);
        rules.expectEnum(fmt::format("glGetTexGenivOES(TEXTURE_GEN_STR_OES) after "
                                     "glTexGeniOES(TEXTURE_GEN_STR_OES, TEXTURE_GEN_MODE, {})",
                                     gl::enumName(mode)),
                         got, mode, kSource);
    }
    return rules.verdict(
        "REFLECTION_MAP_OES and NORMAL_MAP_OES accepted for TEXTURE_GEN_STR_OES and read back");
}

// REFLECTION_MAP and NORMAL_MAP generate s, t and r; they are an error for q, as SPHERE_MAP is
// for r.
Verdict texgenModes(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    if (gl.es()) return texgenModesEs(ctx);
    Rules rules(gl);
    constexpr const char* kSource = "ARB_texture_cube_map 2.10.4 and Errors; glspec21 2.11.4";
    for (GLenum mode : {GL_REFLECTION_MAP, GL_NORMAL_MAP}) {
        for (GLenum coord : {GL_S, GL_T, GL_R}) {
            const std::string where =
                fmt::format("coord = {}, mode = {}", gl::enumName(coord), gl::enumName(mode));
            GLASSAY_EXPECT_ERROR_AT(rules, GL_NO_ERROR,
                                    gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, GLint(mode)), where,
                                    kSource);
            GLint got = 0;
            gl.GetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &got);
            // The query's name in messages stays as it always read.
            rules.expectEnum(fmt::format("GetTexGeniv after TexGeni({}, TEXTURE_GEN_MODE, {})",
                                         gl::enumName(coord), gl::enumName(mode)),
                             got, mode, kSource);
        }
        GLASSAY_EXPECT_ERROR_AT(rules, GL_INVALID_ENUM,
                                gl.TexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GLint(mode)),
                                "mode = " + gl::enumName(mode), kSource);
    }
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.TexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP), "glspec21 2.11.4");
    return rules.verdict("REFLECTION_MAP and NORMAL_MAP accepted for S, T, R and rejected for Q");
}

// Seamless filtering is global state, off until enabled.
Verdict seamlessToggle(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    Rules rules(gl);
    constexpr const char* kSource = "ARB_seamless_cube_map, New State (initial FALSE)";
    auto expectSeamless = [&](GLboolean enabled, const char* broken) {
        rules.expectTrue(gl.IsEnabled(GL_TEXTURE_CUBE_MAP_SEAMLESS) == enabled, broken, kSource);
    };
    expectSeamless(GL_FALSE, "TEXTURE_CUBE_MAP_SEAMLESS is enabled in a new context");
    GLASSAY_EXPECT_NO_ERROR(rules, gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS), kSource);
    expectSeamless(GL_TRUE, "IsEnabled(TEXTURE_CUBE_MAP_SEAMLESS) is FALSE after Enable");
    gl.Disable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    expectSeamless(GL_FALSE, "IsEnabled(TEXTURE_CUBE_MAP_SEAMLESS) is TRUE after Disable");
    return rules.verdict("TEXTURE_CUBE_MAP_SEAMLESS starts FALSE and follows Enable/Disable");
}

// One row per limit or query: the checks differ, so each row names its own.
struct LimitCase {
    const char* name;
    const char* what;
    Requirements (*needs)();
    Verdict (*check)(CaseContext&);
    Requirements (*esNeeds)() = nullptr;  // null: desktop-only

    std::string id() const { return std::string("cubemap.limits.") + name; }
    std::string description() const { return what; }
    Requirements requirements() const { return needs(); }
    std::vector<ClientApi> apis() const { return apisOf(esNeeds != nullptr); }
    Requirements requirements(ClientApi a) const {
        return a == ClientApi::Gl ? needs() : esNeeds();
    }
};

constexpr LimitCase kLimits[] = {
    {"max_texture_size", "MAX_CUBE_MAP_TEXTURE_SIZE is at least 16", cubeMaps, maxSize, esCubeMaps},
    // ES 1.1 has no proxy textures and no GetTexLevelParameter (es_full_spec_1.1 3.7.1, 6.1.3):
    // desktop-only.
    {"max_size_face_definable",
     "A face of MAX_CUBE_MAP_TEXTURE_SIZE is accepted (proxy), one twice as large refused",
     cubeMaps, maxSizeFaceDefinable},
    {"faces_must_be_square", "TexImage2D on a cube face rejects width != height with INVALID_VALUE",
     cubeMaps, facesMustBeSquare, esCubeMaps},
    // Texgen is fixed-function: a core profile has none of it.
    {"texgen_modes",
     "REFLECTION_MAP and NORMAL_MAP texgen are accepted for S, T, R and rejected for Q",
     reflectionTexgen, texgenModes, esCubeMaps},
    // ES 1.1 has no seamless switch: desktop-only.
    {"seamless_toggle", "TEXTURE_CUBE_MAP_SEAMLESS starts disabled and follows Enable/Disable",
     seamlessSwitch, seamlessToggle},
};

}  // namespace

void addLimits(Registry& r) {
    addRows(r, kLimits, [](CaseContext& ctx, const LimitCase& row) { return row.check(ctx); });
}

}  // namespace glassay::cases::cubemap
