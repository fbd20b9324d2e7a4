// Each stencil fault makes the stencil cases aimed at its rule fail, with a message naming the
// rule; all of them together fail no case of another feature; the harmless one-unit readback
// fault fails no stencil case. Runs are filtered to the cases each proof needs, to stay fast.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

struct FaultProof {
    const char* fault;
    std::vector<std::string> mustFail;       // stencil case ids
    const char* messagePart;                 // what the first failing case's message must name
    std::vector<std::string> mustPass = {};  // cases the fault must leave alone
    bool namesAPixel = true;                 // false for state and error checks
};

// gtest prints the parameter in test names and failures: the fault's name says it all.
void PrintTo(const FaultProof& p, std::ostream* os) {
    *os << p.fault;
}

const FaultProof kProofs[] = {
    {"stencil-invert-as-incr",
     {"stencil.volume.invert_back_then_front", "stencil.volume.invert_one_pass"},
     "INVERT on depth pass",
     {}},
    {"stencil-incr-wrap-saturates",
     {"stencil.layers.wrap_300", "stencil.volume.two_sided_gl20"},
     "EXT_stencil_wrap"},
    {"stencil-decr-wrap-saturates",
     {"stencil.volume.zpass_wrap_back_first", "stencil.volume.two_sided_gl20"},
     "mod 256"},
    {"stencil-incr-wraps", {"stencil.layers.saturate_300"}, "min(255, front)"},
    {"stencil-dppass-uses-dpfail", {"stencil.volume.zpass_incr_decr"}, "on depth pass"},
    {"stencil-dpfail-dropped",
     {"stencil.volume.zfail_depth_clamp", "stencil.volume.zfail_infinite_far"},
     "on depth fail"},
    {"stencil-separate-faces-swapped",
     {"stencil.volume.two_sided_gl20", "stencil.volume.two_sided_ati",
      "stencil.volume.zfail_two_sided_ati", "stencil.semantics.faces_ati"},
     "StencilOpSeparate"},
    {"stencil-active-face-ignored",
     {"stencil.volume.two_sided_ext", "stencil.volume.zfail_two_sided_ext",
      "stencil.semantics.faces_ext"},
     "ActiveStencilFaceEXT"},
    {"stencil-two-side-ignores-front-face",
     {"stencil.volume.two_sided_front_face_cw"},
     "FrontFace(CW)",
     {"stencil.volume.two_sided_gl20"}},
    {"stencil-write-mask-ignored",
     {"stencil.volume.invert_write_mask", "stencil.semantics.write_masks"},
     "StencilMask"},
    // The semantics lattice: each op, slot, mask, reference and face rule.
    {"stencil-decr-wraps", {"stencil.semantics.ops"}, "op DECR under"},
    {"stencil-zero-keeps", {"stencil.semantics.ops"}, "op ZERO under"},
    {"stencil-sfail-uses-dpfail", {"stencil.semantics.ops"}, "sfail op"},
    {"stencil-value-mask-ignored",
     {"stencil.semantics.funcs", "stencil.semantics.faces_gl20"},
     "StencilFunc"},
    {"stencil-ref-not-clamped", {"stencil.semantics.funcs"}, ", 300, "},
    {"stencil-replace-uses-masked-ref", {"stencil.semantics.replace_ref"}, "op REPLACE"},
    {"stencil-less-as-lequal", {"stencil.semantics.funcs"}, "under LESS"},
    {"stencil-bad-func-accepted",
     {"stencil.limits.invalid_enums", "stencil.limits.invalid_enums_gl20",
      "stencil.limits.invalid_enums_ati"},
     "where the spec demands GL_INVALID_ENUM",
     {"stencil.semantics.funcs"},
     false},
    {"stencil-invert-ignores-write-mask",
     {"stencil.semantics.write_masks", "stencil.volume.invert_write_mask"},
     "StencilMask",
     {"stencil.semantics.ops"}},
    {"stencil-back-state-to-both-faces", {"stencil.semantics.faces_gl20"}, "front-facing"},
    {"stencil-two-side-disable-ignored",
     {"stencil.semantics.faces_ext"},
     "TWO_SIDE_EXT disabled",
     {"stencil.volume.two_sided_ext"}},
};

std::vector<std::string> filters(const std::vector<std::string>& ids) {
    std::vector<std::string> args;
    for (const auto& id : ids) {
        args.push_back("--filter");
        args.push_back(id);
    }
    return args;
}

// `jobs`: one worker for a handful of cases (each worker pays for a context and shader compiles).
nlohmann::json run(const std::string& name, std::vector<std::string> args, const Env& env,
                   const char* jobs = "2") {
    args.insert(args.begin(), {"--jobs", jobs});
    return runForResults(name, args, env);
}

class StencilFault : public ::testing::TestWithParam<FaultProof> {};

TEST_P(StencilFault, FailsTheCasesAimedAtItsRule) {
    const FaultProof& p = GetParam();
    std::vector<std::string> ids = p.mustFail;
    ids.insert(ids.end(), p.mustPass.begin(), p.mustPass.end());
    // A smaller framebuffer keeps the proof quick; the cases' checks do not depend on its size.
    std::vector<std::string> args = filters(ids);
    args.insert(args.end(), {"--size", "128x96"});
    const auto j = run(p.fault, args, withFaults(p.fault), "1");
    for (const auto& id : p.mustFail) {
        const auto c = findCase(j, id);
        ASSERT_FALSE(c.is_null()) << id;
        EXPECT_EQ(c["status"], "fail") << id << ": " << c["message"];
        const std::string message = c["message"];
        EXPECT_NE(message.find(p.messagePart), std::string::npos) << id << ": " << message;
        // Where it broke: every pixel check's message names its first wrong pixel.
        if (p.namesAPixel) {
            EXPECT_NE(message.find("(first at"), std::string::npos) << message;
        }
    }
    for (const auto& id : p.mustPass) EXPECT_EQ(findCase(j, id)["status"], "pass") << id;
}

INSTANTIATE_TEST_SUITE_P(Each, StencilFault, ::testing::ValuesIn(kProofs), [](const auto& info) {
    std::string n = info.param.fault;
    for (char& ch : n)
        if (ch == '-') ch = '_';
    return n;
});

TEST(StencilFaults, TogetherFailNoCaseOfAnotherFeature) {
    std::string all;
    for (const auto& p : kProofs) {
        if (!all.empty()) all += ',';
        all += p.fault;
    }
    const std::vector<std::string> others = {"--filter", "cubemap.*", "--filter", "aniso.*",
                                             "--filter", "dot3.*",    "--size",   "128x96"};
    const auto faulted = run("others-faulted", others, withFaults(all));
    std::vector<std::string> failing;
    for (const auto& c : faulted["cases"])
        if (c["status"] != "pass" && c["status"] != "skip") failing.push_back(c["id"]);
    if (failing.empty()) return;
    // Another feature's case failing on its own (a driver deviation, work in progress) is not
    // this family's doing: it must fail the same way without the faults.
    std::vector<std::string> args = filters(failing);
    args.insert(args.end(), {"--size", "128x96"});
    const auto plain = run("others-plain", args, {});
    for (const auto& id : failing)
        EXPECT_EQ(findCase(plain, id)["status"], findCase(faulted, id)["status"])
            << id << " fails only under the stencil faults: " << findCase(faulted, id)["message"];
}

TEST(StencilFaults, AWrongMaskShowsInTheShadowedImage) {
    const auto j = run("shade", {"--filter", "stencil.shade.*", "--size", "128x96"},
                       withFaults("stencil-invert-as-incr"), "1");
    for (const char* id :
         {"stencil.shade.overlay", "stencil.shade.volume_again", "stencil.shade.multipass"}) {
        const auto c = findCase(j, id);
        EXPECT_EQ(c["status"], "fail") << id;
        EXPECT_NE(std::string(c["message"]).find("off the composite"), std::string::npos) << id;
    }
}

TEST(StencilFaults, HarmlessReadbackUlpFailsNoStencilCase) {
    const auto j = run("harmless", {"--filter", "stencil.*"}, withFaults("harmless-readback-ulp"));
    EXPECT_GT(j["cases"].size(), 20u);
    for (const auto& c : j["cases"])
        EXPECT_TRUE(c["status"] == "pass" || c["status"] == "skip")
            << c["id"] << ": " << c["status"] << " " << c["message"];
}

}  // namespace
}  // namespace glassay::testing
