// The reference stencil test and ops (glspec21 4.1.5, 4.2.2, EXT_stencil_wrap) and the lattice.
#include <gtest/gtest.h>

#include <set>

#include "reference/stencil/lattice.hpp"
#include "reference/stencil/stencil_ops.hpp"

namespace glassay::reference::stencil {
namespace {

TEST(StencilOps, SaturateAndWrapAtTheEnds) {
    EXPECT_EQ(applyOp(Op::Incr, 255, 0, ReplaceRef::Clamped), 255);
    EXPECT_EQ(applyOp(Op::Decr, 0, 0, ReplaceRef::Clamped), 0);
    EXPECT_EQ(applyOp(Op::IncrWrap, 255, 0, ReplaceRef::Clamped), 0);
    EXPECT_EQ(applyOp(Op::DecrWrap, 0, 0, ReplaceRef::Clamped), 255);
    EXPECT_EQ(applyOp(Op::Incr, 7, 0, ReplaceRef::Clamped), 8);
    EXPECT_EQ(applyOp(Op::Invert, 0x5A, 0, ReplaceRef::Clamped), 0xA5);
    EXPECT_EQ(applyOp(Op::Zero, 9, 0, ReplaceRef::Clamped), 0);
    EXPECT_EQ(applyOp(Op::Keep, 9, 0, ReplaceRef::Clamped), 9);
}

TEST(StencilOps, ReplaceClampsOrKeepsLowBitsOfOutOfRangeReferences) {
    EXPECT_EQ(applyOp(Op::Replace, 1, 0xC3, ReplaceRef::Clamped), 0xC3);
    EXPECT_EQ(applyOp(Op::Replace, 1, 300, ReplaceRef::Clamped), 255);
    EXPECT_EQ(applyOp(Op::Replace, 1, 300, ReplaceRef::LowBits), 44);
    EXPECT_EQ(applyOp(Op::Replace, 1, -1, ReplaceRef::Clamped), 0);
    EXPECT_EQ(applyOp(Op::Replace, 1, -1, ReplaceRef::LowBits), 255);
}

TEST(StencilOps, ComparesMaskedClampedRefAgainstMaskedStoredValue) {
    FaceState s;
    s.func = Func::Less;  // ref < stored
    s.ref = 10;
    EXPECT_TRUE(stencilPasses(s, 11));
    EXPECT_FALSE(stencilPasses(s, 10));
    s.func = Func::Lequal;
    EXPECT_TRUE(stencilPasses(s, 10));
    s.func = Func::Equal;
    s.ref = 0x5A;
    s.valueMask = 0xFFFFFF0F;  // only the low 8 bits count: 0x0F
    EXPECT_TRUE(stencilPasses(s, 0xFA));
    EXPECT_FALSE(stencilPasses(s, 0xFB));
    s.ref = 300;  // clamped to 255
    s.valueMask = ~0u;
    EXPECT_TRUE(stencilPasses(s, 255));
    s.ref = -5;  // clamped to 0
    EXPECT_TRUE(stencilPasses(s, 0));
    s.func = Func::Never;
    EXPECT_FALSE(stencilPasses(s, 0));
}

TEST(StencilOps, OutcomePicksTheSlotAndAppliesTheWriteMask) {
    FaceState s{Func::Gequal, 0x80, ~0u, Op::Invert, Op::Zero, Op::IncrWrap, 0x0F};
    // 0x80 >= 0x90 fails: sfail INVERT, only the low nibble written.
    FragmentOutcome o = stencilFragment(s, 0x90, true);
    EXPECT_EQ(o.slot, Slot::Sfail);
    EXPECT_EQ(o.value, 0x9F);
    EXPECT_FALSE(o.colorWritten);
    o = stencilFragment(s, 0x7F, false);
    EXPECT_EQ(o.slot, Slot::Dpfail);
    EXPECT_EQ(o.value, 0x70);
    EXPECT_FALSE(o.colorWritten);
    o = stencilFragment(s, 0x7F, true);
    EXPECT_EQ(o.slot, Slot::Dppass);
    EXPECT_EQ(o.value, 0x70);  // 0x7F + 1 = 0x80, low nibble 0
    EXPECT_TRUE(o.colorWritten);
}

TEST(Lattice, EveryTileHoldsEveryStartValueOnBothDepthSides) {
    const Lattice l{96, 48};
    ASSERT_EQ(l.tileCount(), 9);
    for (int i = 0; i < l.tileCount(); ++i) {
        const core::Rect r = l.tile(i);
        std::set<int> fail, pass;
        for (int y = r.y; y < r.y + r.height; ++y)
            for (int x = r.x; x < r.x + r.width; ++x)
                (Lattice::depthPasses(x, y) ? pass : fail).insert(Lattice::start(x, y));
        EXPECT_EQ(fail.size(), 256u) << i;
        EXPECT_EQ(pass.size(), 256u) << i;
    }
}

TEST(Lattice, ExpectationLeavesUndrawnPixelsAtTheirStartValue) {
    const Lattice l{70, 20};  // two tiles and a strip nothing is drawn over
    FaceState zero;
    zero.sfail = zero.dpfail = zero.dppass = Op::Zero;
    const FaceState states[] = {zero};
    const LatticeExpectation e = expectLattice(l, states);
    EXPECT_EQ(e.stencil.at(5, 5), 0);
    EXPECT_EQ(e.stencil.at(40, 5), Lattice::start(40, 5));
    EXPECT_EQ(e.stencil.at(65, 18), Lattice::start(65, 18));
    EXPECT_EQ(e.slot.at(40, 5), 255);
    EXPECT_EQ(e.written.at(20, 3), 1);  // right half: depth passes
    EXPECT_EQ(e.written.at(3, 3), 0);
}

}  // namespace
}  // namespace glassay::reference::stencil
