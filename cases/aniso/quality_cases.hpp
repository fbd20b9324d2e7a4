#pragma once
// The bodies of the quality group's cases (registered in quality.cpp).
#include "harness/case.hpp"

namespace glassay::cases::aniso {

// Planes at fixed tilts against the ideal image, at each level of anisotropy
// (quality_sharpness.cpp).
Verdict sharpnessVsIdeal(CaseContext& ctx);

// Bilinear, trilinear and anisotropic filtering on a receding plane in motion, per band of
// footprint ratio (quality_motion.cpp).
Verdict filterComparison(CaseContext& ctx);

}  // namespace glassay::cases::aniso
