#include "harness/cli/info_text.hpp"

#include <fmt/format.h>

namespace glassay::cli {

namespace {

std::string oneContext(const nlohmann::json& d) {
    std::string s;
    auto line = [&](const char* label, const std::string& value) {
        s += fmt::format("{:<14}{}\n", label, value);
    };
    line("api", d.value("api", "gl"));
    if (!d.value("available", true)) {
        line("available", "no: " + d.value("reason", ""));
        return s;
    }
    line("backend", d.value("backend", "") + " (" + d.value("backend_detail", "") + ")");
    line("vendor", d.value("gl_vendor", ""));
    line("renderer", d.value("gl_renderer", ""));
    line("version", d.value("gl_version", ""));
    const std::string api = d.value("api", "gl");
    if (api != "gles1") line("glsl", d.value("glsl_version", ""));
    if (api == "gl" || api == "glcore")
        line("profile", d.value("compatibility_profile", false) ? "compatibility" : "core");
    s += "limits\n";
    const auto limits = d.value("limits", nlohmann::json::object());
    for (const auto& [name, value] : limits.items()) {
        if (!value.is_object()) {
            s += fmt::format("  {:<30}{}\n", name, value.dump());
            continue;
        }
        // SHADER_PRECISION_FORMAT: one line per stage and type, [range min, range max, bits].
        s += "  " + name + "\n";
        for (const auto& [key, v] : value.items())
            s += fmt::format("    {:<28}{}\n", key, v.dump());
    }
    const auto ext = d.value("extensions", nlohmann::json::array());
    s += fmt::format("extensions ({})\n", ext.size());
    for (const auto& e : ext) s += "  " + e.get<std::string>() + "\n";
    return s;
}

}  // namespace

std::string infoText(const nlohmann::json& d) {
    const auto apis = d.value("apis", nlohmann::json::array());
    if (apis.empty()) return oneContext(d);
    std::string s;
    for (const auto& api : apis) s += (s.empty() ? "" : "\n") + oneContext(api);
    return s;
}

}  // namespace glassay::cli
