// Phase scopes nest without counting any time twice: a readback inside a render scope is
// charged to readback only.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "harness/case.hpp"

namespace glassay {
namespace {

TEST(PhaseScope, NestedTimeGoesToTheInnermostPhaseOnly) {
    gl::Api api;
    api.Finish = [] {};
    const gl::Info info;
    CaseContext ctx(api, info, 16, 16, "", "");
    const auto start = std::chrono::steady_clock::now();
    {
        auto render = ctx.phase(Phase::Render);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        {
            auto readback = ctx.phase(Phase::Readback);
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const reports::Timing& t = ctx.timing();
    EXPECT_GE(t.readback_s, 0.030);
    EXPECT_GE(t.render_s, 0.030);
    EXPECT_LE(t.render_s + t.readback_s, wall);
    EXPECT_EQ(t.setup_s, 0.0);
}

}  // namespace
}  // namespace glassay
