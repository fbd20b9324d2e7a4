#include "analysis/dot3/vector_quality.hpp"

#include <cmath>

namespace glassay::analysis::dot3 {

double encodedLength(const core::Image8& img, int x, int y) {
    double sum = 0;
    for (int c = 0; c < 3; ++c) {
        const double v = 2.0 * img.at(x, y, c) / 255.0 - 1.0;
        sum += v * v;
    }
    return std::sqrt(sum);
}

std::vector<double> columnLengths(const core::Image8& img, int x0, int x1, int y0, int y1) {
    std::vector<double> out;
    for (int x = x0; x < x1; ++x) {
        double sum = 0;
        for (int y = y0; y < y1; ++y) sum += encodedLength(img, x, y);
        out.push_back(y1 > y0 ? sum / (y1 - y0) : 0.0);
    }
    return out;
}

ErrorStats redError(const core::Image8& img, const core::ImageF& ideal, int x0, int x1, int y0, int y1) {
    ErrorStats s;
    double sum = 0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const double e = std::abs(img.at(x, y, 0) - static_cast<double>(ideal.at(x, y, 0)));
            sum += e;
            ++n;
            if (e > s.max) {
                s.max = e;
                s.maxX = x;
                s.maxY = y;
            }
        }
    s.mean = n ? sum / n : 0.0;
    return s;
}

}  // namespace glassay::analysis::dot3
