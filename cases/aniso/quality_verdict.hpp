#pragma once
// The verdict of the aniso quality cases when a bar is missed: the filtering scheme is
// implementation-defined (EXT_texture_filter_anisotropic 3.8.5), so a miss warns, never fails.
#include <string>
#include <string_view>
#include <vector>

#include "harness/case.hpp"

namespace glassay::cases::aniso {

// Sets `v` to Warn: the count of missed bars `where` (" on the receding plane", or empty), each
// miss on its own line, then `details`.
void warnQualityMissed(Verdict& v, std::string_view where, const std::vector<std::string>& missed,
                       const std::string& details);

}  // namespace glassay::cases::aniso
