#pragma once
// Turning a per-pixel bounds check into a verdict with the report's images.
#include <functional>
#include <string>

#include "analysis/dot3/bounds_check.hpp"
#include "harness/case.hpp"

namespace glassay::cases::dot3 {

struct Judgement {
    std::string rule;     // what must hold, e.g. "DOT3_RGB with RGB_SCALE 2 (ARB tokens)"
    std::string section;  // where the spec says so
    // Where OpenGL ES 1.1 says so, when its sections differ (empty: `section` holds for both).
    std::string esSection;
    // Optional: what was drawn at a pixel, for the message (the lattice names its tile's stage).
    std::function<std::string(int x, int y)> drawnAt;
};

// Compares, saves actual / expected / error (heat map) / difference, returns pass or fail with
// the first failing pixel, its channel, exact value, interval and distance.
Verdict judge(CaseContext& ctx, const core::Image8& actual, const core::ByteBounds& bounds,
              const Judgement& j);

}  // namespace glassay::cases::dot3
