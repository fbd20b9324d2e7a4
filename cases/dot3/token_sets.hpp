#pragma once
// The rows of the groups dot3.arb and dot3.ext (arb.cpp, ext.cpp), desktop extension spellings,
// and gles1.dot3.core (core.cpp), the core tokens of OpenGL ES 1.1: DOT3_RGB or DOT3_RGBA under
// one token set with one RGB_SCALE, every ALPHA_SCALE in bands of one image.
#include <string>
#include <vector>

#include "harness/gl/client_api.hpp"

#include "harness/case.hpp"
#include "reference/dot3/combiner.hpp"

namespace glassay::cases::dot3 {

struct TokenSetCase {
    reference::dot3::TokenSet tokens;
    reference::dot3::Function function;  // Dot3Rgb or Dot3Rgba
    int rgbScale;                        // 1, 2 or 4
    // The core DOT3 of OpenGL ES 1.1 (es_full_spec_1.1 3.7.12): the ARB semantics (the results
    // scaled), registered on ES only as the group "core"; ARB and EXT rows are desktop only.
    bool es = false;

    // "dot3.arb.dot3_rgba_scale2", "dot3.core.dot3_rgb_scale4" (as gles1.dot3.core...)
    std::string id() const;
    std::string description() const;
    Requirements requirements() const;
    Requirements requirements(ClientApi) const { return requirements(); }
    std::vector<ClientApi> apis() const { return {es ? ClientApi::Gles1 : ClientApi::Gl}; }
};

Verdict tokenSetCase(CaseContext& ctx, const TokenSetCase& c);

}  // namespace glassay::cases::dot3
