#pragma once
// What the aniso cases need from the GL. Skip messages name the alternatives in this order.
#include <vector>

#include "harness/gl/client_api.hpp"
#include "harness/requirements.hpp"

namespace glassay::cases::aniso {

// The ARB extension, or GL 4.6 where it is core.
inline const Requirements kArbAniso =
    anyOf(glVersion(4, 6), extension("GL_ARB_texture_filter_anisotropic"));
inline const Requirements kExtAniso = extension("GL_EXT_texture_filter_anisotropic");

// Either extension, or GL 4.6.
inline const Requirements kAnyAniso = anyOf(kArbAniso, kExtAniso);

// Anisotropy on sampler objects: GL 4.6, or sampler objects (GL 3.3 or ARB_sampler_objects) with
// either extension.
inline const Requirements kAnisoWithSamplers =
    anyOf(glVersion(4, 6), allOf(anyOf(glVersion(3, 3), extension("GL_ARB_sampler_objects")),
                                 anyOf(extension("GL_ARB_texture_filter_anisotropic"), kExtAniso)));

// Mipmapped 2D textures with BASE_LEVEL / MAX_LEVEL (GL 1.2) and REPLACE: the baselines.
inline const Requirements kGl12 = glVersion(1, 2);

// OpenGL ES 1.1 has anisotropy only through EXT_texture_filter_anisotropic (OpenGL ES extension
// #41); mipmapped 2D textures and REPLACE are core there (es_full_spec_1.1 3.7.7, 3.7.12). It has
// no sampler objects and no TEXTURE_BASE_LEVEL / TEXTURE_MAX_LEVEL (table 3.13 lists MIN_FILTER,
// MAG_FILTER, WRAP_S, WRAP_T and GENERATE_MIPMAP only), so the cases that need those stay
// desktop-only.
inline const Requirements kEsAniso = extension("GL_EXT_texture_filter_anisotropic");
inline const Requirements kEsCore = {};

}  // namespace glassay::cases::aniso
