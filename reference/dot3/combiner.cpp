#include "reference/dot3/combiner.hpp"

#include <algorithm>
#include <stdexcept>

#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {

namespace {

template <Function F>
double apply(double a0, double a1, double a2) {
    if constexpr (F == Function::Replace) return a0;
    if constexpr (F == Function::Modulate) return a0 * a1;
    if constexpr (F == Function::Add) return a0 + a1;
    if constexpr (F == Function::AddSigned) return a0 + a1 - 0.5;
    if constexpr (F == Function::Interpolate) return a0 * a2 + a1 * (1.0 - a2);
    if constexpr (F == Function::Subtract) return a0 - a1;
}

// Every function of table 3.23 but DOT3 is affine in each argument separately, so its range over
// a box of arguments is the hull of its values at the box's corners. The function is a template
// argument so that the corner loop has no branch; the corners and their order are those of the
// exact range, so signed zeros land the same way whatever the function.
template <Function F>
Interval perChannelOf(Interval a0, Interval a1, Interval a2) {
    // Written out rather than looped over initializer lists, which kept the corners on the
    // stack (store-forwarding stalls in the hottest function of the expectation).
    double lo = 1e300, hi = -1e300;
    auto corner = [&](double x, double y, double z) {
        const double v = apply<F>(x, y, z);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    };
    corner(a0.lo, a1.lo, a2.lo);
    corner(a0.lo, a1.lo, a2.hi);
    corner(a0.lo, a1.hi, a2.lo);
    corner(a0.lo, a1.hi, a2.hi);
    corner(a0.hi, a1.lo, a2.lo);
    corner(a0.hi, a1.lo, a2.hi);
    corner(a0.hi, a1.hi, a2.lo);
    corner(a0.hi, a1.hi, a2.hi);
    return {lo, hi};
}

// MODULATE reads two arguments: the eight corners are four, each twice in a row, and a repeat
// never replaces the extreme already held (std::min and std::max keep the first of equals), so
// the four give the eight's result to the bit.
Interval modulateRange(Interval a0, Interval a1) {
    double lo = 1e300, hi = -1e300;
    auto corner = [&](double x, double y) {
        const double v = apply<Function::Modulate>(x, y, 0.0);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    };
    corner(a0.lo, a1.lo);
    corner(a0.lo, a1.hi);
    corner(a0.hi, a1.lo);
    corner(a0.hi, a1.hi);
    return {lo, hi};
}

bool ordered(Interval a) {
    return a.lo <= a.hi;
}

Interval perChannel(Function fn, Interval a0, Interval a1, Interval a2) {
    // Floating-point addition and subtraction round monotonically, so REPLACE, ADD, ADD_SIGNED
    // and SUBTRACT take their extremes at known corners: the same values as the enumeration
    // (a zero may differ in sign, which no later step can tell from the other).
    const bool monotone = ordered(a0) && ordered(a1);
    switch (fn) {
        case Function::Replace:
            if (monotone) return a0;
            return perChannelOf<Function::Replace>(a0, a1, a2);
        case Function::Modulate:
            return modulateRange(a0, a1);
        case Function::Add:
            if (monotone)
                return {apply<Function::Add>(a0.lo, a1.lo, 0),
                        apply<Function::Add>(a0.hi, a1.hi, 0)};
            return perChannelOf<Function::Add>(a0, a1, a2);
        case Function::AddSigned:
            if (monotone)
                return {apply<Function::AddSigned>(a0.lo, a1.lo, 0),
                        apply<Function::AddSigned>(a0.hi, a1.hi, 0)};
            return perChannelOf<Function::AddSigned>(a0, a1, a2);
        case Function::Subtract:
            if (monotone)
                return {apply<Function::Subtract>(a0.lo, a1.hi, 0),
                        apply<Function::Subtract>(a0.hi, a1.lo, 0)};
            return perChannelOf<Function::Subtract>(a0, a1, a2);
        case Function::Interpolate:
            return perChannelOf<Function::Interpolate>(a0, a1, a2);
        default:
            throw std::invalid_argument("DOT3 is not a per-channel function");
    }
}

// The same on exact values: the interval code on degenerate intervals computes these very
// operations (each corner gives the same value), so the results agree to the bit.
double pointChannel(Function fn, double a0, double a1, double a2) {
    switch (fn) {
        case Function::Replace:
            return apply<Function::Replace>(a0, a1, a2);
        case Function::Modulate:
            return apply<Function::Modulate>(a0, a1, a2);
        case Function::Add:
            return apply<Function::Add>(a0, a1, a2);
        case Function::AddSigned:
            return apply<Function::AddSigned>(a0, a1, a2);
        case Function::Interpolate:
            return apply<Function::Interpolate>(a0, a1, a2);
        case Function::Subtract:
            return apply<Function::Subtract>(a0, a1, a2);
        default:
            throw std::invalid_argument("DOT3 is not a per-channel function");
    }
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

std::vector<Stage> bumpThenModulate() {
    Stage bump;
    bump.rgb = Function::Dot3Rgb;
    bump.rgbArgs[0] = {Source::PrimaryColor, Operand::SrcColor};
    bump.rgbArgs[1] = {Source::Texture, Operand::SrcColor};
    bump.alpha = Function::Replace;
    bump.alphaArgs[0] = {Source::PrimaryColor, Operand::SrcAlpha};
    return {bump, Stage{}};
}

ColorInterval evaluateStage(const Stage& stage, int unit, const Fragment& f,
                            const ColorInterval& previous, const Freedom& freedom) {
    return ChainPlan::stage(stage, unit, f, previous, freedom);
}

ColorInterval chainPrimary(const ColorInterval& primary, const Freedom& freedom) {
    ColorInterval out = primary;
    if (freedom.roundSteps)
        for (auto& c : out) c = roundToBytes(c);
    return out;
}

ColorInterval evaluateChainFromRounded(const std::vector<Stage>& stages, const Fragment& f,
                                       const Freedom& freedom) {
    return ChainPlan(stages, freedom).fromRounded(f);
}

ColorInterval evaluateChain(const std::vector<Stage>& stages, const Fragment& fragment,
                            const Freedom& freedom) {
    Fragment f = fragment;
    f.primary = chainPrimary(fragment.primary, freedom);
    return evaluateChainFromRounded(stages, f, freedom);
}

namespace {

using Point = std::array<double, 4>;

Point midpoints(const ColorInterval& col) {
    Point out;
    for (int c = 0; c < 4; ++c) out[c] = 0.5 * (col[c].lo + col[c].hi);
    return out;
}

double scaled(double v, double k) {
    return std::clamp(v * k, 0.0, 1.0);
}

}  // namespace

// The exact value on the midpoints of the inputs: the stages' arithmetic on doubles rather than
// degenerate intervals (every corner would give the same value), for every pixel whose inputs
// differ from its neighbours'.
std::array<double, 4> exactChain(const std::vector<Stage>& stages, const Fragment& fragment,
                                 const Freedom& freedom) {
    return ChainPlan(stages, freedom).exact(fragment);
}

// Resolves what depends only on the stage: each argument's source as a slot (table 3.22), its
// operand as a channel and an inversion (tables 3.24, 3.25), the scales DOT3 and the token set
// leave (3.8.13).
ChainPlan::Step ChainPlan::makeStep(const Stage& st, int unit, const Freedom& freedom,
                                    bool exactConstants) {
    if (unit < 0 || unit >= kMaxUnits) throw std::out_of_range("more stages than texture units");
    auto arg = [unit](const Argument& a) {
        Arg out;
        switch (a.source) {
            case Source::Texture:
                out.slot = static_cast<unsigned char>(unit);
                break;
            case Source::TextureUnit:
                if (a.unit < 0 || a.unit >= kMaxUnits)
                    throw std::out_of_range("combiner source texture unit");
                out.slot = static_cast<unsigned char>(a.unit);
                break;
            case Source::Constant:
                out.slot = kConstant;
                break;
            case Source::PrimaryColor:
                out.slot = kPrimary;
                break;
            case Source::Previous:
                out.slot = kPrevious;
                break;
        }
        out.alpha = a.operand == Operand::SrcAlpha || a.operand == Operand::OneMinusSrcAlpha;
        out.invert =
            a.operand == Operand::OneMinusSrcColor || a.operand == Operand::OneMinusSrcAlpha;
        return out;
    };
    Step s;
    s.rgb = st.rgb;
    s.alpha = st.alpha;
    for (int n = 0; n < 3; ++n) {
        s.rgbArgs[n] = arg(st.rgbArgs[n]);
        s.alphaArgs[n] = arg(st.alphaArgs[n]);
    }
    s.rgbScale = st.rgbScale;
    s.alphaScale = st.alphaScale;
    if (isDot3(st.rgb) && st.tokens == TokenSet::Ext) {
        // EXT: the dot product is not scaled; DOT3_RGBA's alpha neither, DOT3_RGB's per freedom.
        s.rgbScale = 1.0;
        if (st.rgb == Function::Dot3Rgba || !freedom.extDot3RgbScalesAlpha) s.alphaScale = 1.0;
    }
    s.constant = st.constant;
    const ColorInterval& k = st.constant;
    s.pointConstant = exactConstants ? Point{k[0].lo, k[1].lo, k[2].lo, k[3].lo} : midpoints(k);
    return s;
}

// One environment's result on intervals, before rounding: slot[kConstant] and slot[kPrevious]
// are this stage's constant and the previous result.
ColorInterval ChainPlan::bounds(const Step& s,
                                const std::array<const ColorInterval*, kSlots>& slot) {
    auto value = [&](const Arg& a, int c) {
        const Interval v = (*slot[a.slot])[a.alpha ? 3 : c];
        return a.invert ? oneMinus(v) : v;
    };
    ColorInterval out{};
    Interval alpha = perChannel(s.alpha, value(s.alphaArgs[0], 3), value(s.alphaArgs[1], 3),
                                value(s.alphaArgs[2], 3));
    if (isDot3(s.rgb)) {
        const Interval d =
            dot3({value(s.rgbArgs[0], 0), value(s.rgbArgs[0], 1), value(s.rgbArgs[0], 2)},
                 {value(s.rgbArgs[1], 0), value(s.rgbArgs[1], 1), value(s.rgbArgs[1], 2)});
        out[0] = out[1] = out[2] = d;
        // DOT3_RGBA: the dot product goes to alpha too, COMBINE_ALPHA is ignored.
        if (s.rgb == Function::Dot3Rgba) alpha = d;
    } else {
        for (int c = 0; c < 3; ++c)
            out[c] = perChannel(s.rgb, value(s.rgbArgs[0], c), value(s.rgbArgs[1], c),
                                value(s.rgbArgs[2], c));
    }
    out[3] = alpha;
    // "then multiplied by the values of RGB_SCALE and ALPHA_SCALE ... clamped to [0, 1]" (3.8.13).
    for (int c = 0; c < 3; ++c) out[c] = clamp01(out[c] * s.rgbScale);
    out[3] = clamp01(out[3] * s.alphaScale);
    return out;
}

// The same on exact values, operation for operation (see pointChannel).
ChainPlan::Point ChainPlan::exactStep(const Step& s, const std::array<Point, kSlots>& slot) {
    auto value = [&](const Arg& a, int c) {
        const double v = slot[a.slot][a.alpha ? 3 : c];
        return a.invert ? 1.0 - v : v;
    };
    Point out{};
    double alpha = pointChannel(s.alpha, value(s.alphaArgs[0], 3), value(s.alphaArgs[1], 3),
                                value(s.alphaArgs[2], 3));
    if (isDot3(s.rgb)) {
        double sum = 0.0;
        for (int c = 0; c < 3; ++c)
            sum = sum + (value(s.rgbArgs[0], c) + -0.5) * (value(s.rgbArgs[1], c) + -0.5);
        const double d = sum * 4.0;
        out[0] = out[1] = out[2] = d;
        if (s.rgb == Function::Dot3Rgba) alpha = d;
    } else {
        for (int c = 0; c < 3; ++c)
            out[c] = pointChannel(s.rgb, value(s.rgbArgs[0], c), value(s.rgbArgs[1], c),
                                  value(s.rgbArgs[2], c));
    }
    out[3] = alpha;
    for (int c = 0; c < 3; ++c) out[c] = scaled(out[c], s.rgbScale);
    out[3] = scaled(out[3], s.alphaScale);
    return out;
}

ChainPlan::ChainPlan(const std::vector<Stage>& stages, const Freedom& freedom)
    : roundSteps_(freedom.roundSteps) {
    bool exactConstants = true;  // exact constants are used as they are, others at midpoints
    for (const auto& st : stages)
        for (const auto& c : st.constant) exactConstants = exactConstants && c.lo == c.hi;
    for (int unit = 0; unit < static_cast<int>(stages.size()); ++unit) {
        steps_.push_back(makeStep(stages[unit], unit, freedom, exactConstants));
        const Step& s = steps_.back();
        for (int n = 0; n < 3; ++n)
            for (const Arg& a : {s.rgbArgs[n], s.alphaArgs[n]})
                if (a.slot < kMaxUnits) unitsRead_ |= 1u << a.slot;
    }
}

ColorInterval ChainPlan::stage(const Stage& stage, int unit, const Fragment& f,
                               const ColorInterval& previous, const Freedom& freedom) {
    const Step s = makeStep(stage, unit, freedom, false);
    return bounds(s, {&f.textures[0], &f.textures[1], &f.textures[2], &f.textures[3], &s.constant,
                      &f.primary, &previous});
}

ColorInterval ChainPlan::fromRounded(const Fragment& f) const {
    ColorInterval previous = f.primary;
    std::array<const ColorInterval*, kSlots> slot = {&f.textures[0], &f.textures[1], &f.textures[2],
                                                     &f.textures[3], nullptr,        &f.primary,
                                                     &previous};
    for (const Step& s : steps_) {
        slot[kConstant] = &s.constant;
        previous = bounds(s, slot);
        if (roundSteps_)
            for (auto& c : previous) c = roundToBytes(c);
    }
    return previous;
}

std::array<double, 4> ChainPlan::exact(const Fragment& fragment) const {
    std::array<Point, kSlots> slot;  // units no stage reads stay unset
    for (int u = 0; u < kMaxUnits; ++u)
        if (unitsRead_ & (1u << u)) slot[u] = midpoints(fragment.textures[u]);
    slot[kPrimary] = midpoints(fragment.primary);
    slot[kPrevious] = slot[kPrimary];
    for (const Step& s : steps_) {
        slot[kConstant] = s.pointConstant;
        slot[kPrevious] = exactStep(s, slot);
    }
    return slot[kPrevious];
}

}  // namespace glassay::reference::dot3
