#pragma once
// Checks of state and errors the spec fixes exactly. Each broken rule becomes one line of the
// verdict's message, naming the call, what the spec demands and where it says so.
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

    bool ok() const { return broken_.empty(); }
    // Pass with `passMessage`, or fail listing every broken rule.
    Verdict verdict(std::string passMessage) const;

  private:
    GLenum drainErrors();

    const gl::Api& gl_;
    std::vector<std::string> broken_;
};

// A limit must be at least the spec's minimum. The value is reported as a metric either way.
Verdict atLeast(std::string_view name, double value, double minimum, std::string_view source);

}  // namespace glassay::cases
