// Each stencil fault makes the stencil cases aimed at its rule fail, with a message naming the
// rule; all of them together fail no case of another feature; the harmless one-unit readback
// fault fails no stencil case. The same on OpenGL ES 1.1 for the faults ES can meet. Runs are
// filtered to the cases each proof needs, to stay fast.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "stencil_proofs.hpp"

namespace glassay::testing::stencil_proofs {
namespace {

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
     {"stencil.volume.invert_write_mask", "stencil.semantics.write_masks",
      "stencil.readback.scissored_clears"},
     "StencilMask"},
    // The semantics lattice: each op, slot, mask, reference and face rule.
    {"stencil-decr-wraps", {"stencil.semantics.ops"}, "op DECR under"},
    {"stencil-zero-keeps", {"stencil.semantics.ops"}, "op ZERO under"},
    {"stencil-sfail-uses-dpfail", {"stencil.semantics.ops"}, "sfail op"},
    // The colour-pass readback compares with StencilFunc(EQUAL, bit, bit): compared with
    // ReadPixels(STENCIL_INDEX), it shows the dropped mask too.
    {"stencil-value-mask-ignored",
     {"stencil.semantics.funcs", "stencil.semantics.faces_gl20", "stencil.readback.all_values"},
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
    {"stencil-masked-clear-zeroes",
     {"stencil.limits.clear_readback", "stencil.readback.scissored_clears"},
     "Clear honours scissor and mask",
     {"stencil.readback.all_values", "stencil.readback.masked_writes"}},
    {"stencil-two-side-disable-ignored",
     {"stencil.semantics.faces_ext"},
     "TWO_SIDE_EXT disabled",
     {"stencil.volume.two_sided_ext"}},
};

// The same proofs on OpenGL ES 1.1 for every fault whose entry points ES has: the one-sided
// glStencilOp, glStencilFunc and glStencilMask are ES 1.1's own (es_full_spec_1.1 4.1.5), so these
// faults apply there as they are. Messages cite the ES sections.
const FaultProof kEsProofs[] = {
    {"stencil-invert-as-incr",
     {"gles1.stencil.volume.invert_back_then_front", "gles1.stencil.volume.invert_one_pass"},
     "INVERT on depth pass"},
    {"stencil-incr-wrap-saturates", {"gles1.stencil.layers.wrap_300"}, "OES_stencil_wrap"},
    {"stencil-decr-wrap-saturates", {"gles1.stencil.volume.zpass_wrap_back_first"}, "mod 256"},
    {"stencil-incr-wraps", {"gles1.stencil.layers.saturate_300"}, "min(255, front)"},
    {"stencil-dppass-uses-dpfail", {"gles1.stencil.volume.zpass_incr_decr"}, "on depth pass"},
    // z-fail without DEPTH_CLAMP, which ES 1.1 lacks: volumes to infinity, far plane at infinity.
    {"stencil-dpfail-dropped",
     {"gles1.stencil.volume.zfail_infinite_far",
      "gles1.stencil.volume.zfail_eye_inside_infinite_far"},
     "on depth fail"},
    {"stencil-write-mask-ignored",
     {"gles1.stencil.volume.invert_write_mask", "gles1.stencil.semantics.write_masks"},
     "StencilMask"},
    {"stencil-decr-wraps", {"gles1.stencil.semantics.ops"}, "op DECR under"},
    {"stencil-zero-keeps", {"gles1.stencil.semantics.ops"}, "op ZERO under"},
    {"stencil-sfail-uses-dpfail", {"gles1.stencil.semantics.ops"}, "sfail op"},
    // On ES the readback itself goes through StencilFunc(EQUAL, bit, bit): the fault reaches it.
    {"stencil-value-mask-ignored",
     {"gles1.stencil.semantics.funcs", "gles1.stencil.readback.all_values"},
     "StencilFunc"},
    {"stencil-ref-not-clamped", {"gles1.stencil.semantics.funcs"}, ", 300, "},
    {"stencil-replace-uses-masked-ref", {"gles1.stencil.semantics.replace_ref"}, "op REPLACE"},
    {"stencil-less-as-lequal", {"gles1.stencil.semantics.funcs"}, "under LESS"},
    {"stencil-bad-func-accepted",
     {"gles1.stencil.limits.invalid_enums"},
     "where the spec demands GL_INVALID_ENUM",
     {"gles1.stencil.semantics.funcs"},
     false},
    {"stencil-invert-ignores-write-mask",
     {"gles1.stencil.semantics.write_masks", "gles1.stencil.volume.invert_write_mask"},
     "StencilMask",
     {"gles1.stencil.semantics.ops"}},
    {"stencil-masked-clear-zeroes",
     {"gles1.stencil.readback.scissored_clears"},
     "Clear honours scissor and mask",
     {"gles1.stencil.readback.masked_writes"}},
};

// The faults whose entry points ES 1.1 does not have (separate and two-sided stencil).
constexpr const char* kDesktopOnlyFaults =
    "stencil-separate-faces-swapped,stencil-active-face-ignored,"
    "stencil-two-side-ignores-front-face,stencil-back-state-to-both-faces,"
    "stencil-two-side-disable-ignored";

const std::vector<std::string> kGles1 = {"--backend", "egl", "--api", "gles1"};

class StencilFault : public ::testing::TestWithParam<FaultProof> {};

TEST_P(StencilFault, FailsTheCasesAimedAtItsRule) {
    expectProof(GetParam(), {}, GetParam().fault);
}

INSTANTIATE_TEST_SUITE_P(Each, StencilFault, ::testing::ValuesIn(kProofs), testName);

class StencilFaultGles1 : public ::testing::TestWithParam<FaultProof> {};

TEST_P(StencilFaultGles1, FailsTheCasesAimedAtItsRule) {
    expectProof(GetParam(), kGles1, std::string("gles1-") + GetParam().fault);
}

INSTANTIATE_TEST_SUITE_P(Each, StencilFaultGles1, ::testing::ValuesIn(kEsProofs), testName);

TEST(StencilFaults, EveryProvenCasePassesCleanAtTheProofsSize) {
    expectCleanAtTheProofsSize(provenCases(kProofs), {}, "clean-at-proof-size");
}

TEST(StencilFaultsGles1, EveryProvenCasePassesCleanAtTheProofsSize) {
    expectCleanAtTheProofsSize(provenCases(kEsProofs), kGles1, "gles1-clean-at-proof-size");
}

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
        if (c["status"] != "pass") failing.push_back(c["id"]);  // a skip must skip without them too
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

// Every gles1 stencil case passes under `faults`.
void expectAllPassOnGles1(const std::string& dir, const std::string& faults) {
    std::vector<std::string> args = kGles1;
    args.insert(args.end(), {"--filter", "gles1.stencil.*", "--size", "128x96"});
    const auto j = run(dir, args, withFaults(faults));
    EXPECT_GT(j["cases"].size(), 20u);
    for (const auto& c : j["cases"])
        EXPECT_TRUE(c["status"] == "pass" || c["status"] == "skip")
            << c["id"] << ": " << c["status"] << " " << c["message"];
}

// The harness's harmless faults on ES 1.1. harmless-readback-ulp flips the low bit of every RGBA
// byte read back: the colour-pass stencil readback thresholds each channel at 128 (0 and 255
// written), so it must read the same stencil through it.
TEST(StencilFaultsGles1, HarmlessFaultsFailNoStencilCase) {
    expectAllPassOnGles1("gles1-harmless",
                         "harmless-readback-ulp,harmless-extra-finish,harmless-renderer-suffix");
}

// Faults on entry points ES 1.1 lacks never reach an ES case.
TEST(StencilFaultsGles1, DesktopOnlyFaultsFailNoStencilCase) {
    expectAllPassOnGles1("gles1-desktop-only", kDesktopOnlyFaults);
}

TEST(StencilFaultsGles1, AWrongMaskShowsInTheShadowedImage) {
    std::vector<std::string> args = kGles1;
    args.insert(args.end(), {"--filter", "gles1.stencil.shade.*", "--size", "128x96"});
    const auto j = run("gles1-shade", args, withFaults("stencil-invert-as-incr"), "1");
    for (const char* id : {"gles1.stencil.shade.overlay", "gles1.stencil.shade.volume_again",
                           "gles1.stencil.shade.multipass"}) {
        const auto c = findCase(j, id);
        EXPECT_EQ(c["status"], "fail") << id;
        EXPECT_NE(std::string(c["message"]).find("off the composite"), std::string::npos) << id;
    }
}

}  // namespace
}  // namespace glassay::testing::stencil_proofs
