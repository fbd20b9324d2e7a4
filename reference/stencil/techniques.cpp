#include "reference/stencil/techniques.hpp"

#include <algorithm>

namespace glassay::reference::stencil {

std::string ruleText(Technique t) {
    switch (t) {
        case Technique::InvertDepthPass:
            return "INVERT on depth pass leaves 255 where an odd number of volume faces lie in "
                   "front of the scene, 0 elsewhere (glspec21 4.1.5)";
        case Technique::ZPassSaturating:
            return "z-pass INCR (front faces) then DECR (back faces) on depth pass leaves "
                   "max(0, min(255, front) - back) of the faces in front of the scene (glspec21 "
                   "4.1.5: INCR and DECR clamp to [0, 2^s - 1])";
        case Technique::ZPassWrapping:
            return "z-pass INCR_WRAP (front) and DECR_WRAP (back) on depth pass leaves (front - "
                   "back) mod 256 of the faces in front of the scene (EXT_stencil_wrap)";
        case Technique::ZFailSaturating:
            return "z-fail INCR (back faces) then DECR (front faces) on depth fail leaves "
                   "max(0, min(255, back) - front) of the faces behind the scene (glspec21 4.1.5)";
        case Technique::ZFailWrapping:
            return "z-fail INCR_WRAP (back) and DECR_WRAP (front) on depth fail leaves (back - "
                   "front) mod 256 of the faces behind the scene (EXT_stencil_wrap)";
    }
    return {};
}

namespace {

int valueFor(Technique t, long fp, long bp, long ff, long bf, int layers) {
    fp *= layers;
    bp *= layers;
    ff *= layers;
    bf *= layers;
    switch (t) {
        case Technique::InvertDepthPass:
            return (fp + bp) % 2 ? 255 : 0;
        case Technique::ZPassSaturating:
            return static_cast<int>(std::max(0L, std::min(255L, fp) - bp));
        case Technique::ZPassWrapping:
            return static_cast<int>(((fp - bp) % 256 + 256) % 256);
        case Technique::ZFailSaturating:
            return static_cast<int>(std::max(0L, std::min(255L, bf) - ff));
        case Technique::ZFailWrapping:
            return static_cast<int>(((bf - ff) % 256 + 256) % 256);
    }
    return 0;
}

// The pixels of c into e from pixel `offset` on (c holds whole rows of e).
void expectRows(const Crossings& c, Technique t, int layers, std::uint8_t writeMask,
                ExpectedStencil& e, std::size_t offset) {
    for (std::size_t p = 0; p < c.pixelCount(); ++p) {
        const std::uint8_t flags = c.flags[p];
        e.excluded.data[offset + p] = flags;
        if (flags & kEdge)
            ++e.edgePixels;
        else if (flags & kDepthAmbiguous)
            ++e.depthPixels;
        if (flags) continue;
        // Only INVERT is affected by the write mask here: the others are checked unmasked.
        const int v =
            valueFor(t, c.frontPass[p], c.backPass[p], c.frontFail[p], c.backFail[p], layers);
        e.stencil.data[offset + p] =
            static_cast<std::uint8_t>(t == Technique::InvertDepthPass ? v & writeMask : v);
    }
}

}  // namespace

ExpectedStencil expectedStencil(const Crossings& c, Technique t, int layers,
                                std::uint8_t writeMask) {
    ExpectedStencil e{core::Image8(c.width, c.height, 1),
                      core::Image8(c.width, c.height, 1), 0, 0};
    expectRows(c, t, layers, writeMask, e, 0);
    return e;
}

ExpectedStencil expectedStencil(const ClipTriangles& scene, const RasterSettings& sceneSettings,
                                const ClipTriangles& volumes, const RasterSettings& volumeSettings,
                                Technique t, int layers, std::uint8_t writeMask) {
    const int w = sceneSettings.width, h = sceneSettings.height;
    ExpectedStencil e{core::Image8(w, h, 1), core::Image8(w, h, 1), 0, 0};
    crossingsByBand(scene, sceneSettings, volumes, volumeSettings, [&](const Crossings& c, int y0) {
        expectRows(c, t, layers, writeMask, e, static_cast<std::size_t>(y0) * w);
    });
    return e;
}

bool inShadow(const Crossings& capped, std::size_t p) {
    return capped.backFail[p] != capped.frontFail[p];
}

}  // namespace glassay::reference::stencil
