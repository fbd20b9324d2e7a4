#pragma once
// A small integer hash (lowbias32): texel and vertex values that look independent, made without a
// random-number engine's state, so every run and every driver gets the same inputs.
#include <cstdint>

namespace glassay::core {

constexpr std::uint32_t lowbias32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

}  // namespace glassay::core
