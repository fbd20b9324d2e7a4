// base64Encode against the test vectors of RFC 4648, section 10, high bytes and both paddings.
#include <gtest/gtest.h>

#include "reports/base64.hpp"

namespace glassay::reports {
namespace {

TEST(Base64, EncodesTheRfc4648TestVectors) {
    EXPECT_EQ(base64Encode(""), "");
    EXPECT_EQ(base64Encode("f"), "Zg==");
    EXPECT_EQ(base64Encode("fo"), "Zm8=");
    EXPECT_EQ(base64Encode("foo"), "Zm9v");
    EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
    EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
    EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
}

TEST(Base64, EncodesHighBytesAndTheLastCharacters) {
    EXPECT_EQ(base64Encode(std::string("\xff\xff\xff", 3)), "////");
    EXPECT_EQ(base64Encode(std::string("\xfb\xef\xbe", 3)), "++++");
    EXPECT_EQ(base64Encode(std::string("\x00\x00", 2)), "AAA=");
    EXPECT_EQ(base64Encode(std::string("\x89PNG", 4)), "iVBORw==");
}

}  // namespace
}  // namespace glassay::reports
