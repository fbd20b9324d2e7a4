// Faults that imitate dot3 driver bugs: each must fail at least one dot3 case and no case of
// another feature.
//
// A driver bug in the texture environment lives where the GL state is translated into the
// fragment pipeline at draw time: the state queries still return what the application set, only
// the pixels are wrong. The faults imitate exactly that: around glDrawArrays / glDrawElements
// they read every fixed-function unit's environment, hand the driver a mistranslated one for the
// draw, and put the application's state back afterwards. Only units in TEXTURE_ENV_MODE COMBINE
// are touched, so fixed-function modes other features use keep working.
#include <array>
#include <string>

#include "fault_effects.hpp"
#include "fault_registry.hpp"
#include "faults_dot3.hpp"

namespace glassay::fault_injector {

namespace {

using dot3::calls;
using dot3::GlCalls;
using dot3::kMaxUnits;

// One unit's COMBINE state, as GetTexEnv returns it.
struct Env {
    GLint mode = 0, rgb = 0, alpha = 0;
    std::array<GLint, 3> srcRgb{}, srcAlpha{}, opRgb{}, opAlpha{};
    GLfloat rgbScale = 1, alphaScale = 1;
    std::array<GLfloat, 4> color{};
    bool operator==(const Env&) const = default;
};

constexpr GLenum kSrcRgb[] = {GL_SRC0_RGB, GL_SRC1_RGB, GL_SRC2_RGB};
constexpr GLenum kSrcAlpha[] = {GL_SRC0_ALPHA, GL_SRC1_ALPHA, GL_SRC2_ALPHA};
constexpr GLenum kOpRgb[] = {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
constexpr GLenum kOpAlpha[] = {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};

// How a fault mistranslates one unit's environment (unit index given), and whether it also turns
// smooth shading flat for the draw.
using Mistranslate = void (*)(Env& env, int unit);

Env readEnv(const GlCalls& gl) {
    Env e;
    gl.getTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &e.mode);
    if (e.mode != GL_COMBINE) return e;
    gl.getTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &e.rgb);
    gl.getTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, &e.alpha);
    for (int i = 0; i < 3; ++i) {
        gl.getTexEnviv(GL_TEXTURE_ENV, kSrcRgb[i], &e.srcRgb[i]);
        gl.getTexEnviv(GL_TEXTURE_ENV, kSrcAlpha[i], &e.srcAlpha[i]);
        gl.getTexEnviv(GL_TEXTURE_ENV, kOpRgb[i], &e.opRgb[i]);
        gl.getTexEnviv(GL_TEXTURE_ENV, kOpAlpha[i], &e.opAlpha[i]);
    }
    gl.getTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &e.rgbScale);
    gl.getTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &e.alphaScale);
    gl.getTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, e.color.data());
    return e;
}

void writeEnv(const GlCalls& gl, const Env& e) {
    gl.texEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, e.rgb);
    gl.texEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, e.alpha);
    for (int i = 0; i < 3; ++i) {
        gl.texEnvi(GL_TEXTURE_ENV, kSrcRgb[i], e.srcRgb[i]);
        gl.texEnvi(GL_TEXTURE_ENV, kSrcAlpha[i], e.srcAlpha[i]);
        gl.texEnvi(GL_TEXTURE_ENV, kOpRgb[i], e.opRgb[i]);
        gl.texEnvi(GL_TEXTURE_ENV, kOpAlpha[i], e.opAlpha[i]);
    }
    gl.texEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, e.rgbScale);
    gl.texEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, e.alphaScale);
    gl.texEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, e.color.data());
}

bool readsPrimaryColor(const Env& e) {
    for (int i = 0; i < 3; ++i)
        if (e.srcRgb[i] == GL_PRIMARY_COLOR || e.srcAlpha[i] == GL_PRIMARY_COLOR) return true;
    return false;
}

// The draw with every COMBINE unit mistranslated by `fix` (and, with `flatPrimary`, flat shading
// while a COMBINE unit reads the primary color), the application's state restored afterwards.
template <class E, class... A>
void mistranslatedDraw(const Next<E>& next, Mistranslate fix, bool flatPrimary, A... args) {
    const GlCalls gl = calls(next);
    if (!gl.ok()) return next(args...);
    GLint active = GL_TEXTURE0, units = 1, shade = GL_SMOOTH;
    gl.getIntegerv(GL_ACTIVE_TEXTURE, &active);
    gl.getIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    gl.getIntegerv(GL_SHADE_MODEL, &shade);
    units = units < kMaxUnits ? units : kMaxUnits;
    std::array<Env, kMaxUnits> saved{};
    std::array<bool, kMaxUnits> changed{};
    bool primary = false;
    for (int u = 0; u < units; ++u) {
        gl.activeTexture(GL_TEXTURE0 + u);
        saved[u] = readEnv(gl);
        if (saved[u].mode != GL_COMBINE) continue;
        primary = primary || readsPrimaryColor(saved[u]);
        Env wrong = saved[u];
        if (fix) fix(wrong, u);
        if (!(wrong == saved[u])) {
            writeEnv(gl, wrong);
            changed[u] = true;
        }
    }
    const bool flatten = flatPrimary && primary && shade == GL_SMOOTH;
    if (flatten) gl.shadeModel(GL_FLAT);
    next(args...);
    if (flatten) gl.shadeModel(GL_SMOOTH);
    for (int u = 0; u < units; ++u) {
        if (!changed[u]) continue;
        gl.activeTexture(GL_TEXTURE0 + u);
        writeEnv(gl, saved[u]);
    }
    gl.activeTexture(static_cast<GLenum>(active));
}

bool isDot3(GLint f) {
    return f == GL_DOT3_RGB || f == GL_DOT3_RGBA || f == GL_DOT3_RGB_EXT || f == GL_DOT3_RGBA_EXT;
}

// ---- The mistranslations -------------------------------------------------------------------

void dot3AsModulate(Env& e, int) {
    if (isDot3(e.rgb)) e.rgb = GL_MODULATE;
}
void arbDot3Unscaled(Env& e, int) {
    if (e.rgb == GL_DOT3_RGB || e.rgb == GL_DOT3_RGBA) e.rgbScale = 1;
    if (e.rgb == GL_DOT3_RGBA) e.alphaScale = 1;
}
void extDot3Scaled(Env& e, int) {
    if (e.rgb == GL_DOT3_RGB_EXT) e.rgb = GL_DOT3_RGB;
    if (e.rgb == GL_DOT3_RGBA_EXT) e.rgb = GL_DOT3_RGBA;
}
void dot3RgbaKeepsCombineAlpha(Env& e, int) {
    if (e.rgb == GL_DOT3_RGBA) e.rgb = GL_DOT3_RGB;
    if (e.rgb == GL_DOT3_RGBA_EXT) e.rgb = GL_DOT3_RGB_EXT;
}
void oneMinusColorAsColor(Env& e, int) {
    for (auto& op : e.opRgb)
        if (op == GL_ONE_MINUS_SRC_COLOR) op = GL_SRC_COLOR;
}
void srcAlphaOperandAsColor(Env& e, int) {
    for (auto& op : e.opRgb)
        if (op == GL_SRC_ALPHA) op = GL_SRC_COLOR;
}
void alphaOneMinusIgnored(Env& e, int) {
    for (auto& op : e.opAlpha)
        if (op == GL_ONE_MINUS_SRC_ALPHA) op = GL_SRC_ALPHA;
}
void crossbarReadsCurrentUnit(Env& e, int) {
    for (auto* srcs : {&e.srcRgb, &e.srcAlpha})
        for (auto& s : *srcs)
            if (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + kMaxUnits) s = GL_TEXTURE;
}
void previousIsPrimary(Env& e, int unit) {
    if (unit == 0) return;
    for (auto* srcs : {&e.srcRgb, &e.srcAlpha})
        for (auto& s : *srcs)
            if (s == GL_PREVIOUS) s = GL_PRIMARY_COLOR;
}
void previousOnUnit0ReadsTexture(Env& e, int unit) {
    if (unit != 0) return;
    for (auto* srcs : {&e.srcRgb, &e.srcAlpha})
        for (auto& s : *srcs)
            if (s == GL_PREVIOUS) s = GL_TEXTURE;
}
void constantColorLost(Env& e, int) {
    e.color = {0, 0, 0, 0};
}
void addSignedUnbiased(Env& e, int) {
    if (e.rgb == GL_ADD_SIGNED) e.rgb = GL_ADD;
    if (e.alpha == GL_ADD_SIGNED) e.alpha = GL_ADD;
}
void addBiased(Env& e, int) {
    if (e.rgb == GL_ADD) e.rgb = GL_ADD_SIGNED;
    if (e.alpha == GL_ADD) e.alpha = GL_ADD_SIGNED;
}
void swapArgs01(std::array<GLint, 3>& src, std::array<GLint, 3>& op) {
    std::swap(src[0], src[1]);
    std::swap(op[0], op[1]);
}
void subtractReversed(Env& e, int) {
    if (e.rgb == GL_SUBTRACT) swapArgs01(e.srcRgb, e.opRgb);
    if (e.alpha == GL_SUBTRACT) swapArgs01(e.srcAlpha, e.opAlpha);
}
GLint flipped(GLint op) {
    switch (op) {
        case GL_SRC_COLOR:
            return GL_ONE_MINUS_SRC_COLOR;
        case GL_ONE_MINUS_SRC_COLOR:
            return GL_SRC_COLOR;
        case GL_SRC_ALPHA:
            return GL_ONE_MINUS_SRC_ALPHA;
        default:
            return GL_SRC_ALPHA;
    }
}
void interpolateWeightInverted(Env& e, int) {
    if (e.rgb == GL_INTERPOLATE) e.opRgb[2] = flipped(e.opRgb[2]);
    if (e.alpha == GL_INTERPOLATE) e.opAlpha[2] = flipped(e.opAlpha[2]);
}
void replaceReadsArg1(Env& e, int) {
    if (e.rgb == GL_REPLACE) swapArgs01(e.srcRgb, e.opRgb);
}
void modulateIgnoresArg1(Env& e, int) {
    if (e.rgb == GL_MODULATE) e.rgb = GL_REPLACE;
    if (e.alpha == GL_MODULATE) e.alpha = GL_REPLACE;
}
void rgbScaleIgnored(Env& e, int) {
    if (!isDot3(e.rgb)) e.rgbScale = 1;
}
void alphaScaleIgnored(Env& e, int) {
    e.alphaScale = 1;
}

// One hook pair (glDrawArrays, glDrawElements) per mistranslation.
template <Mistranslate Fix, bool Flat>
void drawArrays(Next<ep::glDrawArrays> next, GLenum mode, GLint first, GLsizei count) {
    mistranslatedDraw(next, Fix, Flat, mode, first, count);
}
template <Mistranslate Fix, bool Flat>
void drawElements(Next<ep::glDrawElements> next, GLenum mode, GLsizei count, GLenum type,
                  const void* indices) {
    mistranslatedDraw(next, Fix, Flat, mode, count, type, indices);
}

template <Mistranslate Fix, bool Flat = false>
std::span<const Hook> drawHooks() {
    static const Hook hooks[] = {hook<ep::glDrawArrays>(&drawArrays<Fix, Flat>),
                                 hook<ep::glDrawElements>(&drawElements<Fix, Flat>)};
    return hooks;
}

// ---- The fixed-point entry points (OpenGL ES 1.1) ----------------------------------------------
//
// A driver whose glTexEnvx / glTexEnvxv convert the numeric parameters as integers instead of
// 16.16 (es_full_spec_1.1 2.1.2: a fixed argument means value / 2^16): RGB_SCALE 0x20000 arrives
// as 131072.0 (rejected, so the scale stays as it was), TEXTURE_ENV_COLOR as values far above 1
// (clamped to 1). Symbolic constants are unscaled either way (2.3) and pass through untouched.
bool numericEnvParameter(GLenum pname) {
    return pname == GL_RGB_SCALE || pname == GL_ALPHA_SCALE || pname == GL_TEXTURE_ENV_COLOR;
}

void texEnvxAsInteger(Next<ep::glTexEnvx> next, GLenum target, GLenum pname, GLfixed param) {
    const auto texEnvf = next.real<ep::glTexEnvf>();
    if (!texEnvf || !numericEnvParameter(pname)) return next(target, pname, param);
    texEnvf(target, pname, static_cast<GLfloat>(param));
}

void texEnvxvAsInteger(Next<ep::glTexEnvxv> next, GLenum target, GLenum pname,
                       const GLfixed* params) {
    const auto texEnvfv = next.real<ep::glTexEnvfv>();
    if (!texEnvfv || !params || !numericEnvParameter(pname)) return next(target, pname, params);
    const int n = pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
    GLfloat asFloat[4] = {};
    for (int i = 0; i < n; ++i) asFloat[i] = static_cast<GLfloat>(params[i]);
    texEnvfv(target, pname, asFloat);
}

std::span<const Hook> texEnvxAsIntegerHooks() {
    static const Hook hooks[] = {hook<ep::glTexEnvx>(&texEnvxAsInteger),
                                 hook<ep::glTexEnvxv>(&texEnvxvAsInteger)};
    return hooks;
}

}  // namespace

std::span<const Fault> dot3_faults() {
    static const Fault faults[] = {
        {"dot3-as-modulate",
         "COMBINE_RGB DOT3_RGB/DOT3_RGBA (ARB and EXT) is computed as MODULATE: the combiner has "
         "no DOT3 arm and falls back to the default function",
         drawHooks<&dot3AsModulate>()},
        {"dot3-arb-unscaled",
         "ARB DOT3_RGB/DOT3_RGBA results are not multiplied by RGB_SCALE/ALPHA_SCALE (the EXT rule "
         "applied to the ARB tokens)",
         drawHooks<&arbDot3Unscaled>()},
        {"dot3-ext-scaled",
         "DOT3_RGB_EXT/DOT3_RGBA_EXT are treated as aliases of the ARB tokens, so RGB_SCALE and "
         "ALPHA_SCALE multiply the EXT dot product",
         drawHooks<&extDot3Scaled>()},
        {"dot3-rgba-keeps-combine-alpha",
         "DOT3_RGBA (ARB and EXT) writes the dot product to RGB only; alpha comes from "
         "COMBINE_ALPHA as for DOT3_RGB",
         drawHooks<&dot3RgbaKeepsCombineAlpha>()},
        {"operand-one-minus-color-as-color",
         "OPERANDn_RGB ONE_MINUS_SRC_COLOR is evaluated as SRC_COLOR (the 1 - x is lost)",
         drawHooks<&oneMinusColorAsColor>()},
        {"operand-src-alpha-as-color",
         "OPERANDn_RGB SRC_ALPHA reads the source's RGB instead of replicating its alpha",
         drawHooks<&srcAlphaOperandAsColor>()},
        {"operand-alpha-one-minus-ignored",
         "OPERANDn_ALPHA ONE_MINUS_SRC_ALPHA is evaluated as SRC_ALPHA",
         drawHooks<&alphaOneMinusIgnored>()},
        {"crossbar-reads-current-unit",
         "crossbar source TEXTUREn reads the current unit's texture instead of unit n's",
         drawHooks<&crossbarReadsCurrentUnit>()},
        {"previous-is-primary-color",
         "source PREVIOUS on units above 0 reads the primary color instead of the previous "
         "environment's result",
         drawHooks<&previousIsPrimary>()},
        {"previous-on-unit0-reads-texture",
         "source PREVIOUS on texture unit 0 reads unit 0's texture instead of the primary color "
         "(3.8.13: unit 0's previous is the fragment's primary color)",
         drawHooks<&previousOnUnit0ReadsTexture>()},
        {"constant-color-lost",
         "TEXTURE_ENV_COLOR never reaches the combiner: source CONSTANT reads (0, 0, 0, 0)",
         drawHooks<&constantColorLost>()},
        {"add-signed-unbiased", "ADD_SIGNED is computed without its -0.5 bias (as ADD)",
         drawHooks<&addSignedUnbiased>()},
        {"add-biased", "COMBINE ADD subtracts 0.5 (computed as ADD_SIGNED)",
         drawHooks<&addBiased>()},
        {"subtract-reversed", "SUBTRACT computes Arg1 - Arg0", drawHooks<&subtractReversed>()},
        {"interpolate-weight-inverted", "INTERPOLATE weighs Arg0 with 1 - Arg2 and Arg1 with Arg2",
         drawHooks<&interpolateWeightInverted>()},
        {"replace-reads-arg1", "COMBINE_RGB REPLACE passes Arg1 instead of Arg0",
         drawHooks<&replaceReadsArg1>()},
        {"modulate-ignores-arg1", "COMBINE MODULATE passes Arg0 (as REPLACE)",
         drawHooks<&modulateIgnoresArg1>()},
        {"rgb-scale-ignored", "RGB_SCALE is ignored for the non-DOT3 combiner functions",
         drawHooks<&rgbScaleIgnored>()},
        {"alpha-scale-ignored", "ALPHA_SCALE is ignored for every COMBINE environment",
         drawHooks<&alphaScaleIgnored>()},
        {"combine-primary-color-flat",
         "with a COMBINE environment reading PRIMARY_COLOR, the color is not interpolated: "
         "smooth shading draws as flat",
         drawHooks<nullptr, true>()},
        {"flat-shading-first-vertex",
         "with ShadeModel(FLAT) an independent triangle takes its first vertex's color instead "
         "of its third's (table 2.12), for COMBINE draws",
         dot3::flatFirstVertexHooks()},
        {"texenvx-as-integer",
         "glTexEnvx/glTexEnvxv (OpenGL ES 1.1) convert RGB_SCALE, ALPHA_SCALE and "
         "TEXTURE_ENV_COLOR as integers instead of 16.16 fixed point (no division by 2^16)",
         texEnvxAsIntegerHooks()},
        {"color-screen-linear",
         "under a perspective projection colors interpolate linearly in window coordinates "
         "(texture coordinates stay perspective-correct), for COMBINE draws",
         dot3::colorScreenLinearHooks()},
    };
    return faults;
}

}  // namespace glassay::fault_injector
