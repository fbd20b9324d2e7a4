#include "harness/cli/info_text.hpp"

#include <fmt/format.h>

namespace glassay::cli {

std::string infoText(const nlohmann::json& d) {
    std::string s;
    auto line = [&](const char* label, const std::string& value) {
        s += fmt::format("{:<14}{}\n", label, value);
    };
    line("backend", d.value("backend", "") + " (" + d.value("backend_detail", "") + ")");
    line("vendor", d.value("gl_vendor", ""));
    line("renderer", d.value("gl_renderer", ""));
    line("version", d.value("gl_version", ""));
    line("glsl", d.value("glsl_version", ""));
    line("profile", d.value("compatibility_profile", false) ? "compatibility" : "core");
    s += "limits\n";
    for (const auto& [name, value] : d["limits"].items())
        s += fmt::format("  {:<30}{}\n", name, value.dump());
    const auto& ext = d["extensions"];
    s += fmt::format("extensions ({})\n", ext.size());
    for (const auto& e : ext) s += "  " + e.get<std::string>() + "\n";
    return s;
}

}  // namespace glassay::cli
