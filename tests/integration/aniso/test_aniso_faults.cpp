// Each aniso fault fails the aniso cases aimed at its bug, which pass without it; together they
// change no verdict of another feature; the harmless one-unit readback change changes no aniso
// verdict. Runs on the default driver (llvmpipe through OSMesa), and on softpipe for the one
// quality bar llvmpipe cannot show (it renders every degree of anisotropy above 1 alike).
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

struct FaultTarget {
    const char* fault;
    std::vector<std::string> cases;  // each must fail under the fault
};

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

// A glassay run started now and judged later: the runs below go concurrently, since each spends
// most of its time starting workers and contexts, not computing.
class GlassayRun {
  public:
    GlassayRun(const std::string& dirName, const std::vector<std::string>& filters,
               const Env& env = {})
        : dir_(freshDir(dirName)), process_(args(dir_, filters), env) {}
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
                                         const std::vector<std::string>& filters) {
        std::vector<std::string> a = {"run", "--out", dir.string(), "--jobs", "1"};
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

std::vector<std::string> allTargets() {
    std::vector<std::string> ids;
    for (const auto& t : kTargets) ids.insert(ids.end(), t.cases.begin(), t.cases.end());
    return ids;
}

std::string allFaults() {
    std::string names;
    for (const auto& t : kTargets) {
        if (!names.empty()) names += ',';
        names += t.fault;
    }
    return names;
}

// Without a fault the targeted cases pass; under each fault, the cases aimed at it fail.
TEST(AnisoFaults, EachFaultFailsTheCasesAimedAtItsBugWhichPassWithoutIt) {
    GlassayRun clean("aniso-targets-clean", allTargets());
    std::vector<std::unique_ptr<GlassayRun>> faulty;
    for (const auto& t : kTargets) {
        std::string dir = "aniso-";
        dir += t.fault;
        faulty.push_back(std::make_unique<GlassayRun>(dir, t.cases, withFaults(t.fault)));
    }
    const auto s = clean.statuses();
    for (const auto& id : allTargets()) EXPECT_EQ(s.at(id), "pass") << id << " without a fault";
    for (std::size_t i = 0; i < kTargets.size(); ++i) {
        const auto f = faulty[i]->statuses();
        for (const auto& id : kTargets[i].cases)
            EXPECT_EQ(f.at(id), "fail") << kTargets[i].fault << " on " << id;
    }
}

// Under each quality fault the case aimed at it warns naming the bar it missed, which it does not
// name without the fault.
TEST(AnisoFaults, EachQualityFaultMissesTheBarAimedAtIt) {
    std::vector<std::unique_ptr<GlassayRun>> clean, faulty;
    for (const auto& t : kQualityTargets) {
        const std::string dir = std::string("aniso-quality-") + t.fault;
        clean.push_back(std::make_unique<GlassayRun>(dir + "-clean", std::vector{t.caseId},
                                                     onDriver({}, t.driver)));
        faulty.push_back(std::make_unique<GlassayRun>(dir, std::vector{t.caseId},
                                                      onDriver(withFaults(t.fault), t.driver)));
    }
    for (std::size_t i = 0; i < kQualityTargets.size(); ++i) {
        const auto& t = kQualityTargets[i];
        const auto c = clean[i]->cases().at(t.caseId), f = faulty[i]->cases().at(t.caseId);
        EXPECT_EQ(c["message"].get<std::string>().find(t.bar), std::string::npos)
            << t.caseId << " on " << t.driver << " without a fault: " << c["message"];
        EXPECT_EQ(f["status"], "warn") << t.fault << " on " << t.caseId;
        EXPECT_NE(f["message"].get<std::string>().find(t.bar), std::string::npos)
            << t.fault << " on " << t.caseId << ": " << f["message"];
    }
}

TEST(AnisoFaults, TogetherTheyChangeNoVerdictOfAnotherFeature) {
    const std::vector<std::string> others = {"cubemap.*", "dot3.*", "stencil.*"};
    GlassayRun cleanRun("aniso-others-clean", others);
    GlassayRun faultyRun("aniso-others-faulty", others, withFaults(allFaults()));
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

}  // namespace
}  // namespace glassay::testing
