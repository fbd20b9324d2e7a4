// The memo returns a kept result only for the very same input bytes, and forgets the least
// recently used results first.
#include <gtest/gtest.h>

#include <vector>

#include "harness/reference_memo.hpp"

namespace glassay {
namespace {

TEST(ReferenceMemo, SameInputsHitAndOtherInputsCompute) {
    ReferenceMemo memo;
    int computed = 0;
    auto square = [&](int x) {
        return memo.get(MemoKey("square").add(x), [&] {
            ++computed;
            return std::vector<int>{x * x};
        });
    };
    EXPECT_EQ(square(3)->front(), 9);
    EXPECT_EQ(square(3)->front(), 9);
    EXPECT_EQ(square(4)->front(), 16);
    EXPECT_EQ(computed, 2);
    EXPECT_EQ(memo.hits(), 1);
    EXPECT_EQ(memo.misses(), 2);
}

TEST(ReferenceMemo, TheComputationNameAndEveryInputByteAreInTheKey) {
    const std::vector<double> a = {1.0, 2.0}, b = {1.0, 2.0000000000000004};
    EXPECT_NE(MemoKey("f").add(a).bytes(), MemoKey("f").add(b).bytes());
    EXPECT_NE(MemoKey("f").add(a).bytes(), MemoKey("g").add(a).bytes());
    // Lengths are part of the key: ("ab", "c") is not ("a", "bc").
    EXPECT_NE(MemoKey("f").add("ab").add("c").bytes(), MemoKey("f").add("a").add("bc").bytes());
    EXPECT_EQ(MemoKey("f").add(a).add(7).bytes(), MemoKey("f").add(a).add(7).bytes());
}

TEST(ReferenceMemo, LeastRecentlyUsedGoesFirst) {
    ReferenceMemo memo(true, 2);
    int computed = 0;
    auto get = [&](int x) {
        return *memo.get(MemoKey("id").add(x), [&] {
            ++computed;
            return x;
        });
    };
    get(1);
    get(2);
    get(1);  // 1 is now the most recent
    get(3);  // evicts 2
    EXPECT_EQ(computed, 3);
    get(1);
    EXPECT_EQ(computed, 3);
    get(2);
    EXPECT_EQ(computed, 4);
}

TEST(ReferenceMemo, TheByteBudgetEvictsAndAnOversizedResultIsNotKept) {
    ReferenceMemo memo(true, 16, 100);
    int computed = 0;
    auto get = [&](int x, std::size_t bytes) {
        return *memo.get(
            MemoKey("id").add(x),
            [&] {
                ++computed;
                return x;
            },
            [&](int) { return bytes; });
    };
    get(1, 60);
    get(2, 60);  // 120 > 100: 1 goes
    get(2, 60);
    EXPECT_EQ(computed, 2);
    get(1, 60);
    EXPECT_EQ(computed, 3);
    get(9, 200);
    get(9, 200);
    EXPECT_EQ(computed, 5);
}

TEST(ReferenceMemo, DisabledComputesEveryTime) {
    ReferenceMemo memo(false);
    int computed = 0;
    for (int i = 0; i < 3; ++i) memo.get(MemoKey("k"), [&] { return ++computed; });
    EXPECT_EQ(computed, 3);
    EXPECT_EQ(memo.hits(), 0);
}

}  // namespace
}  // namespace glassay
