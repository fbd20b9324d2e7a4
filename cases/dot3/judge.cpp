#include "cases/dot3/judge.hpp"

#include <fmt/format.h>

namespace glassay::cases::dot3 {

Verdict judge(CaseContext& ctx, const core::Image8& actual, const core::ByteBounds& bounds,
              const Judgement& j) {
    analysis::dot3::BoundsReport r;
    {
        auto t = ctx.phase(Phase::Analysis);
        r = analysis::dot3::checkBounds(actual, bounds);
    }
    {
        // Making the expected and difference images is part of writing them, not of the body.
        auto t = ctx.phase(Phase::Artifacts);
        ctx.savePng("actual", actual);
        ctx.savePng("expected", analysis::dot3::exactImage(bounds),
                    "expected: the exact value per pixel and channel, rounded; the allowed "
                    "interval around it is in the message and difference.exr");
        ctx.savePng("error", r.heatMap);
        core::ImageF diff(actual.width, actual.height, 4);
        for (std::size_t i = 0; i < diff.data.size(); ++i)
            diff.data[i] = static_cast<float>(actual.data[i]) - bounds.exact.data[i];
        ctx.saveExr("difference", diff);
    }

    Verdict v;
    if (r.failing == 0) {
        v =
            Verdict::pass(fmt::format("{} holds at all {} pixels within the derived bound (largest "
                                      "distance from the exact value {:.2f} ulp)",
                                      j.rule, r.compared, r.maxDistance));
    } else {
        std::string where = j.drawnAt ? "; drawn there: " + j.drawnAt(r.firstX, r.firstY) : "";
        v = Verdict::fail(fmt::format("{} is violated at {}{}; {}", j.rule, describe(r), where,
                                      ctx.es() && !j.esSection.empty() ? j.esSection : j.section));
    }
    v.metrics["failing_pixels"] = static_cast<double>(r.failing);
    v.metrics["max_distance_ulp"] = r.maxDistance;
    v.metrics["max_excess_ulp"] = r.maxExcess;
    return v;
}

}  // namespace glassay::cases::dot3
