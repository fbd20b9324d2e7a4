#pragma once
// The list of cases, in the order they are reported. Built explicitly at start-up by
// cases::addAll(registry): no static registration, no globals.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/case.hpp"

namespace glassay {

inline constexpr std::string_view kFeatures[] = {"cubemap", "aniso", "dot3", "stencil"};

class Registry {
  public:
    // Throws std::logic_error for a malformed or duplicate id: a glassay bug, caught by tests.
    void add(CaseInfo info, CaseBody body);

    const std::vector<Case>& all() const { return cases_; }
    const Case* find(std::string_view id) const;
    // Cases whose id matches any of the shell-style globs; every case when there are none.
    std::vector<const Case*> select(std::span<const std::string> globs) const;

  private:
    std::vector<Case> cases_;
};

// Shell-style glob over the whole id (fnmatch without FNM_PATHNAME: '*' also crosses dots).
bool globMatches(std::string_view glob, std::string_view id);

}  // namespace glassay
