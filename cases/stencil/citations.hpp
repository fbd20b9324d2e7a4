#pragma once
// The citations a stencil message carries, on the API the case ran on. The rule texts of
// reference/stencil cite desktop sections; the ones they use have the same number in OpenGL ES
// 1.1 (2.5 errors, 4.1.5 the stencil test), a known ES number (the state tables) or an ES
// counterpart of the same text (EXT_stencil_wrap's ops are OES_stencil_wrap's).
#include <string>
#include <string_view>

#include "harness/gl/client_api.hpp"

namespace glassay::cases::stencil {

inline void renameAll(std::string& text, std::string_view from, std::string_view to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

// A shader row's sources are written with the rule's name in braces, "{stencil} (INVERT),
// {facing}", and read on OpenGL ES 3 as es_spec_3.2's section, on the core profile as
// glspec46.core's: the two number the same rules differently.
inline std::string citedForShaders(ClientApi api, std::string text) {
    const bool es = api == ClientApi::Gles3;
    struct Section {
        std::string_view key, es, core;
    };
    static constexpr Section kSections[] = {
        {"{stencil}", "es_spec_3.2 15.1.2", "glspec46.core 17.3.3"},
        {"{depth}", "es_spec_3.2 15.1.3", "glspec46.core 17.3.4"},
        {"{blend}", "es_spec_3.2 15.1.5", "glspec46.core 17.3.6"},
        {"{facing}", "es_spec_3.2 13.7.1", "glspec46.core 14.6.1"},
        {"{clip}", "es_spec_3.2 12.5", "glspec46.core 13.7"},
        {"{masks}", "es_spec_3.2 15.2.2", "glspec46.core 17.4.2"},
        {"{clear}", "es_spec_3.2 15.2.3", "glspec46.core 17.4.3"},
        {"{read}", "es_spec_3.2 16.1 and NV_read_stencil", "glspec46.core 18.2"},
        {"{invariance}", "es_spec_3.2 appendix A", "glspec46.core appendix A"},
        {"{clamp}", "EXT_depth_clamp", "glspec46.core 13.7 (DEPTH_CLAMP)"},
    };
    for (const Section& s : kSections) renameAll(text, s.key, es ? s.es : s.core);
    return text;
}

inline std::string citedOn(ClientApi api, std::string text) {
    if (api == ClientApi::Gl) return text;
    if (api == ClientApi::Gles3 || api == ClientApi::GlCore) {
        // The reference's rule texts cite the stencil test and the wrapping ops, core in both.
        renameAll(text, "glspec21 4.1.5", "{stencil}");
        renameAll(text, "glspec21 4.2.2", "{masks}");
        renameAll(text, "EXT_stencil_wrap", "{stencil} (INCR_WRAP, DECR_WRAP)");
        return citedForShaders(api, text);
    }
    auto rename = [&text](std::string_view from, std::string_view to) {
        renameAll(text, from, to);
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
