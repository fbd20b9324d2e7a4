#pragma once
// The citations a stencil message carries, on the API the case ran on. The rule texts of
// reference/stencil cite desktop sections; the ones they use have the same number in OpenGL ES
// 1.1 (2.5 errors, 4.1.5 the stencil test), a known ES number (the state tables) or an ES
// counterpart of the same text (EXT_stencil_wrap's ops are OES_stencil_wrap's).
#include <string>
#include <string_view>

#include "harness/gl/client_api.hpp"

namespace glassay::cases::stencil {

inline std::string citedOn(ClientApi api, std::string text) {
    if (api == ClientApi::Gl) return text;
    auto rename = [&text](std::string_view from, std::string_view to) {
        for (std::size_t at = text.find(from); at != std::string::npos;
             at = text.find(from, at + to.size()))
            text.replace(at, from.size(), to);
    };
    // The same rule under the same number (errors, stencil test), or in ES 1.1's state tables:
    // 6.16 (pixel operations) and 6.17 (framebuffer control) hold glspec21's 6.20 and 6.21.
    rename("glspec21 2.5", "es_full_spec_1.1 2.5");
    rename("glspec21 4.1.5", "es_full_spec_1.1 4.1.5");
    rename("glspec21 table 6.20", "es_full_spec_1.1 table 6.16");
    rename("glspec21 table 6.21", "es_full_spec_1.1 table 6.17");
    rename("EXT_stencil_wrap", "OES_stencil_wrap");
    return text;
}

}  // namespace glassay::cases::stencil
