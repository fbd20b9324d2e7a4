// A real GoogleTest binary (Debian's googletest), whose output shapes glassay's gtest mode must
// have: one test passes, one fails, one skips. Its own main: gtest_main's banner line would be
// neither a group nor a test in a listing.
#include <gtest/gtest.h>

TEST(Sample, Passes) {
    EXPECT_EQ(1, 1);
}
TEST(Sample, Fails) {
    EXPECT_EQ(1, 2) << "one is not two";
}
TEST(Sample, Skips) {
    GTEST_SKIP() << "not here";
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
