#pragma once
namespace glassay {
// Set by CMake from project(VERSION).
inline constexpr const char* kVersion = GLASSAY_VERSION;
}  // namespace glassay
