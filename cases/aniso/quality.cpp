// The quality group: how close anisotropic filtering comes to the ideal image. The scheme is
// implementation-defined (EXT_texture_filter_anisotropic 3.8.5), so its cases report metrics and
// warn below a stated bar; they never fail. The bodies are in quality_sharpness.cpp (planes at
// fixed tilts) and quality_motion.cpp (a receding plane in motion).
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cases/aniso/quality_cases.hpp"
#include "cases/aniso/requirements.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::aniso {

namespace {

// One case of the group: its variant, description and body.
struct QualityCase {
    const char* variant;
    const char* summary;
    Verdict (*run)(CaseContext&);

    std::string id() const { return fmt::format("aniso.quality.{}", variant); }
    std::string description() const { return summary; }
    Requirements requirements() const { return kAnyAniso; }
    std::vector<ClientApi> apis() const { return apisOf(true); }
    Requirements requirements(ClientApi a) const {
        return a == ClientApi::Gles1 ? kEsAniso : kAnyAniso;
    }
};

const QualityCase kQuality[] = {
    {"sharpness_vs_ideal",
     "Anisotropic filtering against the ideal at footprint ratios 1..16 and levels 1..16: "
     "error, sharpness, the level's effect (warns, never fails)",
     sharpnessVsIdeal},
    {"filter_comparison",
     "The talk's comparison on a receding plane in motion: bilinear, trilinear and "
     "anisotropic levels scored per footprint-ratio band for error, sharpness, aliasing and "
     "sparkle against the ideal (warns, never fails)",
     filterComparison},
};

}  // namespace

void addQuality(Registry& r) {
    addRows(r, kQuality, [](CaseContext& ctx, const QualityCase& c) { return c.run(ctx); });
}

}  // namespace glassay::cases::aniso
