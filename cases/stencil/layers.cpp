// stencil.layers.*: enough identical copies of the volumes that the counts pass 255, where the
// saturating ops (glspec21 4.1.5) and the wrapping ones (EXT_stencil_wrap) part ways.
#include <fmt/format.h>

#include "cases/stencil/citations.hpp"
#include "cases/stencil/requirements.hpp"
#include "cases/stencil/shadow_case.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::stencil {

namespace {

using reference::stencil::Technique;

// z-pass counting over `layers` copies: the first ops on front faces, the second on back faces.
struct LayersCase {
    const char* counts;  // what the counts do past the range: "saturate", "wrap"
    int layers;
    StencilOps frontOps, backOps;
    const char* opNames;  // of the two passes, as the description names them
    const char* effect;   // on the counts, as the description states it
    Technique technique;
    const char* source;
    Requirements (*needs)();
    EsNeeds esNeeds;  // on OpenGL ES 1.1
    // On OpenGL ES 3 and the core profile (through the GLSL program): both ops are core there.
    ShaderNeeds shaderNeeds = shaderCore;

    std::string id() const { return fmt::format("stencil.layers.{}_{}", counts, layers); }
    std::string description() const {
        return fmt::format("{} copies of the volumes, {}: counts {} {}", layers, opNames, counts,
                           effect);
    }
    Requirements requirements() const { return needs(); }
    std::vector<ClientApi> apis() const {
        return apisOf(esNeeds != nullptr, shaderNeeds != nullptr);
    }
    Requirements requirements(ClientApi api) const {
        return needsOn(api, needs, esNeeds, shaderNeeds);
    }
    // `source` is held for the message; on the other APIs its sections are theirs (citations.hpp).
    ShadowCase shadow(const std::string& source) const {
        return {.technique = technique,
                .source = source.c_str(),
                .passes = CulledPasses{frontOps, false, backOps},
                .layers = layers};
    }
};

constexpr LayersCase kLayersCases[] = {
    {"saturate", 300, kIncrOnDepthPass, kDecrOnDepthPass, "INCR then DECR", "at 255 and 0",
     Technique::ZPassSaturating, "glspec21 4.1.5 (INCR clamps at 2^s - 1, DECR at 0)", none, none},
    {"wrap", 300, kIncrWrapOnDepthPass, kDecrWrapOnDepthPass, "INCR_WRAP then DECR_WRAP",
     "modulo 256", Technique::ZPassWrapping, "EXT_stencil_wrap (modulo 2^s)", wrapOps, esWrapOps},
};

}  // namespace

void addLayers(Registry& r) {
    addRows(r, kLayersCases, [](CaseContext& ctx, const LayersCase& c) {
        const std::string source = citedOn(ctx.api(), c.source);
        return runShadowCase(ctx, c.shadow(source));
    });
}

}  // namespace glassay::cases::stencil
