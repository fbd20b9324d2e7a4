#include "reports/strict_json.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "reports/escape.hpp"
#include "reports/results.hpp"

namespace glassay::reports::strict {

using nlohmann::json;

std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

std::string index(const std::string& path, std::size_t i) {
    return fmt::format("{}[{}]", path, i);
}

void fail(const std::string& path, std::string_view problem) {
    throw ResultsError(fmt::format("{}: {}", path.empty() ? "top level" : path, problem));
}

void expectObject(const json& j, const std::string& path) {
    if (!j.is_object()) fail(path, fmt::format("expected an object, got {}", j.type_name()));
}

const json& member(const json& object, std::string_view key, const std::string& path) {
    const auto it = object.find(key);
    if (it == object.end()) fail(join(path, key), "missing field");
    return *it;
}

std::string readString(const json& j, const std::string& path) {
    if (!j.is_string()) fail(path, fmt::format("expected a string, got {}", j.type_name()));
    return j.get<std::string>();
}

double readNumber(const json& j, const std::string& path) {
    if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!j.is_number()) fail(path, fmt::format("expected a number, got {}", j.type_name()));
    return j.get<double>();
}

json finiteOrNull(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

Status statusField(const json& object, const std::string& path) {
    const std::string status = stringField(object, "status", path);
    const std::optional<Status> parsed = statusFromString(status);
    if (!parsed)
        fail(join(path, "status"), fmt::format("unknown status '{}'", quoteForMessage(status)));
    return *parsed;
}

std::string stringField(const json& object, std::string_view key, const std::string& path) {
    return readString(member(object, key, path), join(path, key));
}

double numberField(const json& object, std::string_view key, const std::string& path) {
    return readNumber(member(object, key, path), join(path, key));
}

const json& objectField(const json& object, std::string_view key, const std::string& path) {
    const json& j = member(object, key, path);
    expectObject(j, join(path, key));
    return j;
}

const json& arrayField(const json& object, std::string_view key, const std::string& path) {
    const json& j = member(object, key, path);
    if (!j.is_array())
        fail(join(path, key), fmt::format("expected an array, got {}", j.type_name()));
    return j;
}

std::map<std::string, std::string> stringMapField(const json& object, std::string_view key,
                                                  const std::string& path) {
    const std::string mapPath = join(path, key);
    std::map<std::string, std::string> out;
    for (const auto& [name, value] : objectField(object, key, path).items())
        out[name] = readString(value, join(mapPath, quoteForMessage(name)));
    return out;
}

std::vector<std::string> stringArrayField(const json& object, std::string_view key,
                                          const std::string& path) {
    const json& array = arrayField(object, key, path);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < array.size(); ++i)
        out.push_back(readString(array[i], index(join(path, key), i)));
    return out;
}

}  // namespace glassay::reports::strict
