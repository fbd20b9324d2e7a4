#pragma once
// Quality of encoded unit vectors as a driver drew them: how much interpolated light vectors
// shorten between vertices (to cos(angle / 2) at the middle), and how far the DOT3
// lighting drawn with them lies from lighting with the vector normalized at every pixel.
// Reported as metrics and plots, never judged: the shortening is the technique's, not the GL's.
#include <vector>

#include "core/image.hpp"

namespace glassay::analysis::dot3 {

// The length of the vector an RGB pixel encodes, each byte b meaning 2b / 255 - 1.
double encodedLength(const core::Image8& img, int x, int y);

// Per column x0..x1-1, the mean encoded length over rows y0..y1-1.
std::vector<double> columnLengths(const core::Image8& img, int x0, int x1, int y0, int y1);

struct ErrorStats {
    double mean = 0, max = 0;  // in 8-bit units
    int maxX = -1, maxY = -1;
};
// |red - ideal| over the pixels of a rectangle; `ideal` holds one value per pixel in 0..255.
ErrorStats redError(const core::Image8& img, const core::ImageF& ideal, int x0, int x1, int y0, int y1);

}  // namespace glassay::analysis::dot3
