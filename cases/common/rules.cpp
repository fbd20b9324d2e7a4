#include "cases/common/rules.hpp"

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
    broken_.push_back(fmt::format("{} generated {} where the spec demands {}; {}", call,
                                  gl::enumName(actual), gl::enumName(expected), source));
}

void Rules::expectEnum(std::string_view query, GLint actual, GLenum expected,
                       std::string_view source) {
    if (static_cast<GLenum>(actual) == expected) return;
    broken_.push_back(fmt::format("{} returned {} where the spec demands {}; {}", query,
                                  gl::enumName(static_cast<GLenum>(actual)), gl::enumName(expected),
                                  source));
}

void Rules::expectInt(std::string_view query, GLint actual, GLint expected,
                      std::string_view source) {
    if (actual == expected) return;
    broken_.push_back(fmt::format("{} returned {} where the spec demands {}; {}", query, actual,
                                  expected, source));
}

void Rules::expectFloat(std::string_view query, float actual, float expected,
                        std::string_view source) {
    if (actual == expected) return;
    broken_.push_back(fmt::format("{} returned {} where the spec demands {}; {}", query, actual,
                                  expected, source));
}

void Rules::expectTrue(bool ok, std::string_view what, std::string_view source) {
    if (!ok) broken_.push_back(fmt::format("{}; {}", what, source));
}

Verdict Rules::verdict(std::string passMessage) const {
    if (broken_.empty()) return Verdict::pass(std::move(passMessage));
    std::string msg = broken_.size() == 1 ? "" : fmt::format("{} rules broken:\n", broken_.size());
    for (const std::string& b : broken_) msg += (msg.empty() || msg.back() == '\n' ? "" : "\n") + b;
    return Verdict::fail(msg);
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
