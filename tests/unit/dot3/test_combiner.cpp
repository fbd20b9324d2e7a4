#include <gtest/gtest.h>

#include "reference/dot3/combiner.hpp"

namespace glassay::reference::dot3 {
namespace {

Fragment withTextures(ColorInterval t0, ColorInterval t1 = {}) {
    Fragment f;
    f.textures[0] = t0;
    f.textures[1] = t1;
    f.primary = bytesColor(255, 255, 255, 255);
    return f;
}

Stage dot3Stage(Function fn, TokenSet tokens, double rgbScale, double alphaScale) {
    Stage s;
    s.rgb = fn;
    s.tokens = tokens;
    s.rgbScale = rgbScale;
    s.alphaScale = alphaScale;
    s.rgbArgs[1] = {Source::Constant, Operand::SrcColor};
    s.alpha = Function::Replace;
    s.alphaArgs[0] = {Source::Constant, Operand::SrcAlpha};
    return s;
}

// (192, 128, 128) . (192, 128, 128): 4 * ((64/255)^2 + 2 (0.5/255)^2) as Arg - 0.5 is
// 64.5/255 - 0.5... computed exactly below from the spec's formula.
double specDot(int a0r, int a0g, int a0b, int a1r, int a1g, int a1b) {
    auto t = [](int a, int b) { return (a / 255.0 - 0.5) * (b / 255.0 - 0.5); };
    return 4 * (t(a0r, a1r) + t(a0g, a1g) + t(a0b, a1b));
}

// One DOT3 stage of texture 0 (180, 150, 90, 255) and the constant (200, 140, 100, 40), and the
// two colors' dot product by the spec's formula.
struct Dot3Sample {
    ColorInterval out;
    double dot;
};
Dot3Sample sampleDot3(Function fn, TokenSet tokens, double rgbScale, double alphaScale) {
    Stage s = dot3Stage(fn, tokens, rgbScale, alphaScale);
    s.constant = bytesColor(200, 140, 100, 40);
    return {evaluateStage(s, 0, withTextures(bytesColor(180, 150, 90, 255)), bytesColor(0, 0, 0, 0),
                          {}),
            specDot(180, 150, 90, 200, 140, 100)};
}

TEST(Combiner, Dot3FollowsTheSpecFormulaAndScalesWithArbTokens) {
    const auto [out, d] = sampleDot3(Function::Dot3Rgb, TokenSet::Arb, 2, 4);
    EXPECT_NEAR(out[0].lo, std::min(1.0, 2 * d), 1e-12);
    EXPECT_NEAR(out[2].hi, std::min(1.0, 2 * d), 1e-12);
    EXPECT_NEAR(out[3].lo, std::min(1.0, 4 * 40 / 255.0), 1e-12);  // COMBINE_ALPHA, ALPHA_SCALE
}

TEST(Combiner, ExtDot3IgnoresTheScales) {
    const auto [out, d] = sampleDot3(Function::Dot3Rgba, TokenSet::Ext, 4, 4);
    EXPECT_NEAR(out[0].lo, d, 1e-12);
    EXPECT_NEAR(out[3].lo, d, 1e-12);  // DOT3_RGBA: the dot product in alpha, unscaled
}

TEST(Combiner, ExtDot3RgbAlphaScaleIsEitherReading) {
    Stage s = dot3Stage(Function::Dot3Rgb, TokenSet::Ext, 1, 2);
    s.constant = bytesColor(128, 128, 128, 100);
    Freedom scaled, unscaled;
    unscaled.extDot3RgbScalesAlpha = false;
    const Fragment f = withTextures(bytesColor(0, 0, 0, 0));
    EXPECT_NEAR(evaluateStage(s, 0, f, {}, scaled)[3].lo, 200 / 255.0, 1e-12);
    EXPECT_NEAR(evaluateStage(s, 0, f, {}, unscaled)[3].lo, 100 / 255.0, 1e-12);
}

TEST(Combiner, ArbDot3RgbaPutsTheScaledDotInAlpha) {
    Stage s = dot3Stage(Function::Dot3Rgba, TokenSet::Arb, 1, 2);
    s.constant = bytesColor(255, 128, 128, 0);
    const ColorInterval out =
        evaluateStage(s, 0, withTextures(bytesColor(160, 128, 128, 7)), {}, {});
    const double d = specDot(160, 128, 128, 255, 128, 128);
    EXPECT_NEAR(out[0].lo, d, 1e-12);
    EXPECT_NEAR(out[3].lo, 2 * d, 1e-12);
}

TEST(Combiner, OperandsAndFunctionsOfTable323) {
    Stage s;
    s.rgbArgs = {Argument{Source::Texture, Operand::OneMinusSrcColor},
                 Argument{Source::Constant, Operand::SrcAlpha},
                 Argument{Source::PrimaryColor, Operand::OneMinusSrcAlpha}};
    s.constant = bytesColor(0, 0, 0, 51);
    Fragment f = withTextures(bytesColor(255, 0, 102, 0));
    f.primary = bytesColor(0, 0, 0, 204);  // 1 - 0.8 = 0.2
    const double a0[3] = {0.0, 1.0, 0.6}, a1 = 0.2, a2 = 0.2;
    struct Case {
        Function fn;
        double (*expect)(double, double, double);
    };
    const Case cases[] = {
        {Function::Replace, [](double x, double, double) { return x; }},
        {Function::Modulate, [](double x, double y, double) { return x * y; }},
        {Function::Add, [](double x, double y, double) { return std::min(1.0, x + y); }},
        {Function::AddSigned,
         [](double x, double y, double) { return std::clamp(x + y - 0.5, 0.0, 1.0); }},
        {Function::Interpolate, [](double x, double y, double z) { return x * z + y * (1 - z); }},
        {Function::Subtract, [](double x, double y, double) { return std::max(0.0, x - y); }},
    };
    for (const Case& c : cases) {
        s.rgb = c.fn;
        const ColorInterval out = evaluateStage(s, 0, f, {}, {});
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(out[ch].lo, c.expect(a0[ch], a1, a2), 1e-12) << static_cast<int>(c.fn);
    }
}

TEST(Combiner, CrossbarAndPreviousSources) {
    Stage s;
    s.rgb = s.alpha = Function::Replace;
    s.rgbArgs[0] = {Source::TextureUnit, Operand::SrcColor, 0};
    s.alphaArgs[0] = {Source::Previous, Operand::SrcAlpha};
    const Fragment f = withTextures(bytesColor(10, 20, 30, 40), bytesColor(50, 60, 70, 80));
    const ColorInterval out = evaluateStage(s, 1, f, bytesColor(0, 0, 0, 90), {});
    EXPECT_NEAR(out[1].lo, 20 / 255.0, 1e-12);  // unit 0's texture read from unit 1
    EXPECT_NEAR(out[3].lo, 90 / 255.0, 1e-12);
}

TEST(Combiner, IntervalsGiveTheExactRangeOfInterpolate) {
    Stage s;
    s.rgb = Function::Interpolate;
    s.rgbArgs = {Argument{Source::Texture, Operand::SrcColor},
                 Argument{Source::Constant, Operand::SrcColor},
                 Argument{Source::PrimaryColor, Operand::SrcColor}};
    Fragment f = withTextures(bytesColor(255, 255, 255, 255));
    f.primary = {Interval{0.25, 0.75}, Interval{0.25, 0.75}, Interval{0.25, 0.75}, {}};
    const ColorInterval out = evaluateStage(s, 0, f, {}, {});  // constant 0: result = Arg2
    EXPECT_NEAR(out[0].lo, 0.25, 1e-12);
    EXPECT_NEAR(out[0].hi, 0.75, 1e-12);
}

TEST(Combiner, ChainRoundsEachStageAndExactDoesNot) {
    Stage half;
    half.rgb = half.alpha = Function::Modulate;
    half.rgbArgs[1] = half.alphaArgs[1] = {Source::Constant, Operand::SrcAlpha};
    half.constant = bytesColor(0, 0, 0, 128);
    Fragment f = withTextures(bytesColor(101, 101, 101, 101), bytesColor(255, 255, 255, 255));
    const std::vector<Stage> chain = {half};
    const ColorInterval r = evaluateChain(chain, f, {});
    const double exact = 101 * 128 / 255.0;  // 50.698...
    EXPECT_DOUBLE_EQ(r[0].lo * 255, 50.0);
    EXPECT_DOUBLE_EQ(r[0].hi * 255, 51.0);
    EXPECT_NEAR(exactChain(chain, f, {})[0] * 255, exact, 1e-9);
}

}  // namespace
}  // namespace glassay::reference::dot3
