#pragma once
// Quality of one filtered band against the ideal image: error, surviving modulation of a grating
// (sharpness) and energy the ideal does not have (aliasing). Measured on channel 0, over rows
// [y0, y1) of both images.
#include <vector>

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

// Rows [y0, y1) of an image.
struct RowSpan {
    int y0 = 0, y1 = 0;
};

// RMS of channel 0 of a - b over the rows of every span, pooled (0 over no pixels): how far apart
// two renderings are where they are judged.
double rmsDifference(const core::Image8& a, const core::Image8& b,
                     const std::vector<RowSpan>& rows);

// Per-pixel variance over frames of the same channel (sparkle): the mean over rows [y0, y1).
double meanTemporalVariance(const core::Image8* frames, int count, int y0, int y1);

}  // namespace glassay::analysis::aniso
