#include "cases/aniso/quality_verdict.hpp"

#include <fmt/format.h>

namespace glassay::cases::aniso {

void warnQualityMissed(Verdict& v, std::string_view where, const std::vector<std::string>& missed,
                       const std::string& details) {
    v.status = Status::Warn;
    v.message = fmt::format(
        "{} quality bars missed{} (allowed: the scheme is implementation-defined, "
        "EXT_texture_filter_anisotropic 3.8.5):\n",
        missed.size(), where);
    for (const auto& s : missed) v.message += s + "\n";
    v.message += details;
}

}  // namespace glassay::cases::aniso
