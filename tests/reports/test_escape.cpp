// Escaping helpers shared by the HTML and JUnit writers.
#include <gtest/gtest.h>

#include "reports/escape.hpp"

namespace glassay::reports {
namespace {

TEST(Escape, HtmlEscapesAllFiveSpecialCharacters) {
    EXPECT_EQ(escapeHtml(R"(<a href="x" title='y'>&</a>)"),
              "&lt;a href=&quot;x&quot; title=&#39;y&#39;&gt;&amp;&lt;/a&gt;");
    EXPECT_EQ(escapeHtml("plain text, unicode: \xc3\xa9\xe2\x82\xac"),
              "plain text, unicode: \xc3\xa9\xe2\x82\xac");
}

TEST(Escape, ControlCharactersAndBrokenUtf8BecomeReplacementCharacters) {
    const std::string replacement = "\xEF\xBF\xBD";
    EXPECT_EQ(escapeHtml(std::string("a\0b", 3)), "a" + replacement + "b");
    EXPECT_EQ(escapeXmlText("tab\tnl\ncr\r ok"), "tab\tnl\ncr\r ok");
    EXPECT_EQ(escapeXmlText("\x01\x1b[31m\x7f"), replacement + replacement + "[31m\x7f");
    EXPECT_EQ(escapeXmlText("\xff"), replacement);
    EXPECT_EQ(escapeXmlText("\xc0\xaf"), replacement + replacement);  // overlong '/'
    EXPECT_EQ(escapeXmlText("\xed\xa0\x80"), replacement + replacement + replacement);  // surrogate
    EXPECT_EQ(escapeXmlText("\xef\xbf\xbe"), replacement);  // U+FFFE is not an XML character
    EXPECT_EQ(toValidUtf8("ok \xf0\x9f\x98\x80"), "ok \xf0\x9f\x98\x80");
    EXPECT_EQ(toValidUtf8("cut \xf0\x9f"), "cut " + replacement + replacement);
}

TEST(Escape, XmlAttributeKeepsWhitespaceAsReferences) {
    EXPECT_EQ(escapeXmlAttribute("a\tb\nc\rd\"e'<>&"),
              "a&#9;b&#10;c&#13;d&quot;e&#39;&lt;&gt;&amp;");
}

TEST(Escape, UrlPathCannotBecomeASchemeOrANetworkPath) {
    EXPECT_EQ(encodeUrlPath("cases/cube map/actual.exr"), "cases/cube%20map/actual.exr");
    EXPECT_EQ(encodeUrlPath("javascript:alert(1)"), "javascript%3Aalert%281%29");
    EXPECT_EQ(encodeUrlPath("//evil.example/x"), "%2F%2Fevil.example/x");
    EXPECT_EQ(encodeUrlPath("a\"b<c"), "a%22b%3Cc");
}

TEST(Escape, QuoteForMessageIsOneShortLine) {
    EXPECT_EQ(quoteForMessage("a\nb\tc"), "a?b?c");
    EXPECT_EQ(quoteForMessage(std::string(100, 'x'), 10), std::string(10, 'x') + "...");
}

}  // namespace
}  // namespace glassay::reports
