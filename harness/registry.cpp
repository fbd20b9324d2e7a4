#include "harness/registry.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <regex>
#include <stdexcept>

namespace glassay {

void Registry::add(CaseInfo info, CaseBody body) {
    static const std::regex idPattern(R"([a-z0-9]+\.[a-z0-9_]+\.[a-z0-9_.\-]+)");
    if (!std::regex_match(info.id, idPattern))
        throw std::logic_error("case id '" + info.id + "' is not feature.group.variant");
    const std::string feature = info.id.substr(0, info.id.find('.'));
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

std::vector<const Case*> Registry::select(std::span<const std::string> globs) const {
    std::vector<const Case*> out;
    for (const Case& c : cases_) {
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
