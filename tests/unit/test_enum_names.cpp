// Messages name GL tokens through gl::enumName: every known token by its name, others in hex.
#include <gtest/gtest.h>

#include "harness/gl/enum_names.hpp"

namespace glassay::gl {
namespace {

TEST(EnumNames, KnownTokensByName) {
    EXPECT_EQ(enumName(GL_INVALID_ENUM), "GL_INVALID_ENUM");
    EXPECT_EQ(enumName(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z), "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z");
    EXPECT_EQ(enumName(GL_ONE_MINUS_SRC_ALPHA), "GL_ONE_MINUS_SRC_ALPHA");
    EXPECT_EQ(enumName(GL_OPERAND2_ALPHA), "GL_OPERAND2_ALPHA");
    EXPECT_EQ(enumName(GL_DECR_WRAP), "GL_DECR_WRAP");
    EXPECT_EQ(enumName(GL_CLAMP_TO_BORDER), "GL_CLAMP_TO_BORDER");
    // The ARB and EXT DOT3 tokens differ in value; a message must say which one a driver saw.
    EXPECT_EQ(enumName(GL_DOT3_RGB), "GL_DOT3_RGB");
    EXPECT_EQ(enumName(GL_DOT3_RGB_EXT), "GL_DOT3_RGB_EXT");
}

TEST(EnumNames, UnknownTokensInHex) {
    EXPECT_EQ(enumName(0xBEEF), "0xBEEF");
    EXPECT_EQ(enumName(0x12), "0x0012");
}

}  // namespace
}  // namespace glassay::gl
