#pragma once
// Per-pixel expectations of a texture-environment chain: for every pixel, the bytes a conforming
// implementation may produce and the exact value (see precision.hpp for the bound's derivation).
#include <functional>
#include <vector>

#include "core/byte_bounds.hpp"
#include "reference/dot3/combiner.hpp"

namespace glassay::reference::dot3 {

// What reaches the environments at one pixel: the stages in effect there (null: nothing is drawn
// and the pixel keeps the clear color 0) and the fragment's inputs.
struct PixelSetup {
    const std::vector<Stage>* stages = nullptr;
    Fragment fragment;
    // The center lies on an edge no other polygon shares: the GL may or may not produce the
    // fragment (3.5.1 settles only shared edges), so the clear color 0 is allowed too.
    bool mayKeepClear = false;
};
using PixelSetupFn = std::function<PixelSetup(int x, int y)>;

core::ByteBounds expectChain(int width, int height, const PixelSetupFn& setup,
                                       const Freedom& freedom);

}  // namespace glassay::reference::dot3
