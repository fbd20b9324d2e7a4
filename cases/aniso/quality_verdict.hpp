#pragma once
// What the two aniso quality cases share: the verdict when a bar is missed (the filtering scheme
// is implementation-defined, EXT_texture_filter_anisotropic 3.8.5, so a miss warns, never fails),
// the bars grouped into the rules they test, and the cost of a draw, which both report.
#include <string>
#include <string_view>
#include <vector>

#include "harness/case.hpp"

namespace glassay::cases::aniso {

// Sets `v` to Warn: the count of missed bars `where` (" on the receding plane", or empty), each
// miss on its own line, then `details`.
void warnQualityMissed(Verdict& v, std::string_view where, const std::vector<std::string>& missed,
                       const std::string& details);

// The bars of a quality case grouped by the rule each one tests. Every rule becomes a row
// "<id>@<rule>": Warn with the bars it missed (never Fail: quality is not specified), or Pass
// with what it demands. Rule names are public like case ids: never rename one.
class QualityBars {
  public:
    // Declares a rule, in the order the verdict lists them, and its demand in one line.
    void rule(std::string name, std::string demand);
    // A bar `rule` (declared before) missed; the case's message lists every miss in this order.
    void miss(std::string_view rule, std::string line);

    const std::vector<std::string>& missed() const { return missed_; }
    // One RuleResult per declared rule.
    void addRulesTo(Verdict& v) const;

  private:
    struct Rule {
        std::string name, demand;
        std::vector<std::string> missed;
    };
    std::vector<Rule> rules_;
    std::vector<std::string> missed_;
};

// Runs `draw` in a Render phase of its own and returns that phase's milliseconds: the phase ends
// with glFinish, so the draw's GL work is in them. Inside another open phase it still counts
// `draw` alone: opening this phase charges the outer one's time before the start is read.
template <typename Draw>
double renderMs(CaseContext& ctx, Draw&& draw) {
    double before = 0;
    {
        auto t = ctx.phase(Phase::Render);
        before = ctx.timing().render_s;
        draw();
    }
    return (ctx.timing().render_s - before) * 1000.0;
}

}  // namespace glassay::cases::aniso
