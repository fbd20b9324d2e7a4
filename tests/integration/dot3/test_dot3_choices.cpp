// DOT3_RGB_EXT leaves open whether ALPHA_SCALE applies to COMBINE_ALPHA's result; either reading
// passes, and the one the driver took must reach the report's table of implementation choices
// (index.html's <section id="choices">), which lists the info keys starting "choice.".
#include <gtest/gtest.h>

#include <string>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

// The part of index.html between <section id="choices"> and its </section>; "" when absent.
std::string choicesSection(const std::string& html) {
    const auto start = html.find("<section class=\"panel\" id=\"choices\">");
    if (start == std::string::npos) return "";
    return html.substr(start, html.find("</section>", start) - start);
}

TEST(Dot3Choices, TheAlphaScalingReadingIsInTheRunsTableOfChoices) {
    const auto dir = freshDir("dot3-choices");
    const Finished f =
        runGlassay({"run", "--out", dir.string(), "--jobs", "2", "--filter",
                    "dot3.ext.dot3_rgb_scale2", "--filter", "aniso.state.texture_round_trip"});
    ASSERT_TRUE(f.exitCode == 0 || f.exitCode == 1) << f.out << f.err;
    const auto c = findCase(readJson(dir / "results.json"), "dot3.ext.dot3_rgb_scale2");
    ASSERT_FALSE(c.is_null());
    ASSERT_TRUE(c["info"].contains("choice.dot3_rgb_ext_alpha_scale")) << c["info"].dump();
    const std::string reading = c["info"]["choice.dot3_rgb_ext_alpha_scale"];
    EXPECT_NE(reading.find("ALPHA_SCALE"), std::string::npos) << reading;

    const std::string choices = choicesSection(readText(dir / "index.html"));
    ASSERT_FALSE(choices.empty()) << "index.html has no table of implementation choices";
    for (const char* needle : {"dot3.ext.dot3_rgb_scale2", "dot3_rgb_ext_alpha_scale",
                               "aniso.state.texture_round_trip", "max_anisotropy_above_maximum"})
        EXPECT_NE(choices.find(needle), std::string::npos) << needle << "\n" << choices;
    // The reading itself, escaped the way the page escapes text ("'" is &#39;).
    EXPECT_NE(choices.find("multiplied by ALPHA_SCALE"), std::string::npos) << choices;
}

}  // namespace
}  // namespace glassay::testing
