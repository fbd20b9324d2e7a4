// Why each aniso fault's cases fail: the words of the rule it breaks, which every failing
// case's message must hold (tests/integration/aniso/test_aniso_faults.cpp).
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "glassay_process.hpp"

namespace glassay::testing {

// What each fault's failing cases must say: the words of the rule it breaks, the same on every
// API (alternatives separated by '|'). Two faults on the same cases are told apart by the level
// the filter read (BASE_LEVEL - 1 against MAX_LEVEL + 1).
inline const std::map<std::string, std::string> kReasons = {
    {"aniso-max-reported-as-one", "is 1, below the minimum"},
    {"aniso-degree-truncated", "1.75) returned 1 where the spec demands 1.75"},
    {"aniso-sampler-ignores-degree",
     "SamplerParameter|with a sampler of TEXTURE_MAX_ANISOTROPY 16"},
    {"aniso-sampler-degree-not-applied",
     "with a sampler of TEXTURE_MAX_ANISOTROPY 16 bound over a texture whose own is 1"},
    {"aniso-below-one-accepted", "generated GL_NO_ERROR where the spec demands GL_INVALID_VALUE"},
    {"aniso-one-enables-anisotropic",
     "at 1.0 the GL must use the isotropic filter|= 1.0) returned 16|at TEXTURE_MAX_ANISOTROPY 1.0 "
     "gives values no level of detail"},
    {"aniso-base-level-minus-one", "by their colour: 0)|by their colour: 1)"},
    {"aniso-max-level-plus-one", "by their colour: 4)|by their colour: 5)"},
    {"aniso-mipmaps-without-mipmap-filter", "read a level outside level 0"},
    {"aniso-trilinear-as-nearest-level",
     "LINEAR_MIPMAP_LINEAR gives values no level of detail|LINEAR_MIPMAP_LINEAR at "
     "TEXTURE_MAX_ANISOTROPY 1.0 gives values no level of detail"},
    {"aniso-lod-one-level-coarse", "gives values no level of detail the spec allows"},
    {"aniso-samples-base-level-only",
     "returned 1, neither the value set nor the maximum|1.75) returned 1 where the spec demands "
     "1.75"},
    {"aniso-degree-clamped-to-two", "returned 2, neither the value set nor the maximum"},
};

inline ::testing::AssertionResult failsForItsReason(const std::string& fault,
                                                    const nlohmann::json& c) {
    if (c["status"] != "fail")
        return ::testing::AssertionFailure() << "status " << c["status"] << ": " << c["message"];
    const std::string msg = c["message"];
    const std::string& alternatives = kReasons.at(fault);
    if (containsAnyOf(msg, alternatives)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "no '" << alternatives << "' in: " << msg;
}

}  // namespace glassay::testing
