#include "reference/dot3/texel_lookup.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace glassay::reference::dot3 {

namespace {
// b / 255.0 for every byte, the value Interval::byte computes: texelAt runs for two textures of
// every pixel, and four divisions per texel were most of its time.
const std::array<double, 256> kByteValues = [] {
    std::array<double, 256> t{};
    for (int b = 0; b < 256; ++b) t[b] = Interval::byte(b).lo;
    return t;
}();

// The texture source color of the texels [rx] x [ry]: exact for one, their hull otherwise.
ColorInterval texelsIn(const core::Image8& tex, TexelRange rx, TexelRange ry) {
    ColorInterval out{};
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

TexelRange columnRange(int x, WindowSpan span, int size) {
    return nearestTexelRange((x + 0.5 - span.x0) / span.w, size);
}
TexelRange rowRange(int y, WindowSpan span, int size) {
    return nearestTexelRange((y + 0.5 - span.y0) / span.h, size);
}

}  // namespace

ColorInterval texelAt(const core::Image8& tex, int x, int y, WindowSpan span) {
    return texelsIn(tex, columnRange(x, span, tex.width), rowRange(y, span, tex.height));
}

NearestTexels::NearestTexels(const core::Image8& tex, WindowSpan span, int width, int height)
    : tex_(tex), span_(span) {
    columns_.reserve(static_cast<std::size_t>(std::max(0, width)));
    for (int x = 0; x < width; ++x) columns_.push_back(columnRange(x, span, tex.width));
    rows_.reserve(static_cast<std::size_t>(std::max(0, height)));
    for (int y = 0; y < height; ++y) rows_.push_back(rowRange(y, span, tex.height));
}

ColorInterval NearestTexels::at(int x, int y) const {
    if (x < 0 || y < 0 || x >= static_cast<int>(columns_.size()) ||
        y >= static_cast<int>(rows_.size()))
        return texelAt(tex_, x, y, span_);
    return texelsIn(tex_, columns_[static_cast<std::size_t>(x)],
                    rows_[static_cast<std::size_t>(y)]);
}

}  // namespace glassay::reference::dot3
