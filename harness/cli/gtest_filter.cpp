#include "harness/cli/gtest_filter.hpp"

#include <algorithm>

namespace glassay::cli {

namespace {

std::vector<std::string> splitPatterns(std::string_view list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(':', start), list.size());
        out.emplace_back(list.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

}  // namespace

// Iterative, with one backtrack point for the last *: linear in practice, no recursion on
// long filters (deqp-runner passes up to 500 names).
bool gtestGlobMatches(std::string_view pattern, std::string_view name) {
    std::size_t p = 0, n = 0, starP = std::string_view::npos, starN = 0;
    while (n < name.size()) {
        if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
            ++p;
            ++n;
        } else if (p < pattern.size() && pattern[p] == '*') {
            starP = p++;
            starN = n;
        } else if (starP != std::string_view::npos) {
            p = starP + 1;
            n = ++starN;
        } else {
            return false;
        }
    }
    while (p < pattern.size() && pattern[p] == '*') ++p;
    return p == pattern.size();
}

GtestFilter::GtestFilter(std::string_view filter) {
    const std::size_t dash = filter.find('-');
    const std::string_view pos = filter.substr(0, dash);
    positive_ = pos.empty() ? std::vector<std::string>{"*"} : splitPatterns(pos);
    if (dash != std::string_view::npos) negative_ = splitPatterns(filter.substr(dash + 1));
}

bool GtestFilter::matches(std::string_view name) const {
    auto hit = [&](const std::string& p) { return gtestGlobMatches(p, name); };
    return std::any_of(positive_.begin(), positive_.end(), hit) &&
           std::none_of(negative_.begin(), negative_.end(), hit);
}

}  // namespace glassay::cli
