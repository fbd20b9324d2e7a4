#include <gtest/gtest.h>

#include <set>

#include "cases/all_cases.hpp"
#include "harness/registry.hpp"

namespace glassay {
namespace {

Verdict noop(CaseContext&) {
    return Verdict::pass();
}

Registry sample() {
    Registry r;
    r.add({"cubemap.faces.pos_x", "d", {}}, noop);
    r.add({"cubemap.texgen.reflection_map", "d", {}}, noop);
    r.add({"stencil.zpass.invert", "d", {}}, noop);
    return r;
}

std::vector<std::string> ids(const std::vector<const Case*>& cases) {
    std::vector<std::string> out;
    for (const Case* c : cases) out.push_back(c->info.id);
    return out;
}

TEST(Filter, StarCrossesDotsAndMatchesTheWholeId) {
    EXPECT_TRUE(globMatches("cubemap.*", "cubemap.faces.pos_x"));
    EXPECT_TRUE(globMatches("*.pos_?", "cubemap.faces.pos_x"));
    EXPECT_TRUE(globMatches("cubemap.[ft]*", "cubemap.texgen.reflection_map"));
    EXPECT_FALSE(globMatches("cubemap", "cubemap.faces.pos_x"));
    EXPECT_FALSE(globMatches("faces", "cubemap.faces.pos_x"));
}

TEST(Filter, NoneSelectsAllInRegistryOrder) {
    const Registry r = sample();
    EXPECT_EQ(ids(r.select({})),
              (std::vector<std::string>{"cubemap.faces.pos_x", "cubemap.texgen.reflection_map",
                                        "stencil.zpass.invert"}));
}

TEST(Filter, SeveralAreOred) {
    const Registry r = sample();
    const std::vector<std::string> globs = {"stencil.*", "*.faces.*"};
    EXPECT_EQ(ids(r.select(globs)),
              (std::vector<std::string>{"cubemap.faces.pos_x", "stencil.zpass.invert"}));
    const std::vector<std::string> none = {"aniso.*"};
    EXPECT_TRUE(r.select(none).empty());
}

TEST(Registry, RejectsMalformedUnknownAndDuplicateIds) {
    Registry r = sample();
    EXPECT_THROW(r.add({"cubemap.only_two", "d", {}}, noop), std::logic_error);
    EXPECT_THROW(r.add({"Cubemap.a.b", "d", {}}, noop), std::logic_error);
    EXPECT_THROW(r.add({"texture.a.b", "d", {}}, noop), std::logic_error);
    EXPECT_THROW(r.add({"cubemap.faces.pos_x", "d", {}}, noop), std::logic_error);
    EXPECT_THROW(r.add({"cubemap.a.b", "", {}}, noop), std::logic_error);
}

TEST(Registry, TheSuiteHasLimitsCasesForEveryFeature) {
    Registry r;
    cases::addAll(r);
    std::set<std::string> features;
    for (const Case& c : r.all())
        if (c.info.id.find(".limits.") != std::string::npos) features.insert(c.feature());
    EXPECT_EQ(features, (std::set<std::string>{"aniso", "cubemap", "dot3", "stencil"}));
}

}  // namespace
}  // namespace glassay
