#pragma once
// What the image writers share: row order, shape checks and their errors. Image rows run bottom
// to top (as glReadPixels returns them); PNG and EXR store the top row first, so every writer and
// reader flips.
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "core/image.hpp"

namespace glassay::reports::image_files {

[[noreturn]] inline void failImage(std::string_view action, const std::filesystem::path& path,
                                   std::string_view why) {
    throw std::runtime_error(fmt::format("cannot {} '{}': {}", action, path.string(), why));
}

template <typename T>
std::vector<T> rowsFlipped(const core::Image<T>& img) {
    const std::size_t rowLength = static_cast<std::size_t>(img.width) * img.channels;
    std::vector<T> out(img.data.size());
    for (int y = 0; y < img.height; ++y) {
        const auto source = img.data.begin() + static_cast<std::ptrdiff_t>(y * rowLength);
        std::copy_n(source, rowLength,
                    out.begin() + static_cast<std::ptrdiff_t>((img.height - 1 - y) * rowLength));
    }
    return out;
}

template <typename T>
void checkShape(std::string_view action, const std::filesystem::path& path,
                const core::Image<T>& img) {
    if (img.width <= 0 || img.height <= 0)
        failImage(action, path, fmt::format("empty image {}x{}", img.width, img.height));
    if (img.channels < 1 || img.channels > 4)
        failImage(action, path, fmt::format("{} channels (1 to 4 supported)", img.channels));
    if (img.data.size() != img.pixelCount() * img.channels)
        failImage(action, path, "pixel data does not match width, height and channels");
}

}  // namespace glassay::reports::image_files
