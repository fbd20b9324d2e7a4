#include "reference/dot3/precision.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::reference::dot3 {

Interval roundToBytes(Interval v) {
    const double lo = std::floor(v.lo * 255.0 + kGridTolerance);
    const double hi = std::ceil(v.hi * 255.0 - kGridTolerance);
    return {std::clamp(lo, 0.0, 255.0) / 255.0, std::clamp(hi, 0.0, 255.0) / 255.0};
}

ByteRange allowedBytes(Interval v) {
    const int lo = static_cast<int>(std::lround(v.lo * 255.0)) - kFinalSlackUnits;
    const int hi = static_cast<int>(std::lround(v.hi * 255.0)) + kFinalSlackUnits;
    return {std::max(lo, 0), std::min(hi, 255)};
}

}  // namespace glassay::reference::dot3
