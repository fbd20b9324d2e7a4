#include "cases/common/rules.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "harness/gl/enum_names.hpp"

namespace glassay::cases {

GLenum Rules::drainErrors() {
    GLenum first = GL_NO_ERROR;
    for (int i = 0; i < 16; ++i) {  // bounded: a lost context reports an error forever
        const GLenum e = gl_.GetError();
        if (e == GL_NO_ERROR) break;
        if (first == GL_NO_ERROR) first = e;
    }
    return first;
}

void Rules::expectError(GLenum expected, std::string_view call, std::string_view source) {
    const GLenum actual = drainErrors();
    if (actual == expected) return;
    broke(fmt::format("{} generated {} where the spec demands {}; {}", call, gl::enumName(actual),
                      gl::enumName(expected), source));
}

void Rules::expectEnum(std::string_view query, GLint actual, GLenum expected,
                       std::string_view source) {
    if (static_cast<GLenum>(actual) == expected) return;
    broke(fmt::format("{} returned {} where the spec demands {}; {}", query,
                      gl::enumName(static_cast<GLenum>(actual)), gl::enumName(expected), source));
}

void Rules::expectInt(std::string_view query, GLint actual, GLint expected,
                      std::string_view source) {
    if (actual == expected) return;
    broke(fmt::format("{} returned {} where the spec demands {}; {}", query, actual, expected,
                      source));
}

void Rules::expectFloat(std::string_view query, float actual, float expected,
                        std::string_view source) {
    if (actual == expected) return;
    broke(fmt::format("{} returned {} where the spec demands {}; {}", query, actual, expected,
                      source));
}

void Rules::expectTrue(bool ok, std::string_view what, std::string_view source) {
    if (!ok) broke(fmt::format("{}; {}", what, source));
}

void Rules::rule(std::string_view name, std::string_view demand) {
    if (!reports::validRuleName(name))
        throw std::logic_error(fmt::format("rule name '{}' is not [a-z0-9_]+", name));
    for (std::size_t i = 0; i < rules_.size(); ++i)
        if (rules_[i].name == name) {
            current_ = i;
            if (rules_[i].demand.empty()) rules_[i].demand = demand;
            return;
        }
    rules_.push_back({std::string(name), std::string(demand), {}});
    current_ = rules_.size() - 1;
}

void Rules::broke(std::string line) {
    if (current_ != kNoRule) rules_[current_].broken.push_back(line);
    broken_.push_back(std::move(line));
}

namespace {

// One line as it is, several counted: "<n> <what> broken:" and a line each.
std::string listBroken(const std::vector<std::string>& broken, std::string_view what) {
    std::string msg = broken.size() == 1 ? "" : fmt::format("{} {} broken:", broken.size(), what);
    for (const std::string& b : broken) msg += (msg.empty() ? "" : "\n") + b;
    return msg;
}

}  // namespace

Verdict Rules::verdict(std::string passMessage) const {
    Verdict v = broken_.empty() ? Verdict::pass(std::move(passMessage))
                                : Verdict::fail(listBroken(broken_, "rules"));
    for (const NamedRule& r : rules_) {
        if (r.broken.empty())
            v.addRule(r.name, Status::Pass, r.demand.empty() ? "holds" : r.demand);
        else
            v.addRule(r.name, Status::Fail, listBroken(r.broken, "checks"));
    }
    return v;
}

std::string callText(std::string_view written, std::string_view where) {
    if (written.starts_with("gl.")) written.remove_prefix(3);
    std::string text(written);
    if (!where.empty()) text += fmt::format(" with {}", where);
    return text;
}

Verdict atLeast(std::string_view name, double value, double minimum, std::string_view source) {
    Verdict v =
        value >= minimum
            ? Verdict::pass(
                  fmt::format("{} is {} (the spec's minimum is {})", name, value, minimum))
            : Verdict::fail(fmt::format("{} is {}, below the minimum {} the spec demands; {}", name,
                                        value, minimum, source));
    v.metrics[std::string(name)] = value;
    return v;
}

}  // namespace glassay::cases
