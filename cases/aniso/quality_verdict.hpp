#pragma once
// What the two aniso quality cases share: the verdict when a bar is missed (the filtering scheme
// is implementation-defined, EXT_texture_filter_anisotropic 3.8.5, so a miss warns, never fails)
// and the cost of a draw, which both report.
#include <string>
#include <string_view>
#include <vector>

#include "harness/case.hpp"

namespace glassay::cases::aniso {

// Sets `v` to Warn: the count of missed bars `where` (" on the receding plane", or empty), each
// miss on its own line, then `details`.
void warnQualityMissed(Verdict& v, std::string_view where, const std::vector<std::string>& missed,
                       const std::string& details);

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
