// results.json model: round trip, summary, strict parsing with one-line errors, NaN metrics.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "reports/results.hpp"
#include "sample_results.hpp"

namespace glassay::reports {
namespace {

using nlohmann::json;
using testing::makeSampleResults;

std::string parseError(const json& j) {
    try {
        resultsFromJson(j);
    } catch (const ResultsError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ResultsJson, StatusNamesRoundTrip) {
    for (const Status s : kAllStatuses) EXPECT_EQ(statusFromString(toString(s)), s);
    EXPECT_EQ(toString(Status::Timeout), "timeout");
    EXPECT_FALSE(statusFromString("PASS").has_value());
    EXPECT_FALSE(statusFromString("").has_value());
}

TEST(ResultsJson, FailureStatusesAreFailCrashTimeoutAndUnexpectedPass) {
    EXPECT_TRUE(isFailure(Status::Fail));
    EXPECT_TRUE(isFailure(Status::Crash));
    EXPECT_TRUE(isFailure(Status::Timeout));
    EXPECT_TRUE(isFailure(Status::UnexpectedPass));  // keeps the baseline true
    EXPECT_FALSE(isFailure(Status::Pass));
    EXPECT_FALSE(isFailure(Status::Warn));
    EXPECT_FALSE(isFailure(Status::Skip));
    EXPECT_FALSE(isFailure(Status::ExpectedFail));
    EXPECT_FALSE(isFailure(Status::KnownFlake));
    EXPECT_FALSE(isFailure(Status::Flake));
}

TEST(ResultsJson, GateStatusNames) {
    EXPECT_EQ(toString(Status::ExpectedFail), "expected_fail");
    EXPECT_EQ(toString(Status::UnexpectedPass), "unexpected_pass");
    EXPECT_EQ(toString(Status::KnownFlake), "known_flake");
    EXPECT_EQ(toString(Status::Flake), "flake");
}

TEST(ResultsJson, GateFieldsRoundTrip) {
    const RunResults r = testing::makeGateResults();
    const RunResults back = resultsFromJson(nlohmann::json::parse(toJson(r).dump()));
    ASSERT_EQ(back.cases.size(), r.cases.size());
    for (std::size_t i = 0; i < r.cases.size(); ++i) {
        EXPECT_EQ(back.cases[i].status, r.cases[i].status);
        EXPECT_EQ(back.cases[i].baseline, r.cases[i].baseline);
        EXPECT_EQ(back.cases[i].gate, r.cases[i].gate);
        ASSERT_EQ(back.cases[i].attempts.size(), r.cases[i].attempts.size());
        for (std::size_t a = 0; a < r.cases[i].attempts.size(); ++a) {
            EXPECT_EQ(back.cases[i].attempts[a].status, r.cases[i].attempts[a].status);
            EXPECT_EQ(back.cases[i].attempts[a].message, r.cases[i].attempts[a].message);
        }
    }
    EXPECT_EQ(back.environment.shards, r.environment.shards);
}

TEST(ResultsJson, FilesWithoutTheGateFieldsStillRead) {
    nlohmann::json j = toJson(testing::makeSampleResults());
    j["environment"].erase("shards");
    for (auto& c : j["cases"]) {
        c.erase("baseline");
        c.erase("attempts");
        c.erase("gate");
    }
    const RunResults back = resultsFromJson(j);
    EXPECT_TRUE(back.environment.shards.empty());
    EXPECT_TRUE(back.cases[0].attempts.empty());
    EXPECT_EQ(back.cases[0].gate, "");
}

TEST(ResultsJson, FilesWithoutImagesOrArtifactTimeStillRead) {
    nlohmann::json j = toJson(testing::makeSampleResults());
    j.erase("images");
    for (auto& c : j["cases"]) c["timing"].erase("artifacts_s");
    const RunResults back = resultsFromJson(j);
    EXPECT_EQ(back.images, "all");
    EXPECT_EQ(back.cases[0].timing.artifacts_s, 0.0);
}

TEST(ResultsJson, CaptionsRoundTripAndOlderFilesHaveNone) {
    RunResults r = testing::makeSampleResults();
    r.cases[0].captions = {{"expected", "middle of the allowed interval per pixel"}};
    nlohmann::json j = toJson(r);
    EXPECT_EQ(resultsFromJson(j).cases[0].captions, r.cases[0].captions);
    for (auto& c : j["cases"]) c.erase("captions");
    EXPECT_TRUE(resultsFromJson(j).cases[0].captions.empty());
    j["cases"][0]["captions"] = {{"expected", 3}};
    EXPECT_THROW(resultsFromJson(j), ResultsError);
}

TEST(ResultsJson, ImagesPolicyRoundTripsAndUnknownOnesAreRejected) {
    RunResults r = testing::makeSampleResults();
    r.images = "failing";
    EXPECT_EQ(resultsFromJson(toJson(r)).images, "failing");
    nlohmann::json j = toJson(r);
    j["images"] = "some";
    EXPECT_THROW(resultsFromJson(j), ResultsError);
}

TEST(ResultsJson, SummaryCountsEveryStatusIncludingZero) {
    RunResults r = makeSampleResults();
    r.cases.push_back(testing::makeCase("extra", "aniso", Status::Fail));
    const auto summary = r.summary();
    EXPECT_EQ(summary.size(), std::size(kAllStatuses));
    EXPECT_EQ(summary.at(Status::Fail), 2);
    EXPECT_EQ(summary.at(Status::Pass), 1);
    EXPECT_EQ(RunResults{}.summary().at(Status::Pass), 0);
    EXPECT_EQ(toJson(r)["summary"]["fail"], 2);
    EXPECT_EQ(toJson(r)["summary"]["timeout"], 1);
}

TEST(ResultsJson, DocumentHasTheSchemaLayout) {
    const json j = toJson(makeSampleResults());
    EXPECT_EQ(j["schema"], "glassay.results.v1");
    for (const char* key :
         {"backend", "gl_vendor", "gl_renderer", "gl_version", "glsl_version", "extensions",
          "limits", "host", "glassay_version", "started", "duration_s"})
        EXPECT_TRUE(j["environment"].contains(key)) << key;
    const json& c = j["cases"][0];
    for (const char* key : {"id", "feature", "description", "status", "message", "duration_s",
                            "timing", "metrics", "info", "artifacts"})
        EXPECT_TRUE(c.contains(key)) << key;
    for (const char* key :
         {"setup_s", "render_s", "readback_s", "reference_s", "analysis_s", "artifacts_s"})
        EXPECT_TRUE(c["timing"].contains(key)) << key;
    EXPECT_EQ(j["images"], "all");
    EXPECT_EQ(c["status"], "pass");
    EXPECT_EQ(c["artifacts"]["actual"], "cases/cubemap.faces/actual.png");
}

TEST(ResultsJson, RoundTripKeepsEveryField) {
    const RunResults original = makeSampleResults();
    const RunResults back = resultsFromJson(json::parse(toJson(original).dump()));
    const Environment& e = back.environment;
    EXPECT_EQ(e.backend, "osmesa");
    EXPECT_EQ(e.gl_vendor, original.environment.gl_vendor);
    EXPECT_EQ(e.gl_renderer, original.environment.gl_renderer);
    EXPECT_EQ(e.gl_version, original.environment.gl_version);
    EXPECT_EQ(e.glsl_version, original.environment.glsl_version);
    EXPECT_EQ(e.extensions, original.environment.extensions);
    EXPECT_EQ(e.limits, original.environment.limits);
    EXPECT_EQ(e.host, original.environment.host);
    EXPECT_EQ(e.glassay_version, original.environment.glassay_version);
    EXPECT_EQ(e.started, original.environment.started);
    EXPECT_DOUBLE_EQ(e.duration_s, 3.5);

    ASSERT_EQ(back.cases.size(), original.cases.size());
    for (std::size_t i = 0; i < back.cases.size(); ++i) {
        const CaseResult& a = original.cases[i];
        const CaseResult& b = back.cases[i];
        EXPECT_EQ(b.id, a.id);
        EXPECT_EQ(b.feature, a.feature);
        EXPECT_EQ(b.description, a.description);
        EXPECT_EQ(b.status, a.status);
        EXPECT_EQ(b.message, a.message);
        EXPECT_DOUBLE_EQ(b.duration_s, a.duration_s);
        EXPECT_DOUBLE_EQ(b.timing.setup_s, a.timing.setup_s);
        EXPECT_DOUBLE_EQ(b.timing.render_s, a.timing.render_s);
        EXPECT_DOUBLE_EQ(b.timing.readback_s, a.timing.readback_s);
        EXPECT_DOUBLE_EQ(b.timing.reference_s, a.timing.reference_s);
        EXPECT_DOUBLE_EQ(b.timing.analysis_s, a.timing.analysis_s);
        EXPECT_DOUBLE_EQ(b.timing.artifacts_s, a.timing.artifacts_s);
        EXPECT_EQ(b.metrics, a.metrics);
        EXPECT_EQ(b.info, a.info);
        EXPECT_EQ(b.artifacts, a.artifacts);
    }
}

TEST(ResultsJson, NonFiniteMetricsAreWrittenAsNullAndReadBackAsNaN) {
    RunResults r = makeSampleResults();
    r.cases[0].metrics = {{"nan", std::numeric_limits<double>::quiet_NaN()},
                          {"inf", std::numeric_limits<double>::infinity()},
                          {"finite", 1.5}};
    r.cases[0].duration_s = std::numeric_limits<double>::infinity();
    const std::string text = toJson(r).dump();
    EXPECT_EQ(text.find("NaN"), std::string::npos);
    EXPECT_EQ(text.find("Infinity"), std::string::npos);
    const json j = json::parse(text);  // must be valid JSON
    EXPECT_TRUE(j["cases"][0]["metrics"]["nan"].is_null());
    EXPECT_TRUE(j["cases"][0]["metrics"]["inf"].is_null());

    const RunResults back = resultsFromJson(j);
    EXPECT_TRUE(std::isnan(back.cases[0].metrics.at("nan")));
    EXPECT_TRUE(std::isnan(back.cases[0].metrics.at("inf")));
    EXPECT_DOUBLE_EQ(back.cases[0].metrics.at("finite"), 1.5);
    EXPECT_TRUE(std::isnan(back.cases[0].duration_s));
}

TEST(ResultsJson, InvalidUtf8FromTheDriverStillSerialises) {
    RunResults r = makeSampleResults();
    r.environment.gl_renderer = "bad \xff\xfe utf8 \xc3";
    r.cases[0].message = "truncated \xe2\x82";
    const std::string text = toJson(r).dump();  // throws on invalid UTF-8 if not sanitised
    const RunResults back = resultsFromJson(json::parse(text));
    EXPECT_EQ(back.environment.gl_renderer, "bad \xEF\xBF\xBD\xEF\xBF\xBD utf8 \xEF\xBF\xBD");
}

TEST(ResultsJson, UnknownStatusNamesTheCaseAndTheValue) {
    json j = toJson(makeSampleResults());
    j["cases"][3]["status"] = "bogus";
    EXPECT_EQ(parseError(j), "cases[3].status: unknown status 'bogus'");
}

TEST(ResultsJson, MissingFieldIsNamed) {
    json j = toJson(makeSampleResults());
    j["cases"][1].erase("feature");
    EXPECT_EQ(parseError(j), "cases[1].feature: missing field");

    j = toJson(makeSampleResults());
    j["environment"].erase("gl_renderer");
    EXPECT_EQ(parseError(j), "environment.gl_renderer: missing field");

    j = toJson(makeSampleResults());
    j["cases"][0]["timing"].erase("render_s");
    EXPECT_EQ(parseError(j), "cases[0].timing.render_s: missing field");

    j = toJson(makeSampleResults());
    j.erase("cases");
    EXPECT_EQ(parseError(j), "cases: missing field");
}

TEST(ResultsJson, WrongTypeIsNamed) {
    json j = toJson(makeSampleResults());
    j["cases"][0]["duration_s"] = "fast";
    EXPECT_EQ(parseError(j), "cases[0].duration_s: expected a number, got string");

    j = toJson(makeSampleResults());
    j["cases"][0]["metrics"]["max_error"] = "big";
    EXPECT_EQ(parseError(j), "cases[0].metrics.max_error: expected a number, got string");

    j = toJson(makeSampleResults());
    j["environment"]["extensions"] = {"GL_ok", 5};
    EXPECT_EQ(parseError(j), "environment.extensions[1]: expected a string, got number");

    j = toJson(makeSampleResults());
    j["cases"] = json::object();
    EXPECT_EQ(parseError(j), "cases: expected an array, got object");

    j = toJson(makeSampleResults());
    j["cases"][2]["artifacts"]["actual"] = nullptr;
    EXPECT_EQ(parseError(j), "cases[2].artifacts.actual: expected a string, got null");

    EXPECT_EQ(parseError(json::array()), "top level: expected an object, got array");
}

TEST(ResultsJson, WrongSchemaIsRejected) {
    json j = toJson(makeSampleResults());
    j["schema"] = "glassay.results.v2";
    EXPECT_EQ(parseError(j), "schema: expected 'glassay.results.v1', got 'glassay.results.v2'");
    j.erase("schema");
    EXPECT_EQ(parseError(j), "schema: missing field");
}

TEST(ResultsJson, ErrorsStayOnOneLine) {
    json j = toJson(makeSampleResults());
    j["cases"][0]["status"] = "multi\nline\tstatus";
    const std::string message = parseError(j);
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message, "cases[0].status: unknown status 'multi?line?status'");
}

TEST(ResultsJson, SingleCaseAndEnvironmentParsers) {
    const RunResults r = makeSampleResults();
    EXPECT_EQ(caseFromJson(toJson(r.cases[1])).message, "ratio 2 != 16");
    EXPECT_EQ(environmentFromJson(toJson(r.environment)).host, "ci-runner");
    json c = toJson(r.cases[1]);
    c["status"] = 3;
    try {
        caseFromJson(c);
        FAIL() << "no error";
    } catch (const ResultsError& e) {
        EXPECT_STREQ(e.what(), "status: expected a string, got number");
    }
}

}  // namespace
}  // namespace glassay::reports
