#pragma once
// Quality of a filter on a moving plane, against the ideal at the same positions, per band of
// pixels (a band: the pixels whose footprint ratio lies in one range, known from geometry).
//
// The frames show the plane slid along v by 0, 1/2, 1 and 3/2 texels (reference/aniso/
// receding_plane.hpp): the grating across the plane does not move, the row pattern along it is
// negated by a one-texel slide. So, for any filter that is linear in the texels:
//   static image  = mean of the frames          (the grating's image alone),
//   moving image  = (frame 0 - frame 2) / 2     (the row pattern's image alone).
// Measured on channel 0, in 8-bit units.
#include <vector>

#include "core/image.hpp"

namespace glassay::analysis::aniso {

constexpr int kMotionFrames = 4;  // slides 0, 1/2, 1, 3/2 texels

struct MotionQuality {
    std::size_t pixels = 0;
    double rmsError = 0;   // frame 0 against the ideal's frame 0
    double sharpness = 0;  // least-squares gain of the static image on the ideal's (1: as sharp)
    // RMS of the moving image minus the ideal's: the row pattern let through where the ideal
    // (nearly) averages it away: energy where the ideal is flat.
    double aliasing = 0;
    double idealMoving = 0;  // RMS of the ideal's own moving image (near 0 where it is flat)
    // Sparkle: the square root of the mean over pixels of the variance over the frames of
    // (actual - ideal): how much a pixel flickers that the ideal does not.
    double sparkle = 0;
};

// `band` holds a band index per pixel (width x height, one channel; negative: not judged);
// the result has one entry per band 0..bandCount-1.
std::vector<MotionQuality> motionQuality(const std::vector<core::Image8>& frames,
                                         const std::vector<core::ImageF>& ideals, const core::Image<int>& band,
                                         int bandCount);

// Several bandings of the same pixels (the bands of a case and their pooled union, say) in one
// pass over the frames: one result per banding, each as motionQuality gives it alone.
struct Banding {
    const core::Image<int>* band;
    int bandCount;
};
std::vector<std::vector<MotionQuality>> motionQuality(const std::vector<core::Image8>& frames,
                                                      const std::vector<core::ImageF>& ideals,
                                                      const std::vector<Banding>& bandings);

}  // namespace glassay::analysis::aniso
