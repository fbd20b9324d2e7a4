#include "reference/dot3/coverage.hpp"

#include <array>
#include <set>
#include <utility>

namespace glassay::reference::dot3 {

namespace {

constexpr const char* kFunctionNames[] = {"REPLACE",     "MODULATE", "ADD",      "ADD_SIGNED",
                                          "INTERPOLATE", "SUBTRACT", "DOT3_RGB", "DOT3_RGBA"};
constexpr const char* kOperandNames[] = {"SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_ALPHA",
                                         "ONE_MINUS_SRC_ALPHA"};
// What a source reads; the value space of the "source" factor.
constexpr const char* kSourceNames[] = {
    "TEXTURE",       "TEXTUREn (crossbar)", "CONSTANT",
    "PRIMARY_COLOR", "PREVIOUS (unit > 0)", "PREVIOUS (unit 0)"};
constexpr const char* kScaleNames[] = {"scale 1", "scale 2", "scale 4"};

int sourceIndex(const Argument& a, int unit) {
    switch (a.source) {
        case Source::Texture:
            return 0;
        case Source::TextureUnit:
            return 1;
        case Source::Constant:
            return 2;
        case Source::PrimaryColor:
            return 3;
        case Source::Previous:
            return unit == 0 ? 5 : 4;
    }
    return 0;
}
int scaleIndex(double s) {
    return s >= 4 ? 2 : (s >= 2 ? 1 : 0);
}
int argCount(Function f) {
    return f == Function::Replace ? 1 : (f == Function::Interpolate ? 3 : 2);
}

// Factors: 0 function, 1 operand, 2 source, 3 scale; one side (RGB or alpha) at a time.
struct Side {
    const char* name;
    std::array<std::vector<int>, 4> values;  // the values each factor can take
    std::set<std::array<int, 4>> seen;       // (factor a, value a, factor b, value b)
};

const char* valueName(int factor, int v) {
    switch (factor) {
        case 0:
            return kFunctionNames[v];
        case 1:
            return kOperandNames[v];
        case 2:
            return kSourceNames[v];
        default:
            return kScaleNames[v];
    }
}
constexpr const char* kFactorNames[] = {"function", "operand", "source", "scale"};

void record(Side& side, std::array<int, 4> values) {
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) side.seen.insert({a, values[a], b, values[b]});
}

}  // namespace

std::vector<PairCoverage> pairwiseCoverage(const std::vector<PlacedStage>& draws) {
    std::vector<int> all6 = {0, 1, 2, 3, 4, 5};
    Side rgb{"RGB", {std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}, {0, 1, 2, 3}, all6, {0, 1, 2}}, {}};
    Side alpha{"alpha", {all6, {2, 3}, all6, {0, 1, 2}}, {}};
    for (const PlacedStage& d : draws) {
        const Stage& s = d.stage;
        const int f = static_cast<int>(s.rgb);
        for (int i = 0; i < argCount(s.rgb); ++i)
            record(rgb, {f, static_cast<int>(s.rgbArgs[i].operand),
                         sourceIndex(s.rgbArgs[i], d.unit), scaleIndex(s.rgbScale)});
        if (s.rgb == Function::Dot3Rgba) continue;
        for (int i = 0; i < argCount(s.alpha); ++i)
            record(alpha, {static_cast<int>(s.alpha), static_cast<int>(s.alphaArgs[i].operand),
                           sourceIndex(s.alphaArgs[i], d.unit), scaleIndex(s.alphaScale)});
    }
    std::vector<PairCoverage> out;
    for (Side* side : {&rgb, &alpha})
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b) {
                PairCoverage c;
                c.kind = std::string(side->name) + " " + kFactorNames[a] + " x " + kFactorNames[b];
                for (int va : side->values[a])
                    for (int vb : side->values[b]) {
                        ++c.total;
                        if (side->seen.count({a, va, b, vb}))
                            ++c.covered;
                        else
                            c.missing.push_back(std::string(valueName(a, va)) + " with " +
                                                valueName(b, vb));
                    }
                out.push_back(std::move(c));
            }
    return out;
}

}  // namespace glassay::reference::dot3
