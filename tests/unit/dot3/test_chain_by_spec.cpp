// ChainPlan, the optimized chain every case's expectation runs on, against chainBySpec, the
// chain as glspec21 3.8.13 and the DOT3 extensions define it, on random chains and inputs.
#include <gtest/gtest.h>

#include "random_chain.hpp"
#include "reference/dot3/chain_by_spec.hpp"

namespace glassay::reference::dot3 {
namespace {

using random_inputs::pointOf;
using random_inputs::Random;
using random_inputs::RandomChain;
using random_inputs::randomChain;

double midpoint(Interval i) {
    return 0.5 * (i.lo + i.hi);
}

TEST(ChainBySpec, ChainPlansExactValueIsTheSpecsFormulas) {
    Random r;
    for (int n = 0; n < 20000; ++n) {
        const RandomChain c = randomChain(r);
        const ChainPlan plan(c.stages, c.freedom);
        const Rgba want = chainBySpec(c.stages, pointOf(c, midpoint), c.freedom);
        const auto got = plan.exact(c.fragment);
        for (int k = 0; k < 4; ++k) ASSERT_NEAR(got[size_t(k)], want[size_t(k)], 1e-12) << n;
    }
}

TEST(ChainBySpec, ChainPlansIntervalHoldsTheSpecsValueAtEveryPointOfItsInputs) {
    Random r;
    for (int n = 0; n < 5000; ++n) {
        RandomChain c = randomChain(r);
        c.freedom.roundSteps = false;  // unrounded: the interval must hold the formula itself
        const ChainPlan plan(c.stages, c.freedom);
        const ColorInterval range = plan.fromRounded(c.fragment);
        for (int p = 0; p < 16; ++p) {
            const auto pick = [&](Interval i) {
                // The ends as often as inside: the extremes of a product lie at corners.
                switch (r.upTo(3)) {
                    case 0:
                        return i.lo;
                    case 1:
                        return i.hi;
                    default:
                        return i.lo + (i.hi - i.lo) * r.unit();
                }
            };
            const Rgba v = chainBySpec(c.stages, pointOf(c, pick), c.freedom);
            for (int k = 0; k < 4; ++k) {
                ASSERT_GE(v[size_t(k)], range[k].lo - 1e-12) << n << " channel " << k;
                ASSERT_LE(v[size_t(k)], range[k].hi + 1e-12) << n << " channel " << k;
            }
        }
    }
}

// On exact byte inputs the one-stage chain is evaluateStage's value, clamped.
TEST(ChainBySpec, OneStageOnBytesIsEvaluateStage) {
    Random r;
    for (int n = 0; n < 5000; ++n) {
        const Stage s = r.stage();
        Fragment f;
        PointFragment p;
        auto byte = [&](Interval& i, double& v) {
            const int b = r.upTo(256);
            i = Interval::byte(b);
            v = b / 255.0;
        };
        for (int u = 0; u < kMaxUnits; ++u)
            for (int k = 0; k < 4; ++k) byte(f.textures[u][k], p.textures[size_t(u)][size_t(k)]);
        for (int k = 0; k < 4; ++k) byte(f.primary[k], p.primary[size_t(k)]);
        Stage exact = s;
        Rgba constant{};
        for (int k = 0; k < 4; ++k) byte(exact.constant[k], constant[size_t(k)]);
        p.constants = {constant};
        const ColorInterval got = evaluateStage(exact, 0, f, f.primary, {});
        const Rgba want = chainBySpec({exact}, p, {});
        for (int k = 0; k < 4; ++k) {
            ASSERT_NEAR(got[k].lo, want[size_t(k)], 1e-12) << n << " channel " << k;
            ASSERT_NEAR(got[k].hi, want[size_t(k)], 1e-12) << n << " channel " << k;
        }
    }
}

}  // namespace
}  // namespace glassay::reference::dot3
