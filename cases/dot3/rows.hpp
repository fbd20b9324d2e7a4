#pragma once
// What every row of a dot3 group table names: the case's name within its group, its description
// and what it needs from the GL. A group's row type derives from GroupRow<Row>, defines
// `static constexpr const char* kGroup`, and adds the parameters its case body reads; addRows
// (harness/registry.hpp) then makes one case per row, with the id dot3.<kGroup>.<name>.
#include <string>

#include "harness/requirements.hpp"

namespace glassay::cases::dot3 {

template <class Row>
struct GroupRow {
    const char* name;
    const char* text;  // the description, as reports print it
    Requirements (*needs)();

    std::string id() const { return std::string("dot3.") + Row::kGroup + "." + name; }
    std::string description() const { return text; }
    Requirements requirements() const { return needs(); }
};

}  // namespace glassay::cases::dot3
