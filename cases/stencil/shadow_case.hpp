#pragma once
// One shadow-volume case: for each light position, draw the scene, stencil the volumes the way
// the technique does, read the stencil back and compare it exactly with the reference's
// prediction wherever that prediction does not depend on rasterization details.
#include <functional>
#include <string>
#include <vector>

#include "harness/case.hpp"
#include "reference/stencil/crossings.hpp"
#include "reference/stencil/scenes.hpp"
#include "reference/stencil/techniques.hpp"

namespace glassay::cases::stencil {

struct ShadowCase {
    std::vector<reference::stencil::SceneSpec> scenes;  // one per light position
    reference::stencil::VolumeOptions volumes;
    reference::stencil::Technique technique;
    bool depthClamp = false;
    bool volumesClockwise = false;  // volumes drawn reversed under FrontFace(CW)
    // Submission order of the volume triangles: eye-facing first, back-facing first, or as built.
    enum class Order { AsBuilt, EyeFacingFirst, BackFacingFirst } order = Order::AsBuilt;
    int layers = 1;
    std::uint8_t writeMask = 0xFF;
    const char* source;  // spec sections the technique rests on
    // Issues the stencil passes for `volumes` (state set by beginVolumes); `layers` copies.
    std::function<void(const gl::Api&, const reference::stencil::ClipTriangles&, int layers)> draw;
};

Verdict runShadowCase(CaseContext& ctx, const ShadowCase& c);

}  // namespace glassay::cases::stencil
