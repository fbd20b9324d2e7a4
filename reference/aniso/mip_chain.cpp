#include "reference/aniso/mip_chain.hpp"
#include "core/hash.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::reference::aniso {

namespace {

MipChain emptyChain(int size) {
    MipChain chain;
    for (int s = size;; s /= 2) {
        MipLevel l;
        l.width = l.height = std::max(1, s);
        l.rgba.assign(static_cast<std::size_t>(l.width) * l.height * 4, 255);
        chain.levels.push_back(std::move(l));
        if (s <= 1) break;
    }
    return chain;
}

}  // namespace

MipChain randomMipChain(int size, std::uint32_t seed) {
    MipChain chain = emptyChain(size);
    for (int l = 0; l < chain.levelCount(); ++l) {
        auto& px = chain.levels[l].rgba;
        for (std::size_t i = 0; i < px.size(); ++i) {
            if (i % 4 == 3) continue;
            px[i] = static_cast<std::uint8_t>(
                core::lowbias32(seed ^ core::lowbias32(l * 0x9E3779B9U ^ core::lowbias32(i))) >> 24);
        }
    }
    return chain;
}

MipChain levelColouredMipChain(int size, int allowedFirst, int allowedLast) {
    MipChain chain = emptyChain(size);
    for (int l = 0; l < chain.levelCount(); ++l) {
        const bool allowed = l >= allowedFirst && l <= allowedLast;
        const auto r = static_cast<std::uint8_t>(redOfLevel(l));
        const auto g = static_cast<std::uint8_t>(255 - r);
        auto& px = chain.levels[l].rgba;
        for (std::size_t i = 0; i < px.size(); i += 4) {
            px[i] = r;
            px[i + 1] = g;
            px[i + 2] = allowed ? 0 : kForbiddenBlue;
        }
    }
    return chain;
}

MipChain sineMipChain(int size, int cycles) {
    MipChain chain = emptyChain(size);
    std::vector<double> row(size);
    for (int i = 0; i < size; ++i)
        row[i] = 0.5 + 0.5 * std::sin(2.0 * M_PI * cycles * (i + 0.5) / size);
    for (int l = 0; l < chain.levelCount(); ++l) {
        MipLevel& lv = chain.levels[l];
        const int box = size / lv.width;  // texels of level 0 under one texel of this level
        for (int i = 0; i < lv.width; ++i) {
            double sum = 0;
            for (int k = 0; k < box; ++k) sum += row[i * box + k];
            const auto v = static_cast<std::uint8_t>(std::lround(255.0 * sum / box));
            for (int j = 0; j < lv.height; ++j)
                for (int c = 0; c < 3; ++c)
                    lv.rgba[(static_cast<std::size_t>(j) * lv.width + i) * 4 + c] = v;
        }
    }
    return chain;
}

}  // namespace glassay::reference::aniso
