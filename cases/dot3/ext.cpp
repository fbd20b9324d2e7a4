// The group dot3.ext: DOT3_RGB_EXT and DOT3_RGBA_EXT (EXT_texture_env_dot3), whose results
// RGB_SCALE and ALPHA_SCALE do not multiply. The case body is token_sets.cpp's.
#include "cases/dot3/token_sets.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

namespace {

using reference::dot3::Function;
using reference::dot3::TokenSet;

constexpr TokenSetCase kExtCases[] = {
    {TokenSet::Ext, Function::Dot3Rgb, 1},  {TokenSet::Ext, Function::Dot3Rgb, 2},
    {TokenSet::Ext, Function::Dot3Rgb, 4},  {TokenSet::Ext, Function::Dot3Rgba, 1},
    {TokenSet::Ext, Function::Dot3Rgba, 2}, {TokenSet::Ext, Function::Dot3Rgba, 4},
};

}  // namespace

void addExt(Registry& r) {
    addRows(r, kExtCases, tokenSetCase);
}

}  // namespace glassay::cases::dot3
