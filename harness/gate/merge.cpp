#include "harness/gate/merge.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include <fmt/format.h>

#include "harness/gate/judge.hpp"
#include "harness/gate/lists.hpp"
#include "harness/gl/client_api.hpp"
#include "reports/deqp_csv.hpp"
#include "reports/writers.hpp"

namespace glassay::gate {

namespace {

namespace fs = std::filesystem;

struct Shard {
    fs::path dir;
    reports::RunResults run;
};

Shard readShard(const fs::path& input) {
    const fs::path file = reports::resultsFileOf(input);
    return {file.parent_path(), reports::readResultsJson(file)};
}

// Each API's context in a run that has one: its entry in `apis`, or the environment itself in a
// run written before there were several APIs.
std::map<std::string, nlohmann::json> availableContexts(const reports::Environment& e) {
    std::map<std::string, nlohmann::json> out = reports::contextsByApi(e.apis);
    std::erase_if(out, [](const auto& entry) { return !entry.second.value("available", true); });
    if (out.empty()) out[e.api] = {{"gl_renderer", e.gl_renderer}, {"gl_version", e.gl_version}};
    return out;
}

// The fields that make two runs comparable: the same driver through the same glassay. Shards may
// have run different APIs (`--api gl` on one machine, `--api gles1` on another): an API both ran
// must have the same renderer and version in both.
void checkSameEnvironment(const Shard& a, const Shard& b) {
    const reports::Environment &x = a.run.environment, &y = b.run.environment;
    std::vector<std::pair<std::string, std::pair<std::string, std::string>>> fields = {
        {"backend", {x.backend, y.backend}},
        {"glassay version", {x.glassay_version, y.glassay_version}},
    };
    const auto before = availableContexts(x), after = availableContexts(y);
    for (const auto& [api, context] : before) {
        const auto other = after.find(api);
        if (other == after.end()) continue;
        const std::string prefix = api == "gl" ? "" : api + " ";
        for (const auto& [key, name] :
             {std::pair{"gl_renderer", "GL_RENDERER"}, std::pair{"gl_version", "GL_VERSION"}})
            fields.push_back(
                {prefix + name, {context.value(key, ""), other->second.value(key, "")}});
    }
    for (const auto& [name, values] : fields) {
        if (values.first != values.second)
            throw InputError(
                fmt::format("{} and {} differ in {} ('{}' vs '{}'); merge them with "
                            "--allow-mixed if that is intended",
                            a.dir.string(), b.dir.string(), name, values.first, values.second));
    }
}

// The merged run's environment: that of the first shard that ran desktop GL (else the first
// shard's), and every API any shard described, each once.
reports::Environment mergedEnvironment(const std::vector<Shard>& shards) {
    const Shard* primary = &shards.front();
    for (const Shard& s : shards)
        if (s.run.environment.api == "gl") {
            primary = &s;
            break;
        }
    reports::Environment e = primary->run.environment;
    std::map<std::string, nlohmann::json> apis = reports::contextsByApi(e.apis);
    for (const Shard& s : shards)
        for (const auto& [api, a] : reports::contextsByApi(s.run.environment.apis)) {
            auto [it, inserted] = apis.insert({api, a});
            if (!inserted && !it->second.value("available", true) && a.value("available", true))
                it->second = a;  // a shard that had a context says more than one that had none
        }
    e.apis = nlohmann::json::array();
    for (ClientApi a : kClientApis) {  // the APIs glassay knows in their order, then the rest
        const auto it = apis.find(std::string(toString(a)));
        if (it == apis.end()) continue;
        e.apis.push_back(it->second);
        apis.erase(it);
    }
    for (const auto& [api, a] : apis) e.apis.push_back(a);
    return e;
}

void copyArtifacts(const Shard& s, const reports::CaseResult& c, const fs::path& out) {
    for (const auto& [name, rel] : c.artifacts) {
        const fs::path from = s.dir / rel, to = out / rel;
        std::error_code ec;
        if (fs::exists(to) && fs::equivalent(from, to, ec)) continue;
        fs::create_directories(to.parent_path());
        fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
        if (ec)
            std::fprintf(stderr, "glassay: merge: %s: artifact %s not copied: %s\n", c.id.c_str(),
                         from.c_str(), ec.message().c_str());
    }
}

}  // namespace

int mergeRuns(const MergeOptions& o, const Registry& registry) {
    std::vector<Shard> shards;
    for (const fs::path& in : o.inputs) shards.push_back(readShard(in));
    if (!o.allowMixed)
        for (std::size_t i = 1; i < shards.size(); ++i) checkSameEnvironment(shards[0], shards[i]);

    std::map<std::string, std::pair<const Shard*, const reports::CaseResult*>> byId;
    for (const Shard& s : shards) {
        for (const reports::CaseResult& c : s.run.cases) {
            auto [it, inserted] = byId.insert({c.id, {&s, &c}});
            if (!inserted)
                throw InputError(fmt::format("case {} is in both {} and {}: shards overlap", c.id,
                                             it->second.first->dir.string(), s.dir.string()));
        }
    }

    reports::RunResults merged;
    merged.environment = mergedEnvironment(shards);
    merged.gate = shards.front().run.gate;
    merged.gate.erase("shard");
    merged.images = shards.front().run.images;
    for (const Shard& s : shards) {
        // Shards that kept different images: the merged report promises only what all kept.
        if (s.run.images != merged.images) merged.images = "failing";
        const reports::Environment& e = s.run.environment;
        merged.environment.shards.push_back(reports::toJson(e));
        merged.environment.started = std::min(merged.environment.started, e.started);
        merged.environment.duration_s = std::max(merged.environment.duration_s, e.duration_s);
        merged.environment.shards.back().erase("extensions");
        merged.environment.shards.back().erase("apis");
        merged.environment.shards.back()["shard"] = s.run.gate.value("shard", "");
    }
    // Registry order, as one run would have written them; cases this build does not know last.
    std::vector<std::pair<const Shard*, const reports::CaseResult*>> ordered;
    for (const Case& c : registry.all()) {
        auto it = byId.find(c.info.id);
        if (it == byId.end()) continue;
        ordered.push_back(it->second);
        byId.erase(it);
    }
    for (const auto& [id, found] : byId) ordered.push_back(found);

    fs::create_directories(o.out);
    for (const auto& [shard, c] : ordered) {
        merged.cases.push_back(*c);
        copyArtifacts(*shard, *c, o.out);
    }
    reports::writeResultsJson(o.out, merged);
    reports::writeFileAtomically(o.out / "failures.txt", failuresTxt(merged));
    reports::writeHtml(o.out, merged);
    reports::writeJunit(o.out, merged);
    reports::writeDeqpCsv(o.out, merged);
    std::printf("glassay: merged %zu shards, %zu cases; report: %s\n", shards.size(),
                merged.cases.size(), (o.out / "index.html").c_str());
    for (const reports::CaseResult& c : merged.cases)
        if (reports::isFailure(c.status)) return 1;
    return 0;
}

}  // namespace glassay::gate
