#include "harness/registry.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <regex>
#include <stdexcept>

namespace glassay {

void Registry::add(CaseInfo info, CaseBody body) {
    static const std::regex idPattern(R"([a-z0-9]+\.[a-z0-9_]+\.[a-z0-9_.\-]+)");
    const std::string prefix = idPrefix(info.api);
    if (!info.id.starts_with(prefix) || clientApiOfId(info.id) != info.api)
        throw std::logic_error("case id '" + info.id + "' does not start with its API's prefix '" +
                               prefix + "'");
    const std::string bare(idWithoutApi(info.id));
    if (!std::regex_match(bare, idPattern))
        throw std::logic_error("case id '" + info.id + "' is not [api.]feature.group.variant");
    const std::string feature = bare.substr(0, bare.find('.'));
    if (std::find(std::begin(kFeatures), std::end(kFeatures), feature) == std::end(kFeatures))
        throw std::logic_error("case id '" + info.id + "' has unknown feature '" + feature + "'");
    if (find(info.id)) throw std::logic_error("case id '" + info.id + "' registered twice");
    if (info.description.empty())
        throw std::logic_error("case '" + info.id + "' has no description");
    cases_.push_back({std::move(info), std::move(body)});
}

const Case* Registry::find(std::string_view id) const {
    for (const Case& c : cases_)
        if (c.info.id == id) return &c;
    return nullptr;
}

std::vector<const Case*> Registry::select(std::span<const std::string> globs,
                                          std::span<const ClientApi> apis) const {
    std::vector<const Case*> out;
    for (const Case& c : cases_) {
        if (!apis.empty() && std::find(apis.begin(), apis.end(), c.info.api) == apis.end())
            continue;
        const bool match = globs.empty() || std::any_of(globs.begin(), globs.end(), [&](auto& g) {
                               return globMatches(g, c.info.id);
                           });
        if (match) out.push_back(&c);
    }
    return out;
}

bool globMatches(std::string_view glob, std::string_view id) {
    return fnmatch(std::string(glob).c_str(), std::string(id).c_str(), 0) == 0;
}

}  // namespace glassay
