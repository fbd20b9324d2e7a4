#include "cases/aniso/filter_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::cases::aniso {

int lowerBound(float lo, int stages) {
    return std::clamp(static_cast<int>(std::floor(lo + 0.49f)) - 1 - stages, 0, 255);
}

int upperBound(float hi, int stages) {
    return std::clamp(static_cast<int>(std::ceil(hi - 0.49f)) + 1 + stages, 0, 255);
}

ref::LambdaRange allowedLambda(const ref::AffineMap& m, double lambdaSlack, RhoBounds rho) {
    return rho == RhoBounds::Gl46 ? ref::lambdaRangeGl46(m, lambdaSlack)
                                  : ref::lambdaRange(m, lambdaSlack);
}

FilterExpectation filterExpectation(const ref::MipChain& tex, const ref::Sampling& sampling,
                                    const std::vector<Band>& bands, int width, int height,
                                    double lambdaSlack, RhoBounds rho) {
    FilterExpectation e;
    e.bounds.lo = core::Image8(width, height, 4, 0);
    e.bounds.hi = core::Image8(width, height, 4, 255);
    e.bounds.mask = core::Image8(width, height, 1, 0);
    e.ideal = core::Image8(width, height, 4, 0);
    const int baseWidth = tex.levels[sampling.baseLevel].width;
    const int baseHeight = tex.levels[sampling.baseLevel].height;
    const int stages = sampling.minFilter == ref::MinFilter::Nearest              ? 0
                       : sampling.minFilter == ref::MinFilter::LinearMipmapLinear ? 3
                                                                                  : 2;
    for (int y = 0; y < height; ++y) {
        const Band* b = judgedBand(bands, y);
        if (!b) continue;
        const ref::LambdaRange lambda = allowedLambda(b->map, lambdaSlack, rho);
        const double rhoExact = std::max(glm::length(b->map.dx), glm::length(b->map.dy));
        const double lambdaExact = std::log2(rhoExact);
        for (int x = 0; x < width; ++x) {
            const glm::dvec2 uv = b->map.at(x + 0.5, y + 0.5);
            const double s = uv.x / baseWidth, t = uv.y / baseHeight;
            const ref::ValueRange r = ref::filterRange(
                tex, sampling, s, t, coordinateError(uv.x, uv.y, baseWidth), lambda.lo, lambda.hi);
            const auto exact = ref::filterExact(tex, sampling, s, t, lambdaExact);
            e.bounds.mask.at(x, y) = 255;
            for (int c = 0; c < 4; ++c) {
                e.bounds.lo.at(x, y, c) = static_cast<std::uint8_t>(lowerBound(r.lo[c], stages));
                e.bounds.hi.at(x, y, c) = static_cast<std::uint8_t>(upperBound(r.hi[c], stages));
                e.ideal.at(x, y, c) =
                    static_cast<std::uint8_t>(std::clamp(std::lround(exact[c]), 0L, 255L));
            }
        }
    }
    return e;
}

}  // namespace glassay::cases::aniso
