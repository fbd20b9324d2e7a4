#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace glassay::cli {
// `glassay info` for people: the context description as aligned lines.
std::string infoText(const nlohmann::json& description);
}  // namespace glassay::cli
