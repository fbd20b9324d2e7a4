#pragma once
// One shadow-volume case: for each light position, draw the scene, stencil the volumes the way
// the technique does, read the stencil back and compare it exactly with the reference's
// prediction wherever that prediction does not depend on rasterization details.
#include <cstdint>

#include "cases/stencil/volume_passes.hpp"
#include "harness/case.hpp"
#include "reference/stencil/crossings.hpp"
#include "reference/stencil/techniques.hpp"

namespace glassay::cases::stencil {

// The scenes of reference/stencil/scenes.hpp, one per light position.
enum class Scenes { GroundSphereBox, EyeInside };

// Everything a shadow-volume case varies, as plain values so that a group's cases are a table.
struct ShadowCase {
    reference::stencil::Technique technique;
    const char* source;  // spec sections the technique rests on
    VolumePasses passes;
    Scenes scenes = Scenes::GroundSphereBox;
    bool farAtInfinity = false;  // the scenes' projection puts the far plane at infinity
    reference::stencil::VolumeOptions volumes = {};
    bool depthClamp = false;
    bool volumesClockwise = false;  // volumes drawn reversed under FrontFace(CW)
    // Submission order of the volume triangles: eye-facing first, back-facing first, or as built.
    enum class Order { AsBuilt, EyeFacingFirst, BackFacingFirst } order = Order::AsBuilt;
    int layers = 1;                 // copies of the volumes drawn in each pass
    std::uint8_t writeMask = 0xFF;  // StencilMask while the volumes are drawn
};

Verdict runShadowCase(CaseContext& ctx, const ShadowCase& c);

}  // namespace glassay::cases::stencil
