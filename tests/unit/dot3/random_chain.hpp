#pragma once
// Random texture-environment chains and fragments for the tests that hold the fast paths of
// reference/dot3 to their plain definitions. A fixed generator state: every run draws the same
// inputs.
#include <algorithm>
#include <random>
#include <vector>

#include "reference/dot3/chain_by_spec.hpp"
#include "reference/dot3/combiner.hpp"

namespace glassay::reference::dot3::random_inputs {

struct Random {
    std::mt19937 gen{1234};
    int upTo(int n) { return std::uniform_int_distribution<int>(0, n - 1)(gen); }
    double unit() { return std::uniform_real_distribution<double>(0, 1)(gen); }
    Interval interval() {
        if (upTo(3) == 0) return Interval::byte(upTo(256));
        const double a = unit(), w = upTo(2) ? 4e-5 : unit() * 0.1;
        return {a, std::min(1.0, a + w)};
    }
    ColorInterval color() { return {interval(), interval(), interval(), interval()}; }
    Stage stage() {
        Stage s;
        s.rgb = static_cast<Function>(upTo(8));
        s.alpha = static_cast<Function>(upTo(6));
        for (int i = 0; i < 3; ++i) {
            for (Argument* a : {&s.rgbArgs[i], &s.alphaArgs[i]}) {
                a->source = static_cast<Source>(upTo(5));
                a->unit = upTo(2);
                a->operand = static_cast<Operand>(a == &s.rgbArgs[i] ? upTo(4) : 2 + upTo(2));
            }
        }
        s.rgbScale = 1 << upTo(3);
        s.alphaScale = 1 << upTo(3);
        s.tokens = upTo(2) ? TokenSet::Arb : TokenSet::Ext;
        s.constant = upTo(4) ? bytesColor(upTo(256), upTo(256), upTo(256), upTo(256)) : color();
        return s;
    }
};

struct RandomChain {
    std::vector<Stage> stages;
    Fragment fragment;
    Freedom freedom;
};

// One to four stages, crossbar reads of every unit, random fragment and freedom.
inline RandomChain randomChain(Random& r) {
    RandomChain c;
    for (int u = 0; u < 1 + r.upTo(4); ++u) {
        c.stages.push_back(r.stage());
        for (Argument* a : {&c.stages.back().rgbArgs[0], &c.stages.back().alphaArgs[2]})
            a->unit = r.upTo(kMaxUnits);
    }
    for (auto& t : c.fragment.textures) t = r.color();
    c.fragment.primary = r.color();
    c.freedom.extDot3RgbScalesAlpha = r.upTo(2) != 0;
    return c;
}

// A point of the inputs' box: pick(i) chooses within interval i.
template <class Pick>
PointFragment pointOf(const RandomChain& c, Pick pick) {
    PointFragment p;
    for (int u = 0; u < kMaxUnits; ++u)
        for (int k = 0; k < 4; ++k)
            p.textures[size_t(u)][size_t(k)] = pick(c.fragment.textures[u][k]);
    for (int k = 0; k < 4; ++k) p.primary[size_t(k)] = pick(c.fragment.primary[k]);
    for (const Stage& st : c.stages) {
        Rgba k{};
        for (int i = 0; i < 4; ++i) k[size_t(i)] = pick(st.constant[i]);
        p.constants.push_back(k);
    }
    return p;
}

}  // namespace glassay::reference::dot3::random_inputs
