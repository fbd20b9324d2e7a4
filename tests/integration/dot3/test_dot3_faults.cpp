// Each dot3 fault (tests/fault_injector/faults_dot3.cpp) imitates a driver bug in the texture
// environment; the dot3 case aimed at that rule must fail under it, with a message naming the
// pixel, while the harmless one-unit readback change fails nothing and no other feature's case
// notices the dot3 faults.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "dot3_reasons.hpp"
#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

struct FaultCase {
    const char* fault;
    std::vector<const char*> mustFail;  // dot3 cases that check the rule the fault breaks
    Reason reason;
};

const FaultCase kFaults[] = {
    {"dot3-as-modulate",
     {"dot3.arb.dot3_rgb_scale1", "dot3.pipeline.flat_quad"},
     rule("DOT3_RGB(")},
    {"dot3-arb-unscaled",
     {"dot3.arb.dot3_rgb_scale2", "dot3.arb.dot3_rgba_scale4"},
     rule("RGB_SCALE 2|RGB_SCALE 4")},
    {"dot3-ext-scaled",
     {"dot3.ext.dot3_rgb_scale4", "dot3.ext.dot3_rgba_scale2"},
     rule("not multiplied by")},
    {"dot3-rgba-keeps-combine-alpha",
     {"dot3.arb.dot3_rgba_scale1", "dot3.ext.dot3_rgba_scale1"},
     alpha("DOT3_RGBA")},
    {"operand-one-minus-color-as-color", {"dot3.lattice.combine"}, rgb("ONE_MINUS_SRC_COLOR")},
    {"operand-src-alpha-as-color", {"dot3.lattice.combine"}, rgb("SRC_ALPHA")},
    {"operand-alpha-one-minus-ignored", {"dot3.lattice.combine"}, alpha("ONE_MINUS_SRC_ALPHA")},
    {"crossbar-reads-current-unit",
     {"dot3.lattice.crossbar", "dot3.interpolation.normalization_cube_map"},
     rule("crossbar")},
    {"previous-is-primary-color", {"dot3.arb.dot3_rgb_scale1"}, alpha("PREVIOUS")},
    {"constant-color-lost", {"dot3.lattice.combine"}, alpha("CONSTANT")},
    {"add-signed-unbiased", {"dot3.lattice.combine"}, alpha("ADD_SIGNED(")},
    {"add-biased", {"dot3.lattice.combine"}, alpha("ADD(")},
    {"subtract-reversed", {"dot3.lattice.combine"}, alpha("SUBTRACT(")},
    {"interpolate-weight-inverted", {"dot3.lattice.combine"}, alpha("INTERPOLATE(")},
    {"replace-reads-arg1", {"dot3.lattice.combine"}, rgb("REPLACE(")},
    {"modulate-ignores-arg1", {"dot3.pipeline.flat_quad"}, rule("MODULATE")},
    {"rgb-scale-ignored", {"dot3.lattice.combine"}, rgb(" x2| x4")},
    {"alpha-scale-ignored", {"dot3.arb.dot3_rgb_scale1"}, alpha(" x2| x4")},
    {"combine-primary-color-flat",
     {"dot3.pipeline.light_vectors", "dot3.interpolation.smooth_primitives"},
     rule("ShadeModel(SMOOTH)")},
    {"previous-on-unit0-reads-texture", {"dot3.lattice.unit0"}, rule("(PREVIOUS = PRIMARY_COLOR)")},
    {"flat-shading-first-vertex",
     {"dot3.interpolation.flat_light_vectors", "dot3.interpolation.flat_primitives"},
     rule("ShadeModel(FLAT)")},
    {"color-screen-linear",
     {"dot3.interpolation.perspective", "dot3.pipeline.perspective_quad"},
     rule("Frustum|perspective")},
};

// The same proofs on OpenGL ES 1.1 (gles1.dot3.*, EGL). Two faults have no ES case to fail:
// dot3-ext-scaled breaks the EXT tokens, which ES 1.1 does not have (its DOT3 is core,
// es_full_spec_1.1 3.7.12), and color-screen-linear imitates what ES 1.1 allows (3.5.1: colors
// may interpolate linearly in window coordinates), proven to pass below. texenvx-as-integer
// breaks the fixed-point entry points only ES has; its cases fail on the queries, not on pixels.
struct EsFaultCase {
    const char* fault;
    std::vector<const char*> mustFail;
    Reason reason;
    bool pixels = true;  // the failure names pixels (an image check), not a broken query
};

const EsFaultCase kEsFaults[] = {
    {"dot3-as-modulate",
     {"gles1.dot3.core.dot3_rgb_scale1", "gles1.dot3.pipeline.flat_quad",
      "gles1.dot3.fixed.dot3_rgb_scale2_texenvx"},
     rule("DOT3_RGB(")},
    {"dot3-arb-unscaled",
     {"gles1.dot3.core.dot3_rgb_scale2", "gles1.dot3.core.dot3_rgba_scale4",
      "gles1.dot3.fixed.dot3_rgba_scale4_texenvxv"},
     rule("RGB_SCALE 2|RGB_SCALE 4")},
    {"dot3-rgba-keeps-combine-alpha",
     {"gles1.dot3.core.dot3_rgba_scale1", "gles1.dot3.fixed.dot3_rgba_scale2_texenvxv"},
     alpha("DOT3_RGBA")},
    {"operand-one-minus-color-as-color",
     {"gles1.dot3.lattice.combine"},
     rgb("ONE_MINUS_SRC_COLOR")},
    {"operand-src-alpha-as-color", {"gles1.dot3.lattice.combine"}, rgb("SRC_ALPHA")},
    {"operand-alpha-one-minus-ignored",
     {"gles1.dot3.lattice.combine"},
     alpha("ONE_MINUS_SRC_ALPHA")},
    {"crossbar-reads-current-unit",
     {"gles1.dot3.lattice.crossbar", "gles1.dot3.interpolation.normalization_cube_map"},
     rule("crossbar")},
    {"previous-is-primary-color", {"gles1.dot3.core.dot3_rgb_scale1"}, alpha("PREVIOUS")},
    {"constant-color-lost",
     {"gles1.dot3.lattice.combine", "gles1.dot3.fixed.dot3_rgb_scale1_texenvx"},
     rule("CONSTANT")},
    {"add-signed-unbiased", {"gles1.dot3.lattice.combine"}, alpha("ADD_SIGNED(")},
    {"add-biased", {"gles1.dot3.lattice.combine"}, alpha("ADD(")},
    {"subtract-reversed", {"gles1.dot3.lattice.combine"}, alpha("SUBTRACT(")},
    {"interpolate-weight-inverted", {"gles1.dot3.lattice.combine"}, alpha("INTERPOLATE(")},
    {"replace-reads-arg1", {"gles1.dot3.lattice.combine"}, rgb("REPLACE(")},
    {"modulate-ignores-arg1", {"gles1.dot3.pipeline.flat_quad"}, rule("MODULATE")},
    {"rgb-scale-ignored", {"gles1.dot3.lattice.combine"}, rgb(" x2| x4")},
    {"alpha-scale-ignored",
     {"gles1.dot3.core.dot3_rgb_scale1", "gles1.dot3.fixed.dot3_rgb_scale1_texenvx"},
     alpha(" x2| x4")},
    {"combine-primary-color-flat",
     {"gles1.dot3.pipeline.light_vectors", "gles1.dot3.interpolation.smooth_primitives"},
     rule("ShadeModel(SMOOTH)")},
    {"previous-on-unit0-reads-texture",
     {"gles1.dot3.lattice.unit0"},
     rule("(PREVIOUS = PRIMARY_COLOR)")},
    {"flat-shading-first-vertex",
     {"gles1.dot3.interpolation.flat_light_vectors", "gles1.dot3.interpolation.flat_primitives"},
     rule("ShadeModel(FLAT)")},
    {"texenvx-as-integer",
     {"gles1.dot3.fixed.dot3_rgb_scale2_texenvx", "gles1.dot3.fixed.dot3_rgba_scale4_texenvxv"},
     rule("es_full_spec_1.1 2.1.2"),
     false},
};

const std::vector<std::string> kEs = {"--backend", "egl", "--api", "gles1"};

std::vector<std::string> esRun(const std::filesystem::path& dir) {
    std::vector<std::string> args = {"run", "--out", dir.string(), "--jobs", "2"};
    args.insert(args.end(), kEs.begin(), kEs.end());
    return args;
}

// Names the parameter in gtest's listings (its default printer dumps the struct's bytes).
void PrintTo(const FaultCase& fc, std::ostream* os) {
    *os << fc.fault;
}

void PrintTo(const EsFaultCase& fc, std::ostream* os) {
    *os << fc.fault;
}

std::string allFaults() {
    std::string s;
    for (const auto& f : kFaults) {
        if (!s.empty()) s += ',';
        s += f.fault;
    }
    return s;
}

class Dot3Fault : public ::testing::TestWithParam<FaultCase> {};

// The targeted cases only: the whole family under each of the 19 faults would cost minutes of
// llvmpipe shader compiles; that no other case is disturbed is shown once for all faults below.
TEST_P(Dot3Fault, FailsTheCaseThatChecksItsRule) {
    const FaultCase& fc = GetParam();
    const auto dir = freshDir(std::string("dot3-") + fc.fault);
    std::vector<std::string> args = {"run", "--out", dir.string(), "--jobs", "2"};
    for (const char* id : fc.mustFail) args.insert(args.end(), {"--filter", id});
    const Finished f = runGlassay(args, withFaults(fc.fault));
    EXPECT_EQ(f.exitCode, 1) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    for (const char* id : fc.mustFail) {
        const auto c = findCase(j, id);
        ASSERT_FALSE(c.is_null()) << id;
        EXPECT_EQ(c["status"], "fail") << id << ": " << c["message"];
        const std::string msg = c["message"];
        EXPECT_NE(msg.find("pixels (first at"), std::string::npos) << msg;
        EXPECT_NE(msg.find("ulp"), std::string::npos) << msg;
        EXPECT_TRUE(showsReason(msg, fc.reason)) << id;
    }
}

INSTANTIATE_TEST_SUITE_P(Faults, Dot3Fault, ::testing::ValuesIn(kFaults),
                         [](const ::testing::TestParamInfo<FaultCase>& info) {
                             std::string n = info.param.fault;
                             for (char& c : n)
                                 if (c == '-') c = '_';
                             return n;
                         });

class Dot3EsFault : public ::testing::TestWithParam<EsFaultCase> {};

TEST_P(Dot3EsFault, FailsTheEsCaseThatChecksItsRule) {
    const EsFaultCase& fc = GetParam();
    const auto dir = freshDir(std::string("dot3-es-") + fc.fault);
    std::vector<std::string> args = esRun(dir);
    for (const char* id : fc.mustFail) args.insert(args.end(), {"--filter", id});
    const Finished f = runGlassay(args, withFaults(fc.fault));
    EXPECT_EQ(f.exitCode, 1) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    for (const char* id : fc.mustFail) {
        const auto c = findCase(j, id);
        ASSERT_FALSE(c.is_null()) << id;
        EXPECT_EQ(c["status"], "fail") << id << ": " << c["message"];
        const std::string msg = c["message"];
        if (fc.pixels) {
            EXPECT_NE(msg.find("pixels (first at"), std::string::npos) << msg;
        }
        EXPECT_TRUE(showsReason(msg, fc.reason)) << id;
    }
}

INSTANTIATE_TEST_SUITE_P(EsFaults, Dot3EsFault, ::testing::ValuesIn(kEsFaults),
                         [](const ::testing::TestParamInfo<EsFaultCase>& info) {
                             std::string n = info.param.fault;
                             for (char& c : n)
                                 if (c == '-') c = '_';
                             return n;
                         });

// ES 1.1 lets colors interpolate linearly in window coordinates (es_full_spec_1.1 3.5.1): the
// fault that does so passes the perspective case there, which reports the choice.
TEST(Dot3EsFaults, ColorScreenLinearIsAllowedOnEs) {
    const auto dir = freshDir("dot3-es-color-screen-linear");
    std::vector<std::string> args = esRun(dir);
    args.insert(args.end(), {"--filter", "gles1.dot3.interpolation.perspective"});
    const Finished f = runGlassay(args, withFaults("color-screen-linear"));
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    const auto c = findCase(readJson(dir / "results.json"), "gles1.dot3.interpolation.perspective");
    ASSERT_FALSE(c.is_null());
    EXPECT_EQ(c["status"], "pass") << c["message"];
    const std::string choice = c["info"]["choice.color_interpolation"];
    EXPECT_EQ(choice.rfind("linear", 0), 0u) << choice;
}

// The harness's harmless faults change no ES verdict: every gles1.dot3 case that does not pass
// under one ends the same way without it (a genuine driver failure stays).
class Dot3EsHarmless : public ::testing::TestWithParam<const char*> {};

TEST_P(Dot3EsHarmless, ChangesNoEsVerdict) {
    const std::string fault = GetParam();
    const auto faulty = freshDir("dot3-es-" + fault), base = freshDir("dot3-es-base-" + fault);
    std::vector<std::string> args = esRun(faulty);
    args.insert(args.end(), {"--filter", "gles1.dot3.*"});
    runGlassay(args, withFaults(fault));
    const auto j = readJson(faulty / "results.json");
    EXPECT_GT(j["summary"]["pass"].get<int>(), 20);
    std::vector<std::string> again = esRun(base);
    for (const auto& c : j["cases"])
        if (c["status"] != "pass") again.insert(again.end(), {"--filter", c["id"]});
    if (again.size() == esRun(base).size()) return;
    runGlassay(again);
    const auto b = readJson(base / "results.json");
    for (const auto& c : j["cases"]) {
        if (c["status"] == "pass") continue;
        const auto ref = findCase(b, c["id"]);
        ASSERT_FALSE(ref.is_null()) << c["id"];
        EXPECT_EQ(c["status"], ref["status"]) << c["id"] << ": " << c["message"];
    }
}

INSTANTIATE_TEST_SUITE_P(Harmless, Dot3EsHarmless,
                         ::testing::Values("harmless-readback-ulp", "harmless-extra-finish",
                                           "harmless-renderer-suffix"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                             std::string n = info.param;
                             for (char& c : n)
                                 if (c == '-') c = '_';
                             return n;
                         });

// A proof holds only if the cases it needs to fail pass without the fault, under the same
// options: every targeted case, in one clean run per API.
template <class Table>
void expectTargetsPassClean(const Table& table, const std::string& name,
                            std::vector<std::string> args) {
    const auto dir = freshDir(name);
    args.insert(args.end(), {"--out", dir.string()});
    std::set<std::string> ids;
    for (const auto& fc : table)
        for (const char* id : fc.mustFail) ids.insert(id);
    for (const std::string& id : ids) args.insert(args.end(), {"--filter", id});
    const Finished f = runGlassay(args);
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    for (const std::string& id : ids) {
        const auto c = findCase(j, id);
        ASSERT_FALSE(c.is_null()) << id;
        EXPECT_EQ(c["status"], "pass") << id << ": " << c["message"];
    }
}

TEST(Dot3Faults, EveryTargetedCasePassesWithoutAFault) {
    expectTargetsPassClean(kFaults, "dot3-targets-clean", {"run", "--jobs", "2"});
}

TEST(Dot3EsFaults, EveryTargetedCasePassesWithoutAFault) {
    std::vector<std::string> args = {"run", "--jobs", "2"};
    args.insert(args.end(), kEs.begin(), kEs.end());
    expectTargetsPassClean(kEsFaults, "dot3-es-targets-clean", args);
}

TEST(Dot3Faults, HarmlessReadbackUlpFailsNoDot3Case) {
    const auto dir = freshDir("dot3-harmless");
    const Finished f =
        runGlassay({"run", "--out", dir.string(), "--filter", "dot3.*", "--jobs", "2"},
                   withFaults("harmless-readback-ulp"));
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    EXPECT_EQ(j["summary"]["fail"], 0);
    EXPECT_GT(j["summary"]["pass"].get<int>(), 20);
}

// All dot3 faults at once change nothing for the other features: every one of their cases that
// does not pass under them ends the same way without any fault (a genuine driver failure of
// theirs stays theirs). Only those cases are run a second time.
TEST(Dot3Faults, OtherFeaturesDoNotNotice) {
    const auto faulty = freshDir("dot3-others-faulty"), base = freshDir("dot3-others-base");
    const Finished f = runGlassay({"run", "--out", faulty.string(), "--filter", "cubemap.*",
                                   "--filter", "aniso.*", "--filter", "stencil.*", "--jobs", "2"},
                                  withFaults(allFaults()));
    const auto j = readJson(faulty / "results.json");
    ASSERT_GT(j["cases"].size(), 0u) << f.err;
    std::vector<std::string> args = {"run", "--out", base.string(), "--jobs", "2"};
    for (const auto& c : j["cases"])
        if (c["status"] != "pass") args.insert(args.end(), {"--filter", c["id"]});
    if (args.size() == 5) return;  // everything passed under the faults
    runGlassay(args);
    const auto b = readJson(base / "results.json");
    for (const auto& c : j["cases"]) {
        if (c["status"] == "pass") continue;
        const auto ref = findCase(b, c["id"]);
        ASSERT_FALSE(ref.is_null()) << c["id"];
        EXPECT_EQ(c["status"], ref["status"]) << c["id"] << ": " << c["message"];
    }
}

}  // namespace
}  // namespace glassay::testing
