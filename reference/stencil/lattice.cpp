#include "reference/stencil/lattice.hpp"

#include <stdexcept>

namespace glassay::reference::stencil {

core::Image8 Lattice::startImage() const {
    core::Image8 img(width, height, 1);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) img.at(x, y) = start(x, y);
    return img;
}

std::vector<float> Lattice::depthImage() const {
    std::vector<float> depth(static_cast<std::size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            depth[static_cast<std::size_t>(y) * width + x] = depthPasses(x, y) ? 1.0f : 0.0f;
    return depth;
}

LatticeExpectation expectLattice(const Lattice& l, std::span<const FaceState> perTile,
                                 ReplaceRef replace) {
    if (static_cast<int>(perTile.size()) > l.tileCount())
        throw std::invalid_argument("more tile states than the lattice has tiles");
    LatticeExpectation e{l.startImage(), core::Image8(l.width, l.height, 1, 0),
                         core::Image8(l.width, l.height, 1, 255)};
    for (std::size_t i = 0; i < perTile.size(); ++i) {
        const core::Rect r = l.tile(static_cast<int>(i));
        for (int y = r.y; y < r.y + r.height; ++y) {
            for (int x = r.x; x < r.x + r.width; ++x) {
                const FragmentOutcome o = stencilFragment(perTile[i], Lattice::start(x, y),
                                                          Lattice::depthPasses(x, y), replace);
                e.stencil.at(x, y) = o.value;
                e.written.at(x, y) = o.colorWritten;
                e.slot.at(x, y) = static_cast<std::uint8_t>(o.slot);
            }
        }
    }
    return e;
}

}  // namespace glassay::reference::stencil
