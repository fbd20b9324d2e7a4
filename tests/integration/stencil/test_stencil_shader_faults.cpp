// The stencil proofs on OpenGL ES 3 and the core profile, where the family draws through a GLSL
// program: each fault whose entry points these APIs have (all but EXT_stencil_two_side's and
// ATI_separate_stencil's) fails the shader cases aimed at its rule, on both APIs; the harmless
// faults fail none; and one fault only the shader path can show, whose desktop cases pass.
#include <string>
#include <vector>

#include "stencil_proofs.hpp"

namespace glassay::testing::stencil_proofs {
namespace {

// Ids without the API prefix: each proof runs as gles3.<id> and glcore.<id>.
const FaultProof kShaderProofs[] = {
    {"stencil-invert-as-incr",
     {"stencil.volume.invert_back_then_front", "stencil.volume.invert_one_pass"},
     "INVERT on depth pass"},
    {"stencil-incr-wrap-saturates",
     {"stencil.layers.wrap_300", "stencil.volume.two_sided_gl20"},
     "INCR_WRAP, DECR_WRAP"},
    {"stencil-decr-wrap-saturates",
     {"stencil.volume.zpass_wrap_back_first", "stencil.volume.two_sided_gl20"},
     "mod 256"},
    {"stencil-incr-wraps", {"stencil.layers.saturate_300"}, "min(255, front)"},
    {"stencil-dppass-uses-dpfail", {"stencil.volume.zpass_incr_decr"}, "on depth pass"},
    {"stencil-dpfail-dropped",
     {"stencil.volume.zfail_depth_clamp", "stencil.volume.zfail_infinite_far"},
     "on depth fail"},
    {"stencil-separate-faces-swapped",
     {"stencil.volume.two_sided_gl20", "stencil.volume.zfail_two_sided"},
     "StencilOpSeparate"},
    {"stencil-two-side-ignores-front-face",
     {"stencil.volume.two_sided_front_face_cw"},
     "FrontFace(CW)",
     {"stencil.volume.two_sided_gl20"}},
    {"stencil-write-mask-ignored",
     {"stencil.volume.invert_write_mask", "stencil.semantics.write_masks",
      "stencil.readback.scissored_clears"},
     "StencilMask"},
    {"stencil-decr-wraps", {"stencil.semantics.ops"}, "op DECR under"},
    {"stencil-zero-keeps", {"stencil.semantics.ops"}, "op ZERO under"},
    {"stencil-sfail-uses-dpfail", {"stencil.semantics.ops"}, "sfail op"},
    {"stencil-value-mask-ignored",
     {"stencil.semantics.funcs", "stencil.semantics.faces_gl20", "stencil.readback.all_values"},
     "StencilFunc"},
    {"stencil-ref-not-clamped", {"stencil.semantics.funcs"}, ", 300, "},
    {"stencil-replace-uses-masked-ref", {"stencil.semantics.replace_ref"}, "op REPLACE"},
    {"stencil-less-as-lequal", {"stencil.semantics.funcs"}, "under LESS"},
    {"stencil-invert-ignores-write-mask",
     {"stencil.semantics.write_masks", "stencil.volume.invert_write_mask"},
     "StencilMask",
     {"stencil.semantics.ops"}},
    {"stencil-back-state-to-both-faces", {"stencil.semantics.faces_gl20"}, "front-facing"},
    {"stencil-masked-clear-zeroes",
     {"stencil.readback.scissored_clears"},
     "Clear honours scissor and mask",
     {"stencil.readback.masked_writes"}},
    // Only the shader path binds a program: the winding reversed under it.
    {"stencil-program-winding-reversed",
     {"stencil.volume.two_sided_gl20", "stencil.volume.two_sided_front_face_cw",
      "stencil.semantics.faces_gl20"},
     "facing"},
};

struct ShaderApi {
    const char* name;  // "gles3", "glcore": the --api value and the id prefix
    const char* backend;
};
constexpr ShaderApi kApis[] = {{"gles3", "egl"}, {"glcore", "egl"}};

std::vector<std::string> apiArgs(const ShaderApi& a) {
    return {"--backend", a.backend, "--api", a.name};
}

FaultProof prefixed(FaultProof p, const std::string& api) {
    for (auto* ids : {&p.mustFail, &p.mustPass})
        for (auto& id : *ids) id = api + "." + id;
    return p;
}

class StencilShaderFault : public ::testing::TestWithParam<FaultProof> {};

TEST_P(StencilShaderFault, FailsTheCasesAimedAtItsRuleOnBothApis) {
    for (const ShaderApi& a : kApis) {
        SCOPED_TRACE(a.name);
        expectProof(prefixed(GetParam(), a.name), apiArgs(a),
                    std::string(a.name) + "-" + GetParam().fault);
    }
}

INSTANTIATE_TEST_SUITE_P(Each, StencilShaderFault, ::testing::ValuesIn(kShaderProofs), testName);

// Every stencil case of `api` passes (or skips) under `faults`.
void expectAllPass(const ShaderApi& a, const std::string& dir, const std::string& faults) {
    std::vector<std::string> args = apiArgs(a);
    args.insert(args.end(), {"--filter", std::string(a.name) + ".stencil.*", "--size", "128x96"});
    const auto j = run(dir, args, withFaults(faults));
    EXPECT_GT(j["cases"].size(), 20u);
    for (const auto& c : j["cases"])
        EXPECT_TRUE(c["status"] == "pass" || c["status"] == "skip")
            << c["id"] << ": " << c["status"] << " " << c["message"];
}

// harmless-readback-ulp flips the low bit of every RGBA byte: the GLSL colour passes threshold
// at 128 and the composites allow one unit, so nothing may change.
TEST(StencilShaderFaults, EveryProvenCasePassesCleanAtTheProofsSize) {
    for (const ShaderApi& a : kApis)
        expectCleanAtTheProofsSize(provenCases(kShaderProofs, std::string(a.name) + "."),
                                   apiArgs(a), std::string(a.name) + "-clean-at-proof-size");
}

TEST(StencilShaderFaults, HarmlessFaultsFailNoStencilCase) {
    for (const ShaderApi& a : kApis)
        expectAllPass(a, std::string(a.name) + "-harmless",
                      "harmless-readback-ulp,harmless-extra-finish,harmless-renderer-suffix");
}

// The faults on EXT_stencil_two_side and ATI_separate_stencil entry points never reach them.
TEST(StencilShaderFaults, DesktopExtensionFaultsFailNoStencilCase) {
    for (const ShaderApi& a : kApis)
        expectAllPass(a, std::string(a.name) + "-extensions",
                      "stencil-active-face-ignored,stencil-two-side-disable-ignored");
}

// The shader-only fault leaves the fixed-function desktop cases it fails on the shader APIs alone.
TEST(StencilShaderFaults, ProgramWindingFaultPassesTheDesktopPath) {
    const std::vector<std::string> ids = {"stencil.volume.two_sided_gl20",
                                          "stencil.volume.two_sided_front_face_cw",
                                          "stencil.semantics.faces_gl20", "stencil.shade.overlay"};
    std::vector<std::string> args = filters(ids);
    args.insert(args.end(), {"--size", "128x96"});
    const auto j =
        run("desktop-program-winding", args, withFaults("stencil-program-winding-reversed"), "1");
    for (const auto& id : ids) EXPECT_EQ(findCase(j, id)["status"], "pass") << id;
}

TEST(StencilShaderFaults, AWrongMaskShowsInTheShadowedImage) {
    for (const ShaderApi& a : kApis) {
        std::vector<std::string> args = apiArgs(a);
        args.insert(args.end(),
                    {"--filter", std::string(a.name) + ".stencil.shade.*", "--size", "128x96"});
        const auto j =
            run(std::string(a.name) + "-shade", args, withFaults("stencil-invert-as-incr"), "1");
        for (const char* shade : {"overlay", "volume_again", "multipass"}) {
            const std::string id = std::string(a.name) + ".stencil.shade." + shade;
            const auto c = findCase(j, id);
            EXPECT_EQ(c["status"], "fail") << id;
            EXPECT_NE(std::string(c["message"]).find("off the composite"), std::string::npos) << id;
        }
    }
}

}  // namespace
}  // namespace glassay::testing::stencil_proofs
