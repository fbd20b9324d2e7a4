#pragma once
// The bodies of the quality group's cases (registered in quality.cpp), and their scenes drawn
// another way: through GLSL on the shader APIs (glsl_quality.cpp), scored by the same metrics
// and bars.
#include <functional>
#include <vector>

#include "cases/aniso/textured_bands.hpp"
#include "harness/case.hpp"
#include "reference/aniso/receding_plane.hpp"

namespace glassay::cases::aniso {

// Planes at fixed tilts against the ideal image, at each level of anisotropy
// (quality_sharpness.cpp).
Verdict sharpnessVsIdeal(CaseContext& ctx);
// The same with `draw` drawing sharpnessBands with the bound kSharpnessTextureSize texture.
Verdict sharpnessVsIdeal(CaseContext& ctx, const std::function<void()>& draw);
std::vector<Band> sharpnessBands(int width, int height);
constexpr int kSharpnessTextureSize = 256;

// Bilinear, trilinear and anisotropic filtering on a receding plane in motion, per band of
// footprint ratio (quality_motion.cpp).
Verdict filterComparison(CaseContext& ctx);
// The same with `draw(slide)` drawing motionPlane slid `slide` texels along v with the bound
// kMotionTextureSize texture.
Verdict filterComparison(CaseContext& ctx, const std::function<void(double)>& draw);
ref::RecedingPlane motionPlane(int width, int height);
constexpr int kMotionTextureSize = 256;

}  // namespace glassay::cases::aniso
