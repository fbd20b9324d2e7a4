#pragma once
// Minimum values the specs demand of implementation-dependent limits, with where they say so.
#include <string_view>

namespace glassay::reference {

struct SpecMinimum {
    std::string_view name;
    double minimum;
    std::string_view source;
};

inline constexpr SpecMinimum kMaxCubeMapTextureSize{
    "MAX_CUBE_MAP_TEXTURE_SIZE", 16,
    "glspec21 table 6.33; ARB_texture_cube_map, New Implementation Dependent State"};
inline constexpr SpecMinimum kMaxTextureUnits{"MAX_TEXTURE_UNITS", 2, "glspec21 table 6.36"};
inline constexpr SpecMinimum kMaxAnisotropyExt{
    "MAX_TEXTURE_MAX_ANISOTROPY_EXT", 2.0,
    "EXT_texture_filter_anisotropic, New Implementation Dependent State"};
inline constexpr SpecMinimum kMaxAnisotropyArb{
    "MAX_TEXTURE_MAX_ANISOTROPY", 16.0,
    "ARB_texture_filter_anisotropic, New Implementation Dependent State (GL 4.6 table 23.64)"};
// The harness FBO is DEPTH24_STENCIL8: exactly these plane counts (glspec21 table 6.37 names the
// queries; the internal format fixes the sizes).
inline constexpr int kHarnessStencilBits = 8;
inline constexpr int kHarnessDepthBits = 24;

// Initial TEXTURE_MAX_ANISOTROPY of a texture object (EXT_texture_filter_anisotropic, New State).
inline constexpr float kInitialMaxAnisotropy = 1.0f;

// Scales the texture environment accepts (ARB_texture_env_combine, Errors).
inline constexpr float kCombineScales[] = {1.0f, 2.0f, 4.0f};

}  // namespace glassay::reference
