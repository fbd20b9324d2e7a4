#pragma once
// Quality of one filtered band against the ideal image: error, surviving modulation of a grating
// (sharpness) and energy the ideal does not have (aliasing). Measured on channel 0, over rows
// [y0, y1) of both images.
#include "core/image.hpp"

namespace glassay::analysis::aniso {

struct BandQuality {
    double rmsError = 0;         // RMS of actual - ideal, 8-bit units
    double modulation = 0;       // standard deviation of actual
    double idealModulation = 0;  // standard deviation of the ideal
    double sharpness = 0;        // modulation / idealModulation (1: as sharp as the ideal)
    double excessEnergy = 0;     // max(0, variance(actual) - variance(ideal)): aliasing
};

BandQuality bandQuality(const core::Image8& actual, const core::ImageF& ideal, int y0, int y1);

// Per-pixel variance over frames of the same channel (sparkle): the mean over rows [y0, y1).
double meanTemporalVariance(const core::Image8* frames, int count, int y0, int y1);

}  // namespace glassay::analysis::aniso
