#pragma once
// Checks of state and errors the spec fixes exactly. Each broken rule becomes one line of the
// verdict's message, naming the call, what the spec demands and where it says so.
//
// A case that checks several independent rules names them: rule("getfv_clamped", "...") starts
// a rule that the expectations after it belong to, until the next rule(). The verdict then has
// one RuleResult per named rule (a row "<id>@<rule>" that a baseline can list), so a rule newly
// broken in a case that already fails is seen. Expectations before the first rule() belong to
// the case as a whole. The case's own message lists every broken line, named rules or not.
#include <string>
#include <string_view>
#include <vector>

#include "harness/case.hpp"

namespace glassay::cases {

class Rules {
  public:
    explicit Rules(const gl::Api& gl) : gl_(gl) { drainErrors(); }

    // The error the previous calls produced must be `expected` (GL_NO_ERROR for none).
    void expectError(GLenum expected, std::string_view call, std::string_view source);
    void expectNoError(std::string_view call, std::string_view source) {
        expectError(GL_NO_ERROR, call, source);
    }
    // A queried enum or integer must equal what the spec says.
    void expectEnum(std::string_view query, GLint actual, GLenum expected, std::string_view source);
    void expectInt(std::string_view query, GLint actual, GLint expected, std::string_view source);
    void expectFloat(std::string_view query, float actual, float expected, std::string_view source);
    void expectTrue(bool ok, std::string_view what, std::string_view source);

    // Begins the rule `name` ([a-z0-9_]+, public like a case id: never rename one), or goes
    // back to it when it was begun before (a loop whose every step checks several rules).
    // `demand` says in one line what the rule demands: the rule's message when it holds. A name
    // that cannot be a row is glassay's bug: std::logic_error.
    void rule(std::string_view name, std::string_view demand = {});

    bool ok() const { return broken_.empty(); }
    // Pass with `passMessage`, or fail listing every broken line; with one RuleResult per named
    // rule, Pass with its demand or Fail with its own broken lines.
    Verdict verdict(std::string passMessage) const;

  private:
    GLenum drainErrors();
    void broke(std::string line);  // to the case's lines and to the current rule's

    struct NamedRule {
        std::string name, demand;
        std::vector<std::string> broken;
    };

    const gl::Api& gl_;
    std::vector<std::string> broken_;
    std::vector<NamedRule> rules_;
    static constexpr std::size_t kNoRule = static_cast<std::size_t>(-1);
    std::size_t current_ = kNoRule;  // index in rules_; none before the first rule()
};

// Runs `call` (a GL call expression), then checks that it generated `expected`. The message
// quotes the call as the code writes it, so the two cannot drift apart:
//   GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM, gl.StencilFunc(GL_INVERT, 0, 0xFF), kErrors);
// fails with "StencilFunc(GL_INVERT, 0, 0xFF) generated GL_NO_ERROR where the spec demands
// GL_INVALID_ENUM; <source>". GLASSAY_EXPECT_ERROR_AT adds the values a loop gives the call's
// variables ("face = GL_TEXTURE_CUBE_MAP_POSITIVE_X"), which its text alone does not show.
// Each macro quotes `call` itself: passed on to another macro, its GL tokens would be expanded
// to numbers before being quoted.
#define GLASSAY_EXPECT_ERROR(rules, expected, call, source) \
    GLASSAY_CHECK_CALL_ERROR(rules, expected, call, #call, std::string_view{}, source)
#define GLASSAY_EXPECT_NO_ERROR(rules, call, source) \
    GLASSAY_CHECK_CALL_ERROR(rules, GL_NO_ERROR, call, #call, std::string_view{}, source)
#define GLASSAY_EXPECT_ERROR_AT(rules, expected, call, where, source) \
    GLASSAY_CHECK_CALL_ERROR(rules, expected, call, #call, where, source)
#define GLASSAY_CHECK_CALL_ERROR(rules, expected, call, written, where, source)                  \
    do {                                                                                         \
        call;                                                                                    \
        (rules).expectError((expected), ::glassay::cases::callText(written, (where)), (source)); \
    } while (0)

// "gl.StencilFunc(GL_INVERT, 0, 0xFF)" as "StencilFunc(GL_INVERT, 0, 0xFF)", with ` with <where>`
// when `where` is not empty.
std::string callText(std::string_view written, std::string_view where);

// A limit must be at least the spec's minimum. The value is reported as a metric either way.
Verdict atLeast(std::string_view name, double value, double minimum, std::string_view source);

}  // namespace glassay::cases
