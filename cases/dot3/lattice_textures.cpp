#include "cases/dot3/lattice_textures.hpp"
#include "core/hash.hpp"

#include <algorithm>
#include <cmath>

#include "cases/dot3/combine_gl.hpp"

namespace glassay::cases::dot3 {

core::Image8 vectorLattice(int salt, bool alongRows) {
    core::Image8 img(kLatticeSize, kLatticeSize, 4);
    for (int j = 0; j < kLatticeSize; ++j)
        for (int i = 0; i < kLatticeSize; ++i) {
            const double amp = ((alongRows ? j : i) + 1.0) / kLatticeSize;
            for (int c = 0; c < 4; ++c) {
                const std::uint32_t hsh = core::lowbias32(static_cast<std::uint32_t>(
                    ((salt * kLatticeSize + j) * kLatticeSize + i) * 4 + c));
                const double u = (hsh & 0xFFFF) / 65535.0 - 0.5;
                img.at(i, j, c) = c == 3 ? static_cast<std::uint8_t>(hsh >> 24)
                                         : static_cast<std::uint8_t>(std::clamp(
                                               std::lround(127.5 + u * 255.0 * amp), 0L, 255L));
            }
        }
    return img;
}

core::Image8 byteLattice(int salt) {
    core::Image8 img(kLatticeSize, kLatticeSize, 4);
    for (int j = 0; j < kLatticeSize; ++j)
        for (int i = 0; i < kLatticeSize; ++i)
            for (int c = 0; c < 4; ++c) {
                const std::uint32_t hsh = core::lowbias32(static_cast<std::uint32_t>(
                    ((salt * kLatticeSize + j) * kLatticeSize + i) * 4 + c + 0x9e3779b9U));
                std::uint8_t v = static_cast<std::uint8_t>(hsh >> 24);
                if (j == 0) v = ((i >> c) & 1) ? 255 : 0;
                img.at(i, j, c) = v;
            }
    return img;
}

}  // namespace glassay::cases::dot3
