// Plots and tables of a case: they survive results.json, are drawn as inline SVG with their
// values beside them, every string in them is escaped, and "choice.*" info makes the run's table
// of implementation choices.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "reports/escape.hpp"
#include "reports/writers.hpp"
#include "sample_results.hpp"

namespace glassay::reports {
namespace {

using testing::makeSampleResults;

Plot samplePlot() {
    return {
        "error vs tilt",
        "tilt (degrees)",
        "RMS error",
        {{"trilinear", {{0, 0.01}, {45, 0.02}, {80, 0.09}}},
         {"aniso 16", {{0, 0.01}, {45, 0.015}, {80, std::numeric_limits<double>::quiet_NaN()}}}}};
}

Table sampleTable() {
    return {"area split", {"part", "share"}, {{"front", "0.39"}, {"back", "0.40"}}};
}

TEST(Figures, PlotsAndTablesRoundTripThroughResultsJson) {
    RunResults r = makeSampleResults();
    r.cases[0].plots.push_back(samplePlot());
    r.cases[0].tables.push_back(sampleTable());
    const RunResults back = resultsFromJson(nlohmann::json::parse(toJson(r).dump()));
    ASSERT_EQ(back.cases[0].plots.size(), 1u);
    const Plot& p = back.cases[0].plots[0];
    EXPECT_EQ(p.title, "error vs tilt");
    EXPECT_EQ(p.x_label, "tilt (degrees)");
    ASSERT_EQ(p.series.size(), 2u);
    EXPECT_EQ(p.series[1].name, "aniso 16");
    ASSERT_EQ(p.series[1].points.size(), 3u);
    EXPECT_DOUBLE_EQ(p.series[1].points[1].second, 0.015);
    EXPECT_TRUE(std::isnan(p.series[1].points[2].second));  // written as null
    ASSERT_EQ(back.cases[0].tables.size(), 1u);
    EXPECT_EQ(back.cases[0].tables[0].rows[1][1], "0.40");
    EXPECT_FALSE(p.times);
    EXPECT_TRUE(back.cases[1].plots.empty());
}

TEST(Figures, APlotOfDurationsSaysSo) {
    RunResults r = makeSampleResults();
    Plot cost = samplePlot();
    cost.times = true;
    r.cases[0].plots.push_back(cost);
    const RunResults back = resultsFromJson(nlohmann::json::parse(toJson(r).dump()));
    EXPECT_TRUE(back.cases[0].plots[0].times);
}

TEST(Figures, ResultsWithoutFiguresStillRead) {
    nlohmann::json j = toJson(makeSampleResults());
    for (auto& c : j["cases"]) {
        c.erase("plots");
        c.erase("tables");
    }
    EXPECT_NO_THROW(resultsFromJson(j));
}

TEST(Figures, MalformedPointNamesItsPath) {
    RunResults r = makeSampleResults();
    r.cases[0].plots.push_back(samplePlot());
    nlohmann::json j = toJson(r);
    j["cases"][0]["plots"][0]["series"][0]["points"][1] = {1, 2, 3};
    try {
        resultsFromJson(j);
        FAIL() << "no error";
    } catch (const ResultsError& e) {
        EXPECT_NE(std::string(e.what()).find("plots[0].series[0].points[1]"), std::string::npos)
            << e.what();
    }
}

TEST(Figures, PlotIsInlineSvgWithLegendAndValues) {
    RunResults r = makeSampleResults();
    r.cases[0].plots.push_back(samplePlot());
    r.cases[0].tables.push_back(sampleTable());
    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_NE(html.find("<svg class=\"plot\""), std::string::npos);
    EXPECT_NE(html.find("<polyline"), std::string::npos);
    EXPECT_NE(html.find("aniso 16"), std::string::npos);
    EXPECT_NE(html.find("<caption>area split</caption>"), std::string::npos);
    EXPECT_NE(html.find("<td>0.09</td>"), std::string::npos);  // the values table
    EXPECT_EQ(html.find("nan,"), std::string::npos);  // a NaN point is left out of the line
}

TEST(Figures, StringsInFiguresAreEscaped) {
    const std::string evil = "<b class='evil'>\"&";
    RunResults r = makeSampleResults();
    r.cases[0].plots.push_back({evil, evil, evil, {{evil, {{0, 1}, {1, 2}}}}});
    r.cases[0].tables.push_back({evil, {evil}, {{evil}}});
    r.cases[0].info["choice." + evil] = evil;
    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_EQ(html.find(evil), std::string::npos);
    EXPECT_NE(html.find(escapeHtml(evil)), std::string::npos);
}

TEST(Figures, ChoicesAreGatheredIntoOneTable) {
    RunResults r = makeSampleResults();
    EXPECT_EQ(renderHtml(r, "/nonexistent").find("id=\"choices\""), std::string::npos);
    r.cases[0].info["choice.cube_tie_rule"] = "|x|=|y| selects x";
    r.cases[0].info["not_a_choice"] = "hidden from the table";
    const std::string html = renderHtml(r, "/nonexistent");
    const auto section = html.find("id=\"choices\"");
    ASSERT_NE(section, std::string::npos);
    const auto end = html.find("</section>", section);
    const std::string choices = html.substr(section, end - section);
    EXPECT_NE(choices.find("<td>cube_tie_rule</td><td>|x|=|y| selects x</td>"), std::string::npos);
    EXPECT_EQ(choices.find("not_a_choice"), std::string::npos);
}

TEST(Figures, FlatAndSinglePointPlotsStillHaveAxes) {
    RunResults r = makeSampleResults();
    r.cases[0].plots.push_back({"flat", "x", "y", {{"one", {{3, 5}}}}});
    const std::string html = renderHtml(r, "/nonexistent");
    EXPECT_EQ(html.find("nan"), std::string::npos);
    EXPECT_EQ(html.find("inf"), std::string::npos);
    EXPECT_NE(html.find("<circle"), std::string::npos);
}

}  // namespace
}  // namespace glassay::reports
