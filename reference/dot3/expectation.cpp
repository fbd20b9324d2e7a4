#include "reference/dot3/expectation.hpp"

#include <cstring>

#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {

namespace {

// Neighbouring pixels mostly read the same texels and, once the chain has rounded it, the same
// primary color: the bound is a function of those inputs alone, so a pixel whose inputs equal
// (to the bit) those of its left or lower neighbour takes that neighbour's result. Exact, and
// the enumeration runs once per distinct input instead of once per pixel.
struct Memo {
    const std::vector<Stage>* stages = nullptr;  // null: nothing remembered
    Fragment raw;                                // the inputs as the pixel setup gave them
    // chainPrimary of raw's primary color: with raw's textures, the chain's rounded inputs.
    ColorInterval roundedPrimary{};
    std::array<ByteRange, 4> range{};
    std::array<float, 4> exact{};
};

bool same(const Fragment& a, const Fragment& b) {
    // All doubles, no padding: bitwise equal inputs give bitwise equal results. The primary
    // color first: where it is interpolated it is what differs most often.
    return std::memcmp(&a.primary, &b.primary, sizeof(a.primary)) == 0 &&
           std::memcmp(&a.textures, &b.textures, sizeof(a.textures)) == 0;
}

const Memo* findRaw(const std::vector<Stage>* stages, const Fragment& f, const Memo& left,
                    const Memo& below) {
    if (left.stages == stages && same(left.raw, f)) return &left;
    if (below.stages == stages && same(below.raw, f)) return &below;
    return nullptr;
}

bool sameRounded(const Memo& m, const Fragment& rounded) {
    return std::memcmp(&m.roundedPrimary, &rounded.primary, sizeof(rounded.primary)) == 0 &&
           std::memcmp(&m.raw.textures, &rounded.textures, sizeof(rounded.textures)) == 0;
}

const Memo* findRounded(const std::vector<Stage>* stages, const Fragment& f, const Memo& left,
                        const Memo& below) {
    if (left.stages == stages && sameRounded(left, f)) return &left;
    if (below.stages == stages && sameRounded(below, f)) return &below;
    return nullptr;
}

}  // namespace

core::ByteBounds expectChain(int width, int height, const PixelSetupFn& setup,
                                       const Freedom& freedom) {
    core::ByteBounds b(width, height);
    // The previous row's results and the current row's, swapped after each row. Kept from call
    // to call (first touching fresh memory is dear here) and forgotten at the start of each:
    // another call's stages may live at the same address.
    thread_local std::vector<Memo> below, row;
    for (auto* r : {&below, &row}) {
        r->resize(static_cast<std::size_t>(width));
        for (Memo& m : *r) m.stages = nullptr;
    }
    const Memo none;
    // Each chain resolved once per call; pixels ask for the one they drew with by address.
    std::vector<std::pair<const std::vector<Stage>*, ChainPlan>> plans;
    std::size_t lastPlan = 0;
    auto planFor = [&](const std::vector<Stage>* stages) -> const ChainPlan& {
        if (lastPlan < plans.size() && plans[lastPlan].first == stages)
            return plans[lastPlan].second;
        for (lastPlan = 0; lastPlan < plans.size(); ++lastPlan)
            if (plans[lastPlan].first == stages) return plans[lastPlan].second;
        plans.emplace_back(stages, ChainPlan(*stages, freedom));
        return plans[lastPlan].second;
    };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const PixelSetup p = setup(x, y);
            Memo& m = row[x];
            if (!p.stages) {
                m.stages = nullptr;
                for (int c = 0; c < 4; ++c) {
                    // Cleared to 0 (the harness clears the FBO); one unit for the readback.
                    b.lo.at(x, y, c) = 0;
                    b.hi.at(x, y, c) = kFinalSlackUnits;
                    b.exact.at(x, y, c) = 0;
                }
                continue;
            }
            const Memo& left = x > 0 ? row[x - 1] : none;
            const Memo& under = below[x];
            if (const Memo* hit = findRaw(p.stages, p.fragment, left, under)) {
                if (hit != &m) m = *hit;
            } else {
                const ChainPlan& plan = planFor(p.stages);
                Fragment rounded = p.fragment;
                rounded.primary = chainPrimary(p.fragment.primary, freedom);
                std::array<ByteRange, 4> range{};
                if (const Memo* r = findRounded(p.stages, rounded, left, under)) {
                    range = r->range;
                } else {
                    const ColorInterval v = plan.fromRounded(rounded);
                    for (int c = 0; c < 4; ++c) range[c] = allowedBytes(v[c]);
                }
                const auto exact = plan.exact(p.fragment);
                m.stages = p.stages;
                m.raw = p.fragment;
                m.roundedPrimary = rounded.primary;
                m.range = range;
                for (int c = 0; c < 4; ++c) m.exact[c] = static_cast<float>(exact[c] * 255.0);
            }
            for (int c = 0; c < 4; ++c) {
                b.lo.at(x, y, c) = static_cast<std::uint8_t>(p.mayKeepClear ? 0 : m.range[c].lo);
                b.hi.at(x, y, c) = static_cast<std::uint8_t>(m.range[c].hi);
                b.exact.at(x, y, c) = m.exact[c];
            }
        }
        std::swap(below, row);
    }
    return b;
}

}  // namespace glassay::reference::dot3
