#include "reference/dot3/shader_precision.hpp"

#include <algorithm>
#include <cmath>

#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {

Interval decodedTexel(Interval texel, ShaderPrecision p) {
    const Interval unit = rounded(texel, p);  // b / 255 converted
    return rounded(rounded(unit * 2.0, p) + -1.0, p);
}

UnormBytes unormBytes(Interval v) {
    const Interval c = clamp01(v);
    // A tiny guard against the reference's own floating-point noise at exact integers.
    const double lo = exactRounding::floor(c.lo * 255.0 + 1e-9),
                 hi = exactRounding::ceil(c.hi * 255.0 - 1e-9);
    return {static_cast<int>(std::clamp(lo, 0.0, 255.0)),
            static_cast<int>(std::clamp(hi, 0.0, 255.0))};
}

Interval shaderDot3(const std::array<int, 3>& normalTexel, const Vec3Interval& light,
                    ShaderPrecision p) {
    Vec3Interval n;
    for (int i = 0; i < 3; ++i) n[i] = decodedTexel(Interval::byte(normalTexel[i]), p);
    return dotProduct(n, light, p);  // clamp(., 0, 1) is exact: unormBytes clamps
}

ShaderDot3::ShaderDot3(ShaderPrecision p) : p_(p) {
    for (int b = 0; b < 256; ++b) decoded_[b] = decodedTexel(Interval::byte(b), p);
}

}  // namespace glassay::reference::dot3
