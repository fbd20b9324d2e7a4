#include "reference/dot3/chain_by_spec.hpp"

#include <algorithm>
#include <cstddef>

namespace glassay::reference::dot3 {

namespace {

// Table 3.23's functions other than the DOT3 ones.
double combine(Function fn, double a0, double a1, double a2) {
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
            return a0 * a2 + a1 * (1 - a2);
        case Function::Subtract:
            return a0 - a1;
        default:
            return 0.0;
    }
}

// Tables 3.24 and 3.25: channel `channel` of an argument whose source color is `c`.
double operand(Operand op, const Rgba& c, int channel) {
    switch (op) {
        case Operand::SrcColor:
            return c[size_t(channel)];
        case Operand::OneMinusSrcColor:
            return 1 - c[size_t(channel)];
        case Operand::SrcAlpha:
            return c[3];
        case Operand::OneMinusSrcAlpha:
            return 1 - c[3];
    }
    return 0.0;
}

}  // namespace

Rgba chainBySpec(const std::vector<Stage>& stages, const PointFragment& f, const Freedom& freedom) {
    Rgba previous = f.primary;  // PREVIOUS on unit 0 is the primary color
    for (size_t u = 0; u < stages.size(); ++u) {
        const Stage& st = stages[u];
        auto source = [&](const Argument& a) -> const Rgba& {
            switch (a.source) {
                case Source::Texture:
                    return f.textures[u];
                case Source::TextureUnit:
                    return f.textures[size_t(a.unit)];
                case Source::Constant:
                    return f.constants[u];
                case Source::PrimaryColor:
                    return f.primary;
                case Source::Previous:
                    return previous;
            }
            return previous;
        };
        auto arg = [&](const Argument& a, int channel) {
            return operand(a.operand, source(a), channel);
        };
        Rgba out{};
        const bool dot3 = st.rgb == Function::Dot3Rgb || st.rgb == Function::Dot3Rgba;
        double dot = 0;
        for (int c = 0; c < 3; ++c)
            dot += (arg(st.rgbArgs[0], c) - 0.5) * (arg(st.rgbArgs[1], c) - 0.5);
        dot *= 4;
        for (int c = 0; c < 3; ++c)
            out[size_t(c)] = dot3 ? dot
                                  : combine(st.rgb, arg(st.rgbArgs[0], c), arg(st.rgbArgs[1], c),
                                            arg(st.rgbArgs[2], c));
        out[3] = st.rgb == Function::Dot3Rgba
                     ? dot
                     : combine(st.alpha, arg(st.alphaArgs[0], 3), arg(st.alphaArgs[1], 3),
                               arg(st.alphaArgs[2], 3));
        // The scales apply to both results (ARB_texture_env_combine), except that
        // EXT_texture_env_dot3 does not multiply the dot product; DOT3_RGB_EXT's alpha, from
        // COMBINE_ALPHA, per the freedom.
        double rgbScale = st.rgbScale, alphaScale = st.alphaScale;
        if (dot3 && st.tokens == TokenSet::Ext) {
            rgbScale = 1;
            if (st.rgb == Function::Dot3Rgba || !freedom.extDot3RgbScalesAlpha) alphaScale = 1;
        }
        for (int c = 0; c < 4; ++c)
            out[size_t(c)] = std::clamp(out[size_t(c)] * (c < 3 ? rgbScale : alphaScale), 0.0, 1.0);
        previous = out;
    }
    return previous;
}

}  // namespace glassay::reference::dot3
