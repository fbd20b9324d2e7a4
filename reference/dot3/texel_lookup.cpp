#include "reference/dot3/texel_lookup.hpp"

#include <array>
#include <cstdint>

#include "reference/dot3/raster.hpp"

namespace glassay::reference::dot3 {

namespace {
// b / 255.0 for every byte, the value Interval::byte computes: texelAt runs for two textures of
// every pixel, and four divisions per texel were most of its time.
const std::array<double, 256> kByteValues = [] {
    std::array<double, 256> t{};
    for (int b = 0; b < 256; ++b) t[b] = Interval::byte(b).lo;
    return t;
}();
}  // namespace

ColorInterval texelAt(const analysis::Image8& tex, int x, int y, WindowSpan span) {
    ColorInterval out{};
    const TexelRange ry = nearestTexelRange((y + 0.5 - span.y0) / span.h, tex.height),
                     rx = nearestTexelRange((x + 0.5 - span.x0) / span.w, tex.width);
    const std::uint8_t* first = &tex.at(rx.lo, ry.lo, 0);
    for (int c = 0; c < 4; ++c) out[c] = Interval::exact(kByteValues[first[c]]);
    if (rx.lo == rx.hi && ry.lo == ry.hi) return out;  // the usual single texel
    for (int ty = ry.lo; ty <= ry.hi; ++ty)
        for (int tx = rx.lo; tx <= rx.hi; ++tx) {
            const std::uint8_t* t = &tex.at(tx, ty, 0);
            for (int c = 0; c < 4; ++c) out[c] = hull(out[c], Interval::exact(kByteValues[t[c]]));
        }
    return out;
}

}  // namespace glassay::reference::dot3
