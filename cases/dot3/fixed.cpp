// The group gles1.dot3.fixed: the two-stage DOT3 pipeline with its environments set through ES
// 1.1's fixed-point entry points, glTexEnvx / glTexEnvxv, instead of the float ones every other
// case uses. Stage 0 is DOT3(TEXTURE normal map, CONSTANT light vector) with the row's RGB_SCALE
// and ALPHA_SCALE, stage 1 MODULATE(TEXTURE base, PREVIOUS) with alpha MODULATE(PREVIOUS,
// CONSTANT). A fixed argument means value / 2^16 (es_full_spec_1.1 2.1.2; 16.16, so RGB_SCALE 2.0
// is 0x20000), a symbolic constant converts unscaled (2.3), and the same state set through the
// float calls must read back the same through GetTexEnvxv / GetTexEnviv / GetTexEnvfv (6.1.2)
// and, being the same state, draw the same image (appendix A.1).
#include <array>

#include <fmt/format.h>

#include "cases/common/portable.hpp"
#include "cases/common/rules.hpp"
#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/lattice_textures.hpp"
#include "cases/dot3/requirements.hpp"
#include "cases/dot3/rows.hpp"
#include "harness/registry.hpp"
#include "reference/dot3/expectation.hpp"

namespace glassay::cases::dot3 {

namespace {

// How the fixed-point environment is set: glTexEnvx for every single-valued parameter (the
// colour through glTexEnvxv, its only form), or glTexEnvxv for everything.
enum class FixedForm { Scalar, Vector };

struct FixedCase : GroupRow<FixedCase> {
    static constexpr const char* kGroup = "fixed";
    ref::Function function;  // Dot3Rgb or Dot3Rgba on stage 0
    int rgbScale, alphaScale;
    FixedForm form;
};

constexpr FixedCase kFixedCases[] = {
    {{"dot3_rgb_scale1_texenvx",
      "DOT3_RGB, RGB_SCALE 1, ALPHA_SCALE 4 and the light vector as TEXTURE_ENV_COLOR set "
      "through glTexEnvx: image and queries as through the float calls",
      nullptr, esCombineRequirements},
     ref::Function::Dot3Rgb,
     1,
     4,
     FixedForm::Scalar},
    {{"dot3_rgb_scale2_texenvx",
      "DOT3_RGB, RGB_SCALE 2 (0x20000), ALPHA_SCALE 2 set through glTexEnvx: image and queries "
      "as through the float calls",
      nullptr, esCombineRequirements},
     ref::Function::Dot3Rgb,
     2,
     2,
     FixedForm::Scalar},
    {{"dot3_rgb_scale4_texenvx",
      "DOT3_RGB, RGB_SCALE 4, ALPHA_SCALE 1 set through glTexEnvx: image and queries as "
      "through the float calls",
      nullptr, esCombineRequirements},
     ref::Function::Dot3Rgb,
     4,
     1,
     FixedForm::Scalar},
    {{"dot3_rgba_scale1_texenvxv",
      "DOT3_RGBA, RGB_SCALE and ALPHA_SCALE 1 set through glTexEnvxv: image and queries as "
      "through the float calls",
      nullptr, esCombineRequirements},
     ref::Function::Dot3Rgba,
     1,
     1,
     FixedForm::Vector},
    {{"dot3_rgba_scale2_texenvxv",
      "DOT3_RGBA, RGB_SCALE and ALPHA_SCALE 2 set through glTexEnvxv: image and queries as "
      "through the float calls",
      nullptr, esCombineRequirements},
     ref::Function::Dot3Rgba,
     2,
     2,
     FixedForm::Vector},
    {{"dot3_rgba_scale4_texenvxv",
      "DOT3_RGBA, RGB_SCALE and ALPHA_SCALE 4 set through glTexEnvxv: image and queries as "
      "through the float calls",
      nullptr, esCombineRequirements},
     ref::Function::Dot3Rgba,
     4,
     4,
     FixedForm::Vector},
};

constexpr const char* kFixedSource =
    "es_full_spec_1.1 2.1.2 (fixed = value / 2^16), 2.3 (enums unscaled), 3.7.12 (TexEnvx, "
    "TexEnvxv), 6.1.2 (GetTexEnvxv: floats times 2^16, enums unscaled; GetTexEnviv rounds)";

// Each stage's TEXTURE_ENV_COLOR in 16.16: a light vector on stage 0, a tint on stage 1. None of
// these is a whole byte b / 255, so the float path is given the same value / 2^16 and the
// reference allows it or the byte it rounds to.
constexpr std::array<std::array<int, 4>, 2> kConstantBytes = {
    {{200, 96, 224, 176}, {230, 180, 140, 150}}};
std::array<GLfixed, 4> fixedConstant(int stage) {
    std::array<GLfixed, 4> out{};
    for (int c = 0; c < 4; ++c) out[c] = toFixed(kConstantBytes[stage][c] / 255.0);
    return out;
}

std::vector<ref::Stage> stagesFor(const FixedCase& c) {
    ref::Stage dot;
    dot.rgb = c.function;
    dot.rgbArgs[1] = {ref::Source::Constant, ref::Operand::SrcColor};
    dot.alphaArgs[1] = {ref::Source::Constant, ref::Operand::SrcAlpha};
    dot.rgbScale = c.rgbScale;
    dot.alphaScale = c.alphaScale;
    ref::Stage base;
    base.alphaArgs[0] = {ref::Source::Previous, ref::Operand::SrcAlpha};
    base.alphaArgs[1] = {ref::Source::Constant, ref::Operand::SrcAlpha};
    std::vector<ref::Stage> out = {dot, base};
    for (int s = 0; s < 2; ++s) {
        const auto f = fixedConstant(s);
        for (int ch = 0; ch < 4; ++ch)
            out[s].constant[ch] = ref::hull(ref::Interval::exact(f[ch] / 65536.0),
                                            ref::Interval::byte(kConstantBytes[s][ch]));
    }
    return out;
}

// The float path's copy: the constant exactly as the fixed values mean it.
ref::Stage floatStage(ref::Stage s, int stage) {
    const auto f = fixedConstant(stage);
    for (int ch = 0; ch < 4; ++ch) s.constant[ch] = ref::Interval::exact(f[ch] / 65536.0);
    return s;
}

// TEXTURE_ENV_MODE COMBINE and every parameter of `s` through glTexEnvx / glTexEnvxv.
void applyStageFixed(const gl::Api& gl, int unit, const ref::Stage& s, int stage, FixedForm form) {
    static constexpr GLenum kSrcRgb[] = {GL_SRC0_RGB, GL_SRC1_RGB, GL_SRC2_RGB};
    static constexpr GLenum kSrcAlpha[] = {GL_SRC0_ALPHA, GL_SRC1_ALPHA, GL_SRC2_ALPHA};
    static constexpr GLenum kOpRgb[] = {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
    static constexpr GLenum kOpAlpha[] = {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
    auto set = [&](GLenum pname, GLfixed v) {
        if (form == FixedForm::Scalar)
            gl.TexEnvx(GL_TEXTURE_ENV, pname, v);
        else
            gl.TexEnvxv(GL_TEXTURE_ENV, pname, &v);
    };
    auto token = [](GLenum e) { return static_cast<GLfixed>(e); };  // unscaled (2.3)
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    set(GL_TEXTURE_ENV_MODE, token(GL_COMBINE));
    set(GL_COMBINE_RGB, token(glFunction(s.rgb, s.tokens)));
    set(GL_COMBINE_ALPHA, token(glFunction(s.alpha, s.tokens)));
    for (int i = 0; i < 3; ++i) {
        set(kSrcRgb[i], token(glSource(s.rgbArgs[i])));
        set(kOpRgb[i], token(glOperand(s.rgbArgs[i].operand)));
        set(kSrcAlpha[i], token(glSource(s.alphaArgs[i])));
        set(kOpAlpha[i], token(glOperand(s.alphaArgs[i].operand)));
    }
    set(GL_RGB_SCALE, toFixed(s.rgbScale));
    set(GL_ALPHA_SCALE, toFixed(s.alphaScale));
    const auto constant = fixedConstant(stage);
    gl.TexEnvxv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant.data());
}

// What the three Get forms return for the parameters the stages set, on one unit.
struct QueriedEnv {
    static constexpr GLenum kPnames[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB,      GL_COMBINE_ALPHA,
                                         GL_SRC0_RGB,         GL_SRC1_RGB,         GL_OPERAND1_RGB,
                                         GL_SRC1_ALPHA,       GL_OPERAND1_ALPHA,   GL_RGB_SCALE,
                                         GL_ALPHA_SCALE,      GL_TEXTURE_ENV_COLOR};
    static constexpr const char* kNames[] = {
        "TEXTURE_ENV_MODE", "COMBINE_RGB",  "COMBINE_ALPHA",    "SRC0_RGB",
        "SRC1_RGB",         "OPERAND1_RGB", "SRC1_ALPHA",       "OPERAND1_ALPHA",
        "RGB_SCALE",        "ALPHA_SCALE",  "TEXTURE_ENV_COLOR"};
    std::array<std::array<GLfixed, 4>, std::size(kPnames)> x{};
    std::array<std::array<GLint, 4>, std::size(kPnames)> i{};
    std::array<std::array<GLfloat, 4>, std::size(kPnames)> f{};
};

QueriedEnv queryEnv(const gl::Api& gl, int unit) {
    QueriedEnv q;
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    for (std::size_t k = 0; k < std::size(QueriedEnv::kPnames); ++k) {
        gl.GetTexEnvxv(GL_TEXTURE_ENV, QueriedEnv::kPnames[k], q.x[k].data());
        gl.GetTexEnviv(GL_TEXTURE_ENV, QueriedEnv::kPnames[k], q.i[k].data());
        gl.GetTexEnvfv(GL_TEXTURE_ENV, QueriedEnv::kPnames[k], q.f[k].data());
    }
    return q;
}

// Draws the full-framebuffer quad with both units' environments set by `apply`.
template <class Apply>
core::Image8 render(CaseContext& ctx, const core::Image8& normals, const core::Image8& base,
                    Apply apply) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    auto t = ctx.phase(Phase::Render);
    windowProjection(gl, w, h);
    gl::Texture t0 = bindTexture(gl, 0, normals), t1 = bindTexture(gl, 1, base);
    apply();
    drawMesh(gl, ref::gridMesh(0, 0, w, h, 1, {4, {255, 255, 255, 255}}), 2, {0, 0, w, h});
    return ctx.readColor();
}

// The fixed path's queries: the float path's on the same unit, and the 16.16 values themselves.
void checkQueries(Rules& rules, const FixedCase& c, const QueriedEnv& fx, const QueriedEnv& fl,
                  int unit) {
    const int n = static_cast<int>(std::size(QueriedEnv::kPnames));
    for (int k = 0; k < n; ++k) {
        const GLenum pname = QueriedEnv::kPnames[k];
        const int count = pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
        for (int ch = 0; ch < count; ++ch) {
            const auto what = [&](const char* get) {
                return fmt::format("{}({}){} on unit {} after glTexEnvx{}", get,
                                   QueriedEnv::kNames[k], count > 1 ? fmt::format("[{}]", ch) : "",
                                   unit, c.form == FixedForm::Vector ? "v" : "");
            };
            rules.expectInt(what("GetTexEnvxv") + ", against the float path", fx.x[k][ch],
                            fl.x[k][ch], kFixedSource);
            rules.expectInt(what("GetTexEnviv") + ", against the float path", fx.i[k][ch],
                            fl.i[k][ch], kFixedSource);
            rules.expectFloat(what("GetTexEnvfv") + ", against the float path", fx.f[k][ch],
                              fl.f[k][ch], kFixedSource);
        }
    }
    if (unit != 0) return;
    // Absolute values: a scale s reads back as s * 2^16 and as the integer s; COMBINE_RGB as the
    // token itself; the colour as the 16.16 values set.
    rules.expectInt("GetTexEnvxv(RGB_SCALE)", fx.x[8][0], toFixed(c.rgbScale), kFixedSource);
    rules.expectInt("GetTexEnviv(RGB_SCALE)", fx.i[8][0], c.rgbScale, kFixedSource);
    rules.expectInt("GetTexEnvxv(ALPHA_SCALE)", fx.x[9][0], toFixed(c.alphaScale), kFixedSource);
    rules.expectEnum("GetTexEnvxv(COMBINE_RGB)", fx.x[1][0], glFunction(c.function, {}),
                     kFixedSource);
    const auto constant = fixedConstant(0);
    for (int ch = 0; ch < 4; ++ch)
        rules.expectInt(fmt::format("GetTexEnvxv(TEXTURE_ENV_COLOR)[{}]", ch), fx.x[10][ch],
                        constant[ch], kFixedSource);
}

int differingPixels(const core::Image8& a, const core::Image8& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.data.size(); i += 4)
        for (std::size_t ch = 0; ch < 4; ++ch)
            if (a.data[i + ch] != b.data[i + ch]) {
                ++n;
                break;
            }
    return n;
}

Verdict fixedPoint(CaseContext& ctx, const FixedCase& c) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const core::Image8 normals = vectorLattice(5, false), base = byteLattice(6);
    const std::vector<ref::Stage> stages = stagesFor(c);
    std::array<QueriedEnv, 2> floatEnv, fixedEnv;
    const core::Image8 viaFloat = render(ctx, normals, base, [&] {
        for (int u = 0; u < 2; ++u) applyStage(gl, u, floatStage(stages[u], u));
        for (int u = 0; u < 2; ++u) floatEnv[u] = queryEnv(gl, u);
    });
    Rules rules(gl);
    const core::Image8 viaFixed = render(ctx, normals, base, [&] {
        for (int u = 0; u < 2; ++u) applyStageFixed(gl, u, stages[u], u, c.form);
        for (int u = 0; u < 2; ++u) fixedEnv[u] = queryEnv(gl, u);
    });
    rules.expectNoError(
        c.form == FixedForm::Scalar ? "glTexEnvx, glTexEnvxv(TEXTURE_ENV_COLOR)" : "glTexEnvxv",
        kFixedSource);
    for (int u = 0; u < 2; ++u) checkQueries(rules, c, fixedEnv[u], floatEnv[u], u);
    if (!rules.ok()) return rules.verdict("");

    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        const ref::NearestTexels texels0(normals, {0, 0, w, h}, w, h),
            texels1(base, {0, 0, w, h}, w, h);
        bounds = ref::expectChain(w, h,
                                  [&](int x, int y) {
                                      ref::PixelSetup p;
                                      p.stages = &stages;
                                      p.fragment.textures[0] = texels0.at(x, y);
                                      p.fragment.textures[1] = texels1.at(x, y);
                                      p.fragment.primary = ref::bytesColor(255, 255, 255, 255);
                                      return p;
                                  },
                                  {});
    }
    Judgement j;
    j.rule = fmt::format(
        "{} of (TEXTURE normal map, CONSTANT light vector) with RGB_SCALE {} and ALPHA_SCALE {}, "
        "then MODULATE(TEXTURE base, PREVIOUS), set through glTexEnvx{}",
        tokenName(glFunction(c.function, {})), c.rgbScale, c.alphaScale,
        c.form == FixedForm::Vector ? "v" : "");
    j.section = std::string(kFixedSource) + "; 3.7.12 tables 3.17-3.18";
    j.drawnAt = [&](int, int) { return describeStage(stages[0]) + " on unit 0"; };
    Verdict v = judge(ctx, viaFixed, bounds, j);
    const int differ = differingPixels(viaFixed, viaFloat);
    v.metrics["pixels_fixed_differs_from_float"] = differ;
    if (v.status == Status::Pass && differ > 0)
        return Verdict::fail(fmt::format(
            "the environment set through glTexEnvx{} reads back as the float path's but draws "
            "differently at {} of {} pixels; es_full_spec_1.1 appendix A.1 (the same state gives "
            "the same image), 2.1.2",
            c.form == FixedForm::Vector ? "v" : "", differ, w * h));
    return v;
}

}  // namespace

void addFixed(Registry& r) {
    addRows(r, kFixedCases, fixedPoint);
}

}  // namespace glassay::cases::dot3
