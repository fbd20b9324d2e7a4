#include <gtest/gtest.h>

#include "harness/gl/info.hpp"
#include "harness/runner/execute_case.hpp"

namespace glassay {
namespace {

gl::Info context(int major, int minor, std::set<std::string> extensions) {
    gl::Info i;
    i.version = {major, minor};
    i.extensions = std::move(extensions);
    return i;
}

const CaseInfo kCube = {
    "cubemap.limits.x", "d", {{{1, 3}, {}}, {{1, 0}, {"GL_ARB_texture_cube_map"}}}};

TEST(Requirements, AnyAlternativeSuffices) {
    EXPECT_EQ(runner::unmetRequirement(kCube, context(1, 3, {})), "");
    EXPECT_EQ(runner::unmetRequirement(kCube, context(1, 2, {"GL_ARB_texture_cube_map"})), "");
    EXPECT_EQ(runner::unmetRequirement({"a.b.c", "d", {}}, context(1, 0, {})), "");
}

TEST(Requirements, TheSkipReasonNamesEveryAlternativeAndTheContext) {
    EXPECT_EQ(runner::unmetRequirement(kCube, context(1, 2, {"GL_EXT_texture_cube_map"})),
              "needs GL 1.3 or GL 1.0 with GL_ARB_texture_cube_map; the context is GL 1.2 "
              "without it");
}

TEST(Requirements, AllExtensionsOfAnAlternativeAreNeeded) {
    const CaseInfo dot3 = {
        "dot3.a.b", "d", {{{1, 0}, {"GL_EXT_texture_env_combine", "GL_EXT_texture_env_dot3"}}}};
    EXPECT_NE(runner::unmetRequirement(dot3, context(4, 5, {"GL_EXT_texture_env_combine"})), "");
    EXPECT_EQ(runner::unmetRequirement(
                  dot3, context(1, 1, {"GL_EXT_texture_env_combine", "GL_EXT_texture_env_dot3"})),
              "");
}

TEST(Version, ParsesDesktopAndEsStrings) {
    EXPECT_EQ(gl::parseVersion("4.5 (Compatibility Profile) Mesa 22.3.6"), (gl::Version{4, 5}));
    EXPECT_EQ(gl::parseVersion("3.3.0 NVIDIA 550.54"), (gl::Version{3, 3}));
    EXPECT_EQ(gl::parseVersion("OpenGL ES 3.2 Mesa"), (gl::Version{3, 2}));
    EXPECT_EQ(gl::parseVersion(""), (gl::Version{0, 0}));
}

}  // namespace
}  // namespace glassay
