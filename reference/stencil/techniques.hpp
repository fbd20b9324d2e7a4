#pragma once
// What each shadow-volume technique must leave in an 8-bit stencil buffer cleared to 0, as a
// function of the crossings the reference counted (glspec21 4.1.5 stencil ops; EXT_stencil_wrap).
// Every volume triangle is drawn `layers` times over (identical copies), so counts can pass 255.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/image.hpp"
#include "reference/stencil/crossings.hpp"

namespace glassay::reference::stencil {

enum class Technique {
    // INVERT on depth pass, for every face (back faces then front faces, or both in one pass):
    // the parity of the crossings in front of the scene.
    InvertDepthPass,
    // z-pass in two passes: INCR on depth pass for front faces, then DECR for back faces; each
    // pass is monotone, so saturation gives max(0, min(255, F) - B) whatever the order.
    ZPassSaturating,
    // z-pass with INCR_WRAP on front and DECR_WRAP on back faces, any order: (F - B) mod 256.
    ZPassWrapping,
    // z-fail (Carmack's reverse) in two passes: INCR on depth fail for back faces, then DECR for
    // front faces: max(0, min(255, B) - F) counted behind the scene.
    ZFailSaturating,
    // z-fail with INCR_WRAP on back and DECR_WRAP on front faces, any order: (B - F) mod 256.
    ZFailWrapping,
};

// One line naming the rule, for messages.
std::string ruleText(Technique t);

struct ExpectedStencil {
    core::Image8 stencil;   // one channel
    core::Image8 excluded;  // one channel: PixelFlag bits, 0 where the value is exact
    std::size_t edgePixels = 0, depthPixels = 0;
};

ExpectedStencil expectedStencil(const Crossings& c, Technique t, int layers = 1,
                                std::uint8_t writeMask = 0xFF);
// The same from the geometry: the crossings of `volumes` over the depth `scene` leaves,
// counted a band of rows at a time (crossingsByBand) instead of for the whole image at once.
ExpectedStencil expectedStencil(const ClipTriangles& scene, const RasterSettings& sceneSettings,
                                const ClipTriangles& volumes, const RasterSettings& volumeSettings,
                                Technique t, int layers = 1, std::uint8_t writeMask = 0xFF);

// Whether the scene point lies inside a shadow volume, from closed (capped) volumes: the
// crossings behind it, back minus front, are nonzero (valid wherever the eye is).
bool inShadow(const Crossings& capped, std::size_t pixel);

}  // namespace glassay::reference::stencil
