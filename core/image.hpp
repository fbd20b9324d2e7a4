#pragma once
// A plain interleaved image in memory. Row 0 is the bottom row, as glReadPixels returns it;
// writers flip when a file format stores the top row first.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace glassay::core {

template <typename T>
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<T> data;

    Image() = default;
    Image(int w, int h, int c, T fill = T{})
        : width(w), height(h), channels(c), data(static_cast<std::size_t>(w) * h * c, fill) {}

    std::size_t index(int x, int y, int c = 0) const {
        return (static_cast<std::size_t>(y) * width + x) * channels + c;
    }
    T& at(int x, int y, int c = 0) { return data[index(x, y, c)]; }
    const T& at(int x, int y, int c = 0) const { return data[index(x, y, c)]; }
    std::size_t pixelCount() const { return static_cast<std::size_t>(width) * height; }
    bool sameShape(const Image& o) const {
        return width == o.width && height == o.height && channels == o.channels;
    }
};

using Image8 = Image<std::uint8_t>;
using ImageF = Image<float>;

}  // namespace glassay::core
