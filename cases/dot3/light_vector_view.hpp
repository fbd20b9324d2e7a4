#pragma once
// Showing the encoded light vectors themselves rather than the lighting they give: unit 0 REPLACE
// of the primary color, so each pixel's bytes are the vector as shading delivered it. The cases
// that check how the vector is shaded (smooth, flat, per primitive) draw and predict through it.
#include <functional>
#include <vector>

#include "cases/dot3/combine_gl.hpp"
#include "harness/case.hpp"
#include "reference/dot3/expectation.hpp"

namespace glassay::cases::dot3 {

// REPLACE with RGB from `rgbSource` (SRC_COLOR) and alpha from the primary color (SRC_ALPHA): a
// stage that passes one source on unchanged.
ref::Stage replaceStage(ref::Source rgbSource);

class LightVectorView {
  public:
    // Draws with ShadeModel(FLAT) or SMOOTH (SMOOTH again afterwards); `draw` sends the geometry
    // in window coordinates. Returns the color buffer read back.
    core::Image8 render(CaseContext& ctx, bool flat, const std::function<void()>& draw) const;
    // The reference's setup of a pixel that shading gives the primary color `primary`; it points
    // into this view, so the view must outlive the expectation computed from it.
    ref::PixelSetup pixel(const ref::ColorInterval& primary) const;

  private:
    std::vector<ref::Stage> stages_{replaceStage(ref::Source::PrimaryColor)};
};

}  // namespace glassay::cases::dot3
