#include "reference/dot3/combiner.hpp"

#include <stdexcept>

#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {

namespace {

const ColorInterval& sourceColor(const Argument& arg, int unit, const Fragment& f,
                                 const Stage& stage, const ColorInterval& previous) {
    switch (arg.source) {
        case Source::Texture:
            return f.textures.at(unit);
        case Source::TextureUnit:
            return f.textures.at(arg.unit);
        case Source::Constant:
            return stage.constant;
        case Source::PrimaryColor:
            return f.primary;
        case Source::Previous:
            return previous;
    }
    throw std::invalid_argument("unknown combiner source");
}

// Table 3.24 (RGB, channel c in 0..2) and table 3.25 (alpha, c == 3).
Interval argument(const Argument& arg, int c, int unit, const Fragment& f, const Stage& stage,
                  const ColorInterval& previous) {
    const ColorInterval& s = sourceColor(arg, unit, f, stage, previous);
    switch (arg.operand) {
        case Operand::SrcColor:
            return s[c];
        case Operand::OneMinusSrcColor:
            return oneMinus(s[c]);
        case Operand::SrcAlpha:
            return s[3];
        case Operand::OneMinusSrcAlpha:
            return oneMinus(s[3]);
    }
    throw std::invalid_argument("unknown combiner operand");
}

double apply(Function fn, double a0, double a1, double a2) {
    switch (fn) {
        case Function::Replace:
            return a0;
        case Function::Modulate:
            return a0 * a1;
        case Function::Add:
            return a0 + a1;
        case Function::AddSigned:
            return a0 + a1 - 0.5;
        case Function::Interpolate:
            return a0 * a2 + a1 * (1.0 - a2);
        case Function::Subtract:
            return a0 - a1;
        default:
            throw std::invalid_argument("DOT3 is not a per-channel function");
    }
}

// Every function of table 3.23 but DOT3 is affine in each argument separately, so its range over
// a box of arguments is the hull of its values at the box's corners.
Interval perChannel(Function fn, Interval a0, Interval a1, Interval a2) {
    Interval r{1e300, -1e300};
    for (double x : {a0.lo, a0.hi})
        for (double y : {a1.lo, a1.hi})
            for (double z : {a2.lo, a2.hi}) {
                const double v = apply(fn, x, y, z);
                r = {std::min(r.lo, v), std::max(r.hi, v)};
            }
    return r;
}

// 4 * sum((Arg0_c - 0.5) * (Arg1_c - 0.5)) (ARB_texture_env_dot3 table 3.20; glspec21 table
// 3.23). The three products are independent, so the sum of their ranges is exact.
Interval dot3(const std::array<Interval, 3>& a0, const std::array<Interval, 3>& a1) {
    Interval sum = Interval::exact(0.0);
    for (int c = 0; c < 3; ++c) sum = sum + (a0[c] + -0.5) * (a1[c] + -0.5);
    return sum * 4.0;
}

bool isDot3(Function f) {
    return f == Function::Dot3Rgb || f == Function::Dot3Rgba;
}

}  // namespace

ColorInterval evaluateStage(const Stage& stage, int unit, const Fragment& f,
                            const ColorInterval& previous, const Freedom& freedom) {
    auto rgbArg = [&](int n, int c) {
        return argument(stage.rgbArgs[n], c, unit, f, stage, previous);
    };
    auto alphaArg = [&](int n) {
        return argument(stage.alphaArgs[n], 3, unit, f, stage, previous);
    };

    ColorInterval out{};
    Interval alpha = perChannel(stage.alpha, alphaArg(0), alphaArg(1), alphaArg(2));
    double rgbScale = stage.rgbScale, alphaScale = stage.alphaScale;
    if (isDot3(stage.rgb)) {
        const Interval d = dot3({rgbArg(0, 0), rgbArg(0, 1), rgbArg(0, 2)},
                                {rgbArg(1, 0), rgbArg(1, 1), rgbArg(1, 2)});
        out[0] = out[1] = out[2] = d;
        // DOT3_RGBA: the dot product goes to alpha too, COMBINE_ALPHA is ignored.
        if (stage.rgb == Function::Dot3Rgba) alpha = d;
        if (stage.tokens == TokenSet::Ext) {
            rgbScale = 1.0;
            if (stage.rgb == Function::Dot3Rgba || !freedom.extDot3RgbScalesAlpha) alphaScale = 1.0;
        }
    } else {
        for (int c = 0; c < 3; ++c)
            out[c] = perChannel(stage.rgb, rgbArg(0, c), rgbArg(1, c), rgbArg(2, c));
    }
    out[3] = alpha;
    // "then multiplied by the values of RGB_SCALE and ALPHA_SCALE ... clamped to [0, 1]" (3.8.13).
    for (int c = 0; c < 3; ++c) out[c] = clamp01(out[c] * rgbScale);
    out[3] = clamp01(out[3] * alphaScale);
    return out;
}

ColorInterval evaluateChain(const std::vector<Stage>& stages, const Fragment& fragment,
                            const Freedom& freedom) {
    Fragment f = fragment;
    if (freedom.roundSteps)
        for (auto& c : f.primary) c = roundToBytes(c);
    ColorInterval previous = f.primary;
    for (int unit = 0; unit < static_cast<int>(stages.size()); ++unit) {
        previous = evaluateStage(stages[unit], unit, f, previous, freedom);
        if (freedom.roundSteps)
            for (auto& c : previous) c = roundToBytes(c);
    }
    return previous;
}

std::array<double, 4> exactChain(const std::vector<Stage>& stages, const Fragment& fragment,
                                 const Freedom& freedom) {
    Fragment f = fragment;
    auto mid = [](ColorInterval& col) {
        for (auto& c : col) c = Interval::exact(0.5 * (c.lo + c.hi));
    };
    mid(f.primary);
    for (auto& t : f.textures) mid(t);
    Freedom exact = freedom;
    exact.roundSteps = false;
    // Constants are exact bytes in every case; copy the stages (per pixel, so only then) when one
    // is not.
    bool exactConstants = true;
    for (const auto& st : stages)
        for (const auto& c : st.constant) exactConstants = exactConstants && c.lo == c.hi;
    if (exactConstants) {
        const ColorInterval r = evaluateChain(stages, f, exact);
        return {r[0].lo, r[1].lo, r[2].lo, r[3].lo};
    }
    std::vector<Stage> s = stages;
    for (auto& st : s) mid(st.constant);
    const ColorInterval r = evaluateChain(s, f, exact);
    return {r[0].lo, r[1].lo, r[2].lo, r[3].lo};
}

}  // namespace glassay::reference::dot3
