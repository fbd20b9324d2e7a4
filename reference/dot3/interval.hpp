#pragma once
// dot3's intervals are the base library's (core/interval.hpp), named in the dot3 reference's
// namespace where its combiner arithmetic uses them.
#include "core/interval.hpp"

namespace glassay::reference::dot3 {

using core::bytesColor;
using core::clamp01;
using core::ColorInterval;
using core::hull;
using core::Interval;
using core::oneMinus;

}  // namespace glassay::reference::dot3
