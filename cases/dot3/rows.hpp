#pragma once
// What every row of a dot3 group table names: the case's name within its group, its description
// and what it needs from the GL on each API. A group's row type derives from GroupRow<Row>,
// defines `static constexpr const char* kGroup`, and adds the parameters its case body reads;
// addRows (harness/registry.hpp) then makes one case per row and API, with the id
// dot3.<kGroup>.<name> (gles1.dot3.<kGroup>.<name> on OpenGL ES 1.1).
#include <string>
#include <vector>

#include "harness/gl/client_api.hpp"
#include "harness/requirements.hpp"

namespace glassay::cases::dot3 {

template <class Row>
struct GroupRow {
    const char* name;
    const char* text;  // the description, as reports print it
    // What the case needs on desktop GL; null: the case does not run there.
    Requirements (*needs)();
    // What it needs on OpenGL ES 1.1; null: the case does not run there (ES 1.1 cannot express
    // it, or it tests a desktop extension's spelling).
    Requirements (*esNeeds)() = nullptr;

    std::string id() const { return std::string("dot3.") + Row::kGroup + "." + name; }
    std::string description() const { return text; }
    Requirements requirements() const { return needs ? needs() : esNeeds(); }
    Requirements requirements(ClientApi a) const {
        return a == ClientApi::Gles1 ? esNeeds() : needs();
    }
    std::vector<ClientApi> apis() const {
        std::vector<ClientApi> out;
        if (needs) out.push_back(ClientApi::Gl);
        if (esNeeds) out.push_back(ClientApi::Gles1);
        return out;
    }
};

}  // namespace glassay::cases::dot3
