#include "reference/dot3/normal_map.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glassay::reference::dot3 {

std::uint8_t encodeSigned(double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp((v * 0.5 + 0.5) * 255.0, 0.0, 255.0)));
}

double decodeSigned(int b) {
    return 2.0 * b / 255.0 - 1.0;
}

glm::dvec3 decodeVector(int r, int g, int b) {
    return {decodeSigned(r), decodeSigned(g), decodeSigned(b)};
}

core::Image8 normalMapFromHeights(const core::Image8& heights, double bumpiness) {
    const int w = heights.width, h = heights.height;
    auto height = [&](int x, int y) {
        return heights.at(std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1)) / 255.0;
    };
    core::Image8 out(w, h, 4, 255);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double dx = (height(x + 1, y) - height(x - 1, y)) * 0.5 * w;
            const double dy = (height(x, y + 1) - height(x, y - 1)) * 0.5 * h;
            const glm::dvec3 n = glm::normalize(glm::dvec3(-dx * bumpiness, -dy * bumpiness, 1.0));
            out.at(x, y, 0) = encodeSigned(n.x);
            out.at(x, y, 1) = encodeSigned(n.y);
            out.at(x, y, 2) = encodeSigned(n.z);
        }
    return out;
}

core::Image8 bumpyHeights(int width, int height) {
    core::Image8 out(width, height, 1, 0);
    struct Bump {
        double x, y, r, h;
    };
    const Bump bumps[] = {{0.3, 0.3, 0.18, 1.0}, {0.7, 0.35, 0.12, 0.8}, {0.45, 0.72, 0.2, 0.9}};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double u = (x + 0.5) / width, v = (y + 0.5) / height;
            double z = 0.25 * (0.5 + 0.5 * std::sin(u * 12.0));  // the ridge
            for (const Bump& b : bumps) {
                const double d = std::hypot(u - b.x, v - b.y) / b.r;
                if (d < 1) z += b.h * 0.5 * (1 + std::cos(d * M_PI)) * 0.6;
            }
            out.at(x, y) = static_cast<std::uint8_t>(std::lround(std::clamp(z, 0.0, 1.0) * 255));
        }
    return out;
}

core::Image8 checkerBase(int width, int height, int cells) {
    core::Image8 out(width, height, 4, 255);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const bool odd = ((x * cells / width) + (y * cells / height)) % 2 != 0;
            const std::uint8_t c[3] = {static_cast<std::uint8_t>(odd ? 230 : 200),
                                       static_cast<std::uint8_t>(odd ? 180 : 210),
                                       static_cast<std::uint8_t>(odd ? 90 : 240)};
            for (int k = 0; k < 3; ++k) out.at(x, y, k) = c[k];
        }
    return out;
}

}  // namespace glassay::reference::dot3
