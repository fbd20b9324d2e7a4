// --images: a case's images are written at once (all), held until the verdict and written only
// when it does not pass (failing), or never (none); each time goes to the Artifacts phase.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "harness/case.hpp"

namespace glassay {
namespace {

namespace fs = std::filesystem;

class ImagePolicyTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("glassay-image-policy-" +
                std::to_string(::testing::UnitTest::GetInstance()->current_test_info()->line()));
        fs::remove_all(dir_);
        api_.Finish = [] {};
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Saves one PNG, then reports the verdict: whether the file exists afterwards.
    bool keptAfter(ImagePolicy policy, Status verdict, reports::Timing* timing = nullptr) {
        CaseContext ctx(api_, info_, 8, 8, dir_.string(), "cases/x", policy);
        ctx.savePng("actual", core::Image8(8, 8, 4));
        ctx.keepHeldImages(verdict);
        if (timing) *timing = ctx.timing();
        const bool listed = ctx.artifacts().count("actual") == 1;
        EXPECT_EQ(listed, fs::exists(dir_ / "actual.png"));
        return fs::exists(dir_ / "actual.png");
    }

    fs::path dir_;
    gl::Api api_;
    const gl::Info info_;
};

TEST_F(ImagePolicyTest, AllWritesEveryImage) {
    EXPECT_TRUE(keptAfter(ImagePolicy::All, Status::Pass));
}

TEST_F(ImagePolicyTest, FailingWritesOnlyWhenTheCaseDoesNotPass) {
    EXPECT_FALSE(keptAfter(ImagePolicy::Failing, Status::Pass));
    EXPECT_TRUE(keptAfter(ImagePolicy::Failing, Status::Warn));
    EXPECT_TRUE(keptAfter(ImagePolicy::Failing, Status::Fail));
}

TEST_F(ImagePolicyTest, NoneWritesNothing) {
    EXPECT_FALSE(keptAfter(ImagePolicy::None, Status::Fail));
}

TEST_F(ImagePolicyTest, WritingIsChargedToTheArtifactsPhase) {
    reports::Timing t;
    keptAfter(ImagePolicy::All, Status::Pass, &t);
    EXPECT_GT(t.artifacts_s, 0.0);
    EXPECT_EQ(t.analysis_s + t.reference_s + t.render_s, 0.0);
}

TEST(ImagePolicyNames, RoundTrip) {
    for (ImagePolicy p : {ImagePolicy::All, ImagePolicy::Failing, ImagePolicy::None})
        EXPECT_EQ(imagePolicyFromString(toString(p)), p);
    EXPECT_FALSE(imagePolicyFromString("some").has_value());
}

}  // namespace
}  // namespace glassay
