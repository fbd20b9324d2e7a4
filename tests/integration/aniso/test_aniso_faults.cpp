// Each aniso fault fails the aniso cases aimed at its bug, which pass without it; together they
// change no verdict of another feature; the harmless one-unit readback change changes no aniso
// verdict. Runs on the default driver (llvmpipe through OSMesa), and on softpipe for the one
// quality bar llvmpipe cannot show (it renders every degree of anisotropy above 1 alike). The
// same proofs run on OpenGL ES 1.1 (EGL), with every harmless fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "aniso_reasons.hpp"
#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

struct FaultTarget {
    const char* fault;
    std::vector<std::string> cases;  // each must fail under the fault
};

// Desktop GL, through OSMesa.
const std::vector<FaultTarget> kTargets = {
    {"aniso-max-reported-as-one",
     {"aniso.limits.max_anisotropy_ext", "aniso.limits.max_anisotropy_arb"}},
    {"aniso-degree-truncated",
     {"aniso.state.texture_round_trip", "aniso.state.sampler_round_trip"}},
    {"aniso-sampler-ignores-degree",
     {"aniso.state.sampler_round_trip", "aniso.state.sampler_below_one"}},
    {"aniso-below-one-accepted",
     {"aniso.limits.below_one_is_invalid", "aniso.state.texture_below_one",
      "aniso.state.sampler_below_one"}},
    {"aniso-one-enables-anisotropic", {"aniso.levels.explicit_one_is_isotropic_trilinear"}},
    {"aniso-base-level-minus-one",
     {"aniso.levels.trilinear_base_to_max", "aniso.levels.nearest_level_base_to_max"}},
    {"aniso-max-level-plus-one",
     {"aniso.levels.trilinear_base_to_max", "aniso.levels.nearest_level_base_to_max"}},
    {"aniso-mipmaps-without-mipmap-filter", {"aniso.levels.linear_reads_base_only"}},
    {"aniso-trilinear-as-nearest-level", {"aniso.baseline.linear_mipmap_linear"}},
    {"aniso-lod-one-level-coarse",
     {"aniso.baseline.linear_mipmap_nearest", "aniso.baseline.linear_mipmap_linear"}},
    {"aniso-samples-base-level-only", {"aniso.state.texture_round_trip"}},
    {"aniso-degree-clamped-to-two", {"aniso.state.texture_round_trip"}},
};

// OpenGL ES 1.1, through EGL: the same faults, on the cases ES can express. ES 1.1 has no sampler
// objects and no TEXTURE_BASE_LEVEL / MAX_LEVEL (es_full_spec_1.1 table 3.13), so
// aniso-sampler-ignores-degree, aniso-base-level-minus-one and aniso-max-level-plus-one have no
// ES case to fail. The fixed-point forms carry the stored-degree faults too.
const std::vector<FaultTarget> kEsTargets = {
    {"aniso-max-reported-as-one", {"gles1.aniso.limits.max_anisotropy_ext"}},
    {"aniso-degree-truncated",
     {"gles1.aniso.state.texture_round_trip", "gles1.aniso.state.texture_fixed_point_set"}},
    {"aniso-below-one-accepted",
     {"gles1.aniso.limits.below_one_is_invalid", "gles1.aniso.state.texture_below_one",
      "gles1.aniso.state.texture_fixed_point_set"}},
    {"aniso-one-enables-anisotropic",
     {"gles1.aniso.levels.explicit_one_is_isotropic_trilinear",
      "gles1.aniso.state.texture_fixed_point_set"}},
    {"aniso-mipmaps-without-mipmap-filter", {"gles1.aniso.levels.linear_reads_base_only"}},
    {"aniso-trilinear-as-nearest-level", {"gles1.aniso.baseline.linear_mipmap_linear"}},
    {"aniso-lod-one-level-coarse",
     {"gles1.aniso.baseline.linear_mipmap_nearest", "gles1.aniso.baseline.linear_mipmap_linear"}},
    {"aniso-samples-base-level-only",
     {"gles1.aniso.state.texture_round_trip", "gles1.aniso.state.texture_fixed_point_set"}},
    {"aniso-degree-clamped-to-two", {"gles1.aniso.state.texture_round_trip"}},
};

// What a run of each API is started with.
const std::vector<std::string> kDesktopArgs = {};
const std::vector<std::string> kEsArgs = {"--backend", "egl", "--api", "gles1"};
const std::vector<std::string> kShaderArgs = {"--backend", "egl", "--api", "gles3,glcore"};

// Faults aimed at a quality bar: the case warns and its message holds `bar` under the fault,
// and lacks it without, on `driver` (softpipe where llvmpipe itself renders every level alike).
struct QualityTarget {
    const char* fault;
    const char* driver;
    std::string caseId;
    std::string bar;
};

const std::vector<QualityTarget> kQualityTargets = {
    {"aniso-samples-base-level-only", "llvmpipe", "aniso.quality.filter_comparison",
     "of a row pattern the ideal averages flat"},
    {"aniso-degree-clamped-to-two", "softpipe", "aniso.quality.sharpness_vs_ideal",
     "anisotropy 2 and 4 rendered alike"},
};

const std::vector<QualityTarget> kEsQualityTargets = {
    {"aniso-samples-base-level-only", "llvmpipe", "gles1.aniso.quality.filter_comparison",
     "of a row pattern the ideal averages flat"},
    {"aniso-degree-clamped-to-two", "softpipe", "gles1.aniso.quality.sharpness_vs_ideal",
     "anisotropy 2 and 4 rendered alike"},
};

// OpenGL ES 3 and the core profile, through EGL, in one run: the same faults on the state and
// limit rows both APIs share, and on the GLSL cases. aniso-sampler-degree-not-applied is the
// shader-only one: its sampler reads back right, so only the image case sees it.
std::vector<std::string> onShaderApis(std::initializer_list<const char*> ids) {
    std::vector<std::string> out;
    for (const char* api : {"gles3.", "glcore."})
        for (const char* id : ids) out.push_back(std::string(api) + id);
    return out;
}
const std::vector<FaultTarget> kShaderTargets = {
    {"aniso-max-reported-as-one",
     onShaderApis({"aniso.limits.max_anisotropy_ext", "aniso.tokens.core_or_extension"})},
    {"aniso-degree-truncated", onShaderApis({"aniso.state.texture_round_trip"})},
    {"aniso-sampler-ignores-degree",
     onShaderApis({"aniso.state.sampler_round_trip", "aniso.sampler.overrides_texture",
                   "aniso.tokens.core_or_extension"})},
    {"aniso-sampler-degree-not-applied", onShaderApis({"aniso.sampler.overrides_texture"})},
    {"aniso-below-one-accepted",
     onShaderApis({"aniso.limits.below_one_is_invalid", "aniso.state.texture_below_one",
                   "aniso.state.sampler_below_one"})},
    {"aniso-one-enables-anisotropic", onShaderApis({"aniso.texture_grad.isotropic_trilinear"})},
    {"aniso-trilinear-as-nearest-level", onShaderApis({"aniso.texture_grad.isotropic_trilinear"})},
};

// The receding plane through texture(): the same bars as aniso.quality.filter_comparison. On
// softpipe a degree clamped to 2 wins back too little of the grating at ratio 8-16. (The
// textureGrad planes, aniso.glsl_quality.planes_texture_grad, have no quality fault here: both
// drivers already render every degree above 1 alike through textureGrad, the bar such a fault
// would trip.)
const std::vector<QualityTarget> kShaderQualityTargets = {
    {"aniso-samples-base-level-only", "llvmpipe", "gles3.aniso.glsl_quality.receding_plane_texture",
     "of a row pattern the ideal averages flat"},
    {"aniso-samples-base-level-only", "llvmpipe",
     "glcore.aniso.glsl_quality.receding_plane_texture",
     "of a row pattern the ideal averages flat"},
    {"aniso-degree-clamped-to-two", "softpipe", "gles3.aniso.glsl_quality.receding_plane_texture",
     "wins back less than"},
    {"aniso-degree-clamped-to-two", "softpipe", "glcore.aniso.glsl_quality.receding_plane_texture",
     "wins back less than"},
};

// The faults that must change no verdict.
const std::vector<std::string> kHarmless = {"harmless-readback-ulp", "harmless-extra-finish",
                                            "harmless-renderer-suffix"};

// A glassay run started now and judged later: the runs below go concurrently, since each spends
// most of its time starting workers and contexts, not computing.
class GlassayRun {
  public:
    GlassayRun(const std::string& dirName, const std::vector<std::string>& filters,
               const Env& env = {}, const std::vector<std::string>& apiArgs = kDesktopArgs)
        : dir_(freshDir(dirName)), process_(args(dir_, filters, apiArgs), env) {}
    std::map<std::string, std::string> statuses() {
        std::map<std::string, std::string> s;
        for (const auto& [id, c] : cases()) s[id] = c["status"];
        return s;
    }
    // The finished run's cases by id, as results.json holds them.
    std::map<std::string, nlohmann::json> cases() {
        if (cases_.empty()) {
            const Finished f = process_.wait();
            EXPECT_TRUE(f.exitCode == 0 || f.exitCode == 1) << f.out << f.err;
            const nlohmann::json results = readJson(dir_ / "results.json");
            for (const auto& c : results["cases"]) cases_[c["id"]] = c;
        }
        return cases_;
    }

  private:
    static std::vector<std::string> args(const std::filesystem::path& dir,
                                         const std::vector<std::string>& filters,
                                         const std::vector<std::string>& apiArgs) {
        std::vector<std::string> a = {"run", "--out", dir.string(), "--jobs", "1"};
        a.insert(a.end(), apiArgs.begin(), apiArgs.end());
        for (const auto& f : filters) a.insert(a.end(), {"--filter", f});
        return a;
    }
    std::filesystem::path dir_;
    GlassayProcess process_;
    std::map<std::string, nlohmann::json> cases_;
};

Env onDriver(Env env, const std::string& driver) {
    env.push_back({"GALLIUM_DRIVER", driver});
    return env;
}

std::vector<std::string> allTargets(const std::vector<FaultTarget>& targets) {
    std::vector<std::string> ids;
    for (const auto& t : targets) ids.insert(ids.end(), t.cases.begin(), t.cases.end());
    return ids;
}

std::string allFaults(const std::vector<FaultTarget>& targets) {
    std::string names;
    for (const auto& t : targets) {
        if (!names.empty()) names += ',';
        names += t.fault;
    }
    return names;
}

// At most this many glassay runs at once (each with --jobs 1): the proofs' verdicts must not
// depend on how many cores the machine has.
constexpr std::size_t kConcurrentRuns = 2;

// Without a fault the targeted cases pass; under each fault, the cases aimed at it fail, for the
// reason the fault targets.
void expectEachFaultFailsItsCases(const std::string& prefix,
                                  const std::vector<FaultTarget>& targets,
                                  const std::vector<std::string>& apiArgs) {
    GlassayRun clean(prefix + "targets-clean", allTargets(targets), {}, apiArgs);
    const auto s = clean.statuses();
    for (const auto& id : allTargets(targets)) {
        ASSERT_TRUE(s.contains(id)) << id << " did not run";
        EXPECT_EQ(s.at(id), "pass") << id << " without a fault";
    }
    for (std::size_t first = 0; first < targets.size(); first += kConcurrentRuns) {
        std::vector<std::unique_ptr<GlassayRun>> faulty;
        const std::size_t end = std::min(targets.size(), first + kConcurrentRuns);
        for (std::size_t i = first; i < end; ++i)
            faulty.push_back(std::make_unique<GlassayRun>(prefix + targets[i].fault,
                                                          targets[i].cases,
                                                          withFaults(targets[i].fault), apiArgs));
        for (std::size_t i = first; i < end; ++i) {
            const auto cases = faulty[i - first]->cases();
            for (const auto& id : targets[i].cases)
                EXPECT_TRUE(failsForItsReason(targets[i].fault, cases.at(id)))
                    << targets[i].fault << " on " << id;
        }
    }
}

// Under each quality fault the case aimed at it warns naming the bar it missed, which it does not
// name without the fault.
void expectEachQualityFaultMissesItsBar(const std::string& prefix,
                                        const std::vector<QualityTarget>& targets,
                                        const std::vector<std::string>& apiArgs) {
    std::vector<std::unique_ptr<GlassayRun>> clean, faulty;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const auto& t = targets[i];
        const std::string dir = prefix + "quality-" + std::to_string(i) + "-" + t.fault;
        clean.push_back(std::make_unique<GlassayRun>(dir + "-clean", std::vector{t.caseId},
                                                     onDriver({}, t.driver), apiArgs));
        faulty.push_back(std::make_unique<GlassayRun>(
            dir, std::vector{t.caseId}, onDriver(withFaults(t.fault), t.driver), apiArgs));
    }
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const auto& t = targets[i];
        const auto c = clean[i]->cases().at(t.caseId), f = faulty[i]->cases().at(t.caseId);
        EXPECT_EQ(c["message"].get<std::string>().find(t.bar), std::string::npos)
            << t.caseId << " on " << t.driver << " without a fault: " << c["message"];
        EXPECT_EQ(f["status"], "warn") << t.fault << " on " << t.caseId;
        EXPECT_NE(f["message"].get<std::string>().find(t.bar), std::string::npos)
            << t.fault << " on " << t.caseId << ": " << f["message"];
    }
}

TEST(AnisoFaults, EachFaultFailsTheCasesAimedAtItsBugWhichPassWithoutIt) {
    expectEachFaultFailsItsCases("aniso-", kTargets, kDesktopArgs);
}

TEST(AnisoFaults, EachQualityFaultMissesTheBarAimedAtIt) {
    expectEachQualityFaultMissesItsBar("aniso-", kQualityTargets, kDesktopArgs);
}

TEST(AnisoFaults, TogetherTheyChangeNoVerdictOfAnotherFeature) {
    const std::vector<std::string> others = {"cubemap.*", "dot3.*", "stencil.*"};
    GlassayRun cleanRun("aniso-others-clean", others);
    GlassayRun faultyRun("aniso-others-faulty", others, withFaults(allFaults(kTargets)));
    const auto clean = cleanRun.statuses(), faulty = faultyRun.statuses();
    ASSERT_FALSE(clean.empty());
    for (const auto& [id, status] : clean) EXPECT_EQ(faulty.at(id), status) << id;
}

TEST(AnisoFaults, TheHarmlessReadbackUlpChangesNoAnisoVerdict) {
    GlassayRun cleanRun("aniso-all-clean", {"aniso.*"});
    GlassayRun ulpRun("aniso-all-ulp", {"aniso.*"}, withFaults("harmless-readback-ulp"));
    const auto clean = cleanRun.statuses(), ulp = ulpRun.statuses();
    ASSERT_FALSE(clean.empty());
    for (const auto& [id, status] : clean) EXPECT_EQ(ulp.at(id), status) << id;
}

TEST(AnisoFaultsEs, EachFaultFailsTheCasesAimedAtItsBugWhichPassWithoutIt) {
    expectEachFaultFailsItsCases("aniso-es-", kEsTargets, kEsArgs);
}

TEST(AnisoFaultsEs, EachQualityFaultMissesTheBarAimedAtIt) {
    expectEachQualityFaultMissesItsBar("aniso-es-", kEsQualityTargets, kEsArgs);
}

// The filters of the other features that have ES 1.1 cases in this build.
std::vector<std::string> esOtherFeatures() {
    const Finished listed = runGlassay({"list", "--api", "gles1"});
    std::vector<std::string> filters;
    for (const char* feature : {"cubemap", "dot3", "stencil"}) {
        const std::string prefix = std::string("gles1.") + feature + ".";
        if (listed.out.starts_with(prefix) || listed.out.find("\n" + prefix) != std::string::npos)
            filters.push_back(prefix + "*");
    }
    return filters;
}

// The ES faults together leave the other features' ES 1.1 cases as they were (where there are
// any: a feature without ES cases has nothing to change).
TEST(AnisoFaultsEs, TogetherTheyChangeNoVerdictOfAnotherFeature) {
    const std::vector<std::string> others = esOtherFeatures();
    if (others.empty()) GTEST_SKIP() << "no other feature has OpenGL ES 1.1 cases in this build";
    GlassayRun cleanRun("aniso-es-others-clean", others, {}, kEsArgs);
    GlassayRun faultyRun("aniso-es-others-faulty", others, withFaults(allFaults(kEsTargets)),
                         kEsArgs);
    const auto clean = cleanRun.statuses(), faulty = faultyRun.statuses();
    ASSERT_FALSE(clean.empty());
    for (const auto& [id, status] : clean) EXPECT_EQ(faulty.at(id), status) << id;
}

// Each harmless fault changes no ES aniso verdict.
TEST(AnisoFaultsEs, TheHarmlessFaultsChangeNoAnisoVerdict) {
    GlassayRun cleanRun("aniso-es-all-clean", {"gles1.aniso.*"}, {}, kEsArgs);
    std::vector<std::unique_ptr<GlassayRun>> harmless;
    for (const auto& fault : kHarmless)
        harmless.push_back(std::make_unique<GlassayRun>("aniso-es-all-" + fault,
                                                        std::vector<std::string>{"gles1.aniso.*"},
                                                        withFaults(fault), kEsArgs));
    const auto clean = cleanRun.statuses();
    ASSERT_FALSE(clean.empty());
    for (std::size_t i = 0; i < kHarmless.size(); ++i) {
        const auto statuses = harmless[i]->statuses();
        for (const auto& [id, status] : clean)
            EXPECT_EQ(statuses.at(id), status) << kHarmless[i] << " on " << id;
    }
}

TEST(AnisoFaultsShader, EachFaultFailsTheCasesAimedAtItsBugWhichPassWithoutIt) {
    expectEachFaultFailsItsCases("aniso-shader-", kShaderTargets, kShaderArgs);
}

TEST(AnisoFaultsShader, EachQualityFaultMissesTheBarAimedAtIt) {
    expectEachQualityFaultMissesItsBar("aniso-shader-", kShaderQualityTargets, kShaderArgs);
}

// The sampler that reads back right but does not filter with its degree: the queries pass, the
// image case fails naming the rule (the sampler's state replaces the texture's).
TEST(AnisoFaultsShader, ASamplerDegreeNotAppliedShowsOnlyInTheImage) {
    const std::vector<std::string> queries =
        onShaderApis({"aniso.state.sampler_round_trip", "aniso.tokens.core_or_extension"});
    const std::vector<std::string> image = onShaderApis({"aniso.sampler.overrides_texture"});
    std::vector<std::string> both = queries;
    both.insert(both.end(), image.begin(), image.end());
    GlassayRun run("aniso-shader-not-applied-message", both,
                   withFaults("aniso-sampler-degree-not-applied"), kShaderArgs);
    const auto cases = run.cases();
    for (const auto& id : queries) EXPECT_EQ(cases.at(id)["status"], "pass") << id;
    for (const auto& id : image) {
        const std::string message = cases.at(id)["message"];
        EXPECT_EQ(cases.at(id)["status"], "fail") << id;
        EXPECT_NE(message.find("a sampler of TEXTURE_MAX_ANISOTROPY 16 bound over a texture "
                               "whose own is 1"),
                  std::string::npos)
            << id << ": " << message;
        EXPECT_NE(
            message.find(id.starts_with("gles3.") ? "es_spec_3.2 8.2" : "glspec46.core 2.6.7, 8.2"),
            std::string::npos)
            << id << ": " << message;
        EXPECT_NE(message.find("EXT_texture_filter_anisotropic issue 1"), std::string::npos)
            << id << ": " << message;
    }
}

// Together the faults leave the other features' shader cases as they were (where this build has
// any).
TEST(AnisoFaultsShader, TogetherTheyChangeNoVerdictOfAnotherFeature) {
    const Finished listed = runGlassay({"list", "--api", "gles3,glcore"});
    std::vector<std::string> others;
    for (const char* api : {"gles3.", "glcore."})
        for (const char* feature : {"cubemap.", "dot3.", "stencil."})
            if (listed.out.find(std::string(api) + feature) != std::string::npos)
                others.push_back(std::string(api) + feature + "*");
    if (others.empty()) GTEST_SKIP() << "no other feature has shader cases in this build";
    GlassayRun cleanRun("aniso-shader-others-clean", others, {}, kShaderArgs);
    GlassayRun faultyRun("aniso-shader-others-faulty", others,
                         withFaults(allFaults(kShaderTargets)), kShaderArgs);
    const auto clean = cleanRun.statuses(), faulty = faultyRun.statuses();
    ASSERT_FALSE(clean.empty());
    for (const auto& [id, status] : clean) EXPECT_EQ(faulty.at(id), status) << id;
}

// Each harmless fault changes no aniso verdict on either shader API.
TEST(AnisoFaultsShader, TheHarmlessFaultsChangeNoAnisoVerdict) {
    const std::vector<std::string> all = {"gles3.aniso.*", "glcore.aniso.*"};
    GlassayRun cleanRun("aniso-shader-all-clean", all, {}, kShaderArgs);
    std::vector<std::unique_ptr<GlassayRun>> harmless;
    for (const auto& fault : kHarmless)
        harmless.push_back(std::make_unique<GlassayRun>("aniso-shader-all-" + fault, all,
                                                        withFaults(fault), kShaderArgs));
    const auto clean = cleanRun.statuses();
    ASSERT_FALSE(clean.empty());
    for (std::size_t i = 0; i < kHarmless.size(); ++i) {
        const auto statuses = harmless[i]->statuses();
        for (const auto& [id, status] : clean)
            EXPECT_EQ(statuses.at(id), status) << kHarmless[i] << " on " << id;
    }
}

}  // namespace
}  // namespace glassay::testing
