#pragma once
// GoogleTest's --gtest_filter syntax, for glassay's gtest mode: "POS:POS-NEG:NEG", where each
// pattern is a glob with * and ?, and a name is taken when it matches a positive pattern (none
// given: every name) and no negative one.
#include <string>
#include <string_view>
#include <vector>

namespace glassay::cli {

class GtestFilter {
  public:
    explicit GtestFilter(std::string_view filter);
    bool matches(std::string_view name) const;

  private:
    std::vector<std::string> positive_, negative_;
};

// GoogleTest's glob: * matches any run of characters, ? any one character.
bool gtestGlobMatches(std::string_view pattern, std::string_view name);

}  // namespace glassay::cli
