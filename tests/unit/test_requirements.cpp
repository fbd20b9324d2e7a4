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

TEST(Requirements, AnyOfListsTheAlternativesAsWritten) {
    const Requirements cube = anyOf(glVersion(1, 3), extension("GL_ARB_texture_cube_map"));
    EXPECT_EQ(cube, kCube.requiresAnyOf);
}

TEST(Requirements, AllOfTakesTheHighestVersionAndEveryExtensionOfEachCombination) {
    const Requirements crossbar =
        anyOf(glVersion(1, 4), allOf(glVersion(1, 3), extension("GL_ARB_texture_env_crossbar")));
    const Requirements written = {{{1, 4}, {}}, {{1, 3}, {"GL_ARB_texture_env_crossbar"}}};
    EXPECT_EQ(crossbar, written);
    // allOf distributes over alternatives: (A or B) and C is (A and C) or (B and C).
    const Requirements samplers =
        allOf(anyOf(extension("GL_ARB_texture_filter_anisotropic"),
                    extension("GL_EXT_texture_filter_anisotropic")),
              anyOf(glVersion(3, 3), extension("GL_ARB_sampler_objects")));
    const Requirements distributed = {
        {{3, 3}, {"GL_ARB_texture_filter_anisotropic"}},
        {{1, 0}, {"GL_ARB_texture_filter_anisotropic", "GL_ARB_sampler_objects"}},
        {{3, 3}, {"GL_EXT_texture_filter_anisotropic"}},
        {{1, 0}, {"GL_EXT_texture_filter_anisotropic", "GL_ARB_sampler_objects"}}};
    EXPECT_EQ(samplers, distributed);
}

TEST(Version, ParsesDesktopAndEsStrings) {
    EXPECT_EQ(gl::parseVersion("4.5 (Compatibility Profile) Mesa 22.3.6"), (gl::Version{4, 5}));
    EXPECT_EQ(gl::parseVersion("3.3.0 NVIDIA 550.54"), (gl::Version{3, 3}));
    EXPECT_EQ(gl::parseVersion("OpenGL ES 3.2 Mesa"), (gl::Version{3, 2}));
    EXPECT_EQ(gl::parseVersion(""), (gl::Version{0, 0}));
}

}  // namespace
}  // namespace glassay
