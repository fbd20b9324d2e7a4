// The group dot3.arb: DOT3_RGB and DOT3_RGBA under the ARB tokens (ARB_texture_env_dot3), whose
// results RGB_SCALE and ALPHA_SCALE multiply. The case body is token_sets.cpp's.
#include "cases/dot3/token_sets.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

namespace {

using reference::dot3::Function;
using reference::dot3::TokenSet;

constexpr TokenSetCase kArbCases[] = {
    {TokenSet::Arb, Function::Dot3Rgb, 1},  {TokenSet::Arb, Function::Dot3Rgb, 2},
    {TokenSet::Arb, Function::Dot3Rgb, 4},  {TokenSet::Arb, Function::Dot3Rgba, 1},
    {TokenSet::Arb, Function::Dot3Rgba, 2}, {TokenSet::Arb, Function::Dot3Rgba, 4},
};

}  // namespace

void addArb(Registry& r) {
    addRows(r, kArbCases, tokenSetCase);
}

}  // namespace glassay::cases::dot3
