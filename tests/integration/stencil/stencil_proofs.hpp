#pragma once
// What the stencil fault proofs share: a proof (a fault, the cases it must fail with the rule its
// message must name, the cases it must leave alone) and the run that checks it.
#include <gtest/gtest.h>
#include <algorithm>

#include <ostream>
#include <string>
#include <vector>

#include "glassay_process.hpp"

namespace glassay::testing::stencil_proofs {

struct FaultProof {
    const char* fault;
    std::vector<std::string> mustFail;       // stencil case ids
    const char* messagePart;                 // what the first failing case's message must name
    std::vector<std::string> mustPass = {};  // cases the fault must leave alone
    bool namesAPixel = true;                 // false for state and error checks
};

// gtest prints the parameter in test names and failures: the fault's name says it all.
inline void PrintTo(const FaultProof& p, std::ostream* os) {
    *os << p.fault;
}

inline std::vector<std::string> filters(const std::vector<std::string>& ids) {
    std::vector<std::string> args;
    for (const auto& id : ids) {
        args.push_back("--filter");
        args.push_back(id);
    }
    return args;
}

// `jobs`: one worker for a handful of cases (each worker pays for a context and shader compiles).
inline nlohmann::json run(const std::string& name, std::vector<std::string> args, const Env& env,
                          const char* jobs = "2") {
    args.insert(args.begin(), {"--jobs", jobs});
    return runForResults(name, args, env);
}

// The size every proof runs at (quicker than the default 256x256).
inline const std::vector<std::string> kProofSize = {"--size", "128x96"};

// A proof shows its fault's effect only if its cases pass without the fault at the size and on
// the API it runs them with: every case the proofs name, in one clean run.
inline void expectCleanAtTheProofsSize(const std::vector<std::string>& ids,
                                       const std::vector<std::string>& api,
                                       const std::string& dir) {
    std::vector<std::string> args = api;
    const std::vector<std::string> selected = filters(ids);
    args.insert(args.end(), selected.begin(), selected.end());
    args.insert(args.end(), kProofSize.begin(), kProofSize.end());
    const auto j = run(dir, args, {});
    for (const auto& id : ids) {
        const auto c = findCase(j, id);
        ASSERT_FALSE(c.is_null()) << id;
        EXPECT_EQ(c["status"], "pass") << id << " at 128x96 without a fault: " << c["message"];
    }
}

// Every case a table of proofs names, with `prefix` before each ("gles3." on a shader API).
template <class Proofs>
std::vector<std::string> provenCases(const Proofs& proofs, const std::string& prefix = "") {
    std::vector<std::string> ids;
    for (const FaultProof& p : proofs)
        for (const auto* list : {&p.mustFail, &p.mustPass})
            for (const auto& id : *list)
                if (std::find(ids.begin(), ids.end(), prefix + id) == ids.end())
                    ids.push_back(prefix + id);
    return ids;
}

// Runs the proof's cases under its fault (with `api` first, if any) and checks the verdicts.
inline void expectProof(const FaultProof& p, const std::vector<std::string>& api,
                        const std::string& dir) {
    std::vector<std::string> ids = p.mustFail;
    ids.insert(ids.end(), p.mustPass.begin(), p.mustPass.end());
    // A smaller framebuffer keeps the proof quick; the cases' checks do not depend on its size.
    std::vector<std::string> args = api;
    const std::vector<std::string> selected = filters(ids);
    args.insert(args.end(), selected.begin(), selected.end());
    args.insert(args.end(), kProofSize.begin(), kProofSize.end());
    const auto j = run(dir, args, withFaults(p.fault), "1");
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

inline std::string testName(const ::testing::TestParamInfo<FaultProof>& info) {
    std::string n = info.param.fault;
    for (char& ch : n)
        if (ch == '-') ch = '_';
    return n;
}

}  // namespace glassay::testing::stencil_proofs
