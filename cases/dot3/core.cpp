// The group gles1.dot3.core: DOT3_RGB and DOT3_RGBA under OpenGL ES 1.1's core tokens, whose
// results RGB_SCALE and ALPHA_SCALE multiply (es_full_spec_1.1 3.7.12, table 3.17). ES has no
// ARB_texture_env_dot3 or EXT_texture_env_dot3 spelling: dot3.arb and dot3.ext stay desktop
// only, and this group runs the same bands on ES. The case body is token_sets.cpp's.
#include "cases/dot3/token_sets.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

namespace {

using reference::dot3::Function;
using reference::dot3::TokenSet;

constexpr TokenSetCase kCoreCases[] = {
    {TokenSet::Arb, Function::Dot3Rgb, 1, true},  {TokenSet::Arb, Function::Dot3Rgb, 2, true},
    {TokenSet::Arb, Function::Dot3Rgb, 4, true},  {TokenSet::Arb, Function::Dot3Rgba, 1, true},
    {TokenSet::Arb, Function::Dot3Rgba, 2, true}, {TokenSet::Arb, Function::Dot3Rgba, 4, true},
};

}  // namespace

void addCore(Registry& r) {
    addRows(r, kCoreCases, tokenSetCase);
}

}  // namespace glassay::cases::dot3
