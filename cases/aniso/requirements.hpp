#pragma once
// What the aniso cases need from the GL.
#include <vector>

#include "harness/case.hpp"

namespace glassay::cases::aniso {

// Either extension, or GL 4.6 where the ARB one is core.
inline const std::vector<Requirement> kAnyAniso = {{{4, 6}, {}},
                                                   {{1, 0}, {"GL_ARB_texture_filter_anisotropic"}},
                                                   {{1, 0}, {"GL_EXT_texture_filter_anisotropic"}}};

// Anisotropy and sampler objects (GL 3.3 or ARB_sampler_objects).
inline const std::vector<Requirement> kAnisoWithSamplers = {
    {{4, 6}, {}},
    {{3, 3}, {"GL_ARB_texture_filter_anisotropic"}},
    {{3, 3}, {"GL_EXT_texture_filter_anisotropic"}},
    {{1, 0}, {"GL_ARB_sampler_objects", "GL_ARB_texture_filter_anisotropic"}},
    {{1, 0}, {"GL_ARB_sampler_objects", "GL_EXT_texture_filter_anisotropic"}}};

// Mipmapped 2D textures with BASE_LEVEL / MAX_LEVEL (GL 1.2) and REPLACE: the baselines.
inline const std::vector<Requirement> kGl12 = {{{1, 2}, {}}};

}  // namespace glassay::cases::aniso
