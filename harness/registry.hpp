#pragma once
// The list of cases, in the order they are reported. Built explicitly at start-up by
// cases::addAll(registry): no static registration, no globals.
#include <concepts>
#include <ranges>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/features.hpp"
#include "harness/case.hpp"

namespace glassay {

using core::kFeatures;  // core/features.hpp

class Registry {
  public:
    // Throws std::logic_error for a malformed or duplicate id: a glassay bug, caught by tests.
    void add(CaseInfo info, CaseBody body);

    const std::vector<Case>& all() const { return cases_; }
    const Case* find(std::string_view id) const;
    // Cases whose id matches any of the shell-style globs (every case when there are none) and
    // whose API is one of `apis` (any API when empty).
    std::vector<const Case*> select(std::span<const std::string> globs,
                                    std::span<const ClientApi> apis = {}) const;

  private:
    std::vector<Case> cases_;
};

// One case per row of a group's parameter table (the VK-GL-CTS way): a row knows its id, its
// description and what it needs from the GL, and `run(ctx, row)` is the case body.
//   struct ExplicitCase { Drawing drawing; int size; std::string id() const; ... };
//   constexpr ExplicitCase kExplicit[] = {{Drawing::Faces, 16}, {Drawing::Faces, 64}};
//   addRows(r, kExplicit, [](CaseContext& ctx, const ExplicitCase& row) { ... });
// (cases/cubemap/explicit.cpp)
template <typename Row>
concept CaseRow = requires(const Row& row) {
    { row.id() } -> std::convertible_to<std::string>;
    { row.description() } -> std::convertible_to<std::string>;
    { row.requirements() } -> std::convertible_to<Requirements>;
};

// A row that also runs on other APIs than desktop GL says which, and what it needs on each:
//   std::vector<ClientApi> apis() const;  Requirements requirements(ClientApi) const;
// It is registered once per API, as idPrefix(api) + id(); the body asks ctx.api() where the API
// changes what it calls.
template <typename Row>
concept MultiApiRow = CaseRow<Row> && requires(const Row& row, ClientApi a) {
    { row.apis() } -> std::ranges::range;
    { row.requirements(a) } -> std::convertible_to<Requirements>;
};

// The apis() of a row that runs on desktop GL and, where `onEs`, on OpenGL ES 1.1 too.
inline std::vector<ClientApi> apisOf(bool onEs) {
    if (onEs) return {ClientApi::Gl, ClientApi::Gles1};
    return {ClientApi::Gl};
}

// The shader-only APIs: OpenGL ES 3 and the desktop core profile. A row written in GLSL runs on
// both, with the version line and precision its API asks for (cases/common/glsl.hpp).
inline std::vector<ClientApi> shaderApis() {
    return {ClientApi::Gles3, ClientApi::GlCore};
}

template <typename Table, typename Run>
requires CaseRow<std::ranges::range_value_t<Table>>
void addRows(Registry& r, const Table& table, Run run) {
    using Row = std::ranges::range_value_t<Table>;
    for (const auto& row : table) {
        if constexpr (MultiApiRow<Row>) {
            for (ClientApi api : row.apis())
                r.add({idPrefix(api) + row.id(), row.description(), row.requirements(api), api},
                      [row, run](CaseContext& ctx) { return run(ctx, row); });
        } else {
            r.add({row.id(), row.description(), row.requirements()},
                  [row, run](CaseContext& ctx) { return run(ctx, row); });
        }
    }
}

// Shell-style glob over the whole id (fnmatch without FNM_PATHNAME: '*' also crosses dots).
bool globMatches(std::string_view glob, std::string_view id);

}  // namespace glassay
