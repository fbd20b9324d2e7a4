#include "reference/aniso/lod.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::reference::aniso {

AffineMap footprint(double scaleX, double scaleY, double angleDeg, glm::dvec2 origin) {
    const double a = angleDeg * M_PI / 180.0;
    const glm::dvec2 major(std::cos(a), std::sin(a)), minor(-std::sin(a), std::cos(a));
    return AffineMap{origin, scaleX * major, scaleY * minor};
}

LambdaRange lambdaRange(const AffineMap& m, double slack) {
    const double mu = std::max(std::abs(m.dx.x), std::abs(m.dy.x));
    const double mv = std::max(std::abs(m.dx.y), std::abs(m.dy.y));
    return {std::log2(std::max(mu, mv)) - slack, std::log2(mu + mv) + slack};
}

LambdaRange lambdaRangeGl46(const AffineMap& m, double slack) {
    const double lo =
        std::max({std::abs(m.dx.x), std::abs(m.dy.x), std::abs(m.dx.y), std::abs(m.dy.y)});
    const double hi = std::sqrt(2.0) * std::max(std::abs(m.dx.x) + std::abs(m.dx.y),
                                                std::abs(m.dy.x) + std::abs(m.dy.y));
    return {std::log2(lo) - slack, std::log2(hi) + slack};
}

double anisoRatio(const AffineMap& m) {
    const double px = glm::length(m.dx), py = glm::length(m.dy);
    return std::max(px, py) / std::min(px, py);
}

}  // namespace glassay::reference::aniso
