#pragma once
// Strict reading of results.json: every field must be present with its type, and an error names
// the exact place, e.g. "cases[3].timing.render_s: expected a number, got string". Internal to
// glassay_reports. `path` is where a value sits in the document; empty at the top level.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace glassay::reports {
enum class Status;
}

namespace glassay::reports::strict {

std::string join(const std::string& path, std::string_view key);            // "path.key"
std::string index(const std::string& path, std::size_t i);                  // "path[i]"
[[noreturn]] void fail(const std::string& path, std::string_view problem);  // throws ResultsError

void expectObject(const nlohmann::json& j, const std::string& path);
const nlohmann::json& member(const nlohmann::json& object, std::string_view key,
                             const std::string& path);

std::string readString(const nlohmann::json& j, const std::string& path);
// A number, or NaN for null: a value that was not finite when written.
double readNumber(const nlohmann::json& j, const std::string& path);
// What readNumber reads back: the value, or null where it is not finite (JSON has no NaN or
// infinity).
nlohmann::json finiteOrNull(double v);

std::string stringField(const nlohmann::json& object, std::string_view key,
                        const std::string& path);
double numberField(const nlohmann::json& object, std::string_view key, const std::string& path);
const nlohmann::json& objectField(const nlohmann::json& object, std::string_view key,
                                  const std::string& path);
const nlohmann::json& arrayField(const nlohmann::json& object, std::string_view key,
                                 const std::string& path);
std::map<std::string, std::string> stringMapField(const nlohmann::json& object,
                                                  std::string_view key, const std::string& path);
// The field "status" of `object`: a status by its results.json name ("pass", "expected_fail").
Status statusField(const nlohmann::json& object, const std::string& path);
std::vector<std::string> stringArrayField(const nlohmann::json& object, std::string_view key,
                                          const std::string& path);

}  // namespace glassay::reports::strict
