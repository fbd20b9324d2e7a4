#include "analysis/cubemap/cube_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "reference/cubemap/texel_code.hpp"

namespace glassay::analysis::cubemap {

namespace rc = reference::cubemap;

namespace {

constexpr const char* kFaceNames[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
const char* name(int face) {
    return face >= 0 && face < 6 ? kFaceNames[face] : "none";
}

constexpr std::array<std::array<std::uint8_t, 3>, 6> kFaceColors = {
    {{230, 25, 25}, {120, 10, 10}, {25, 200, 25}, {10, 100, 10}, {40, 80, 255}, {15, 30, 120}}};

void paint(core::Image8& img, int x, int y, std::array<std::uint8_t, 3> c) {
    for (int k = 0; k < 3; ++k) img.at(x, y, k) = c[k];
}

// Errors of one kind, keyed so that the most frequent key is reported.
template <class K>
struct Tally {
    struct Entry {
        std::size_t count = 0;
        int x = -1, y = -1;
        std::string detail;  // of the first pixel
    };
    std::map<K, Entry> byKey;
    std::size_t total = 0;
    template <class Detail>
    void add(const K& k, int x, int y, Detail detail) {
        Entry& e = byKey[k];
        if (e.count++ == 0) e.x = x, e.y = y, e.detail = detail();
        ++total;
    }
    const std::pair<const K, Entry>* worst() const {
        const std::pair<const K, Entry>* w = nullptr;
        for (const auto& kv : byKey)
            if (!w || kv.second.count > w->second.count) w = &kv;
        return w;
    }
};

// How a wrong index relates to the allowed range: the orientation bugs a face can have.
std::string orientationHint(const rc::TexelRange& r, int i, int j, int size) {
    const bool iOk = i >= r.iMin && i <= r.iMax, jOk = j >= r.jMin && j <= r.jMax;
    const bool iMirror = size - 1 - i >= r.iMin && size - 1 - i <= r.iMax;
    const bool jMirror = size - 1 - j >= r.jMin && size - 1 - j <= r.jMax;
    const bool swapped = j >= r.iMin && j <= r.iMax && i >= r.jMin && i <= r.jMax;
    if (!iOk && jOk && iMirror) return "s mirrored";
    if (iOk && !jOk && jMirror) return "t mirrored";
    if (!iOk && !jOk && iMirror && jMirror) return "s and t mirrored";
    if (swapped) return "s and t transposed";
    return "";
}

std::string range(int lo, int hi) {
    return lo == hi ? fmt::format("{}", lo) : fmt::format("{}..{}", lo, hi);
}

// Every kind of wrong pixel, keyed so that the most frequent key is reported.
struct WrongPixels {
    Tally<std::pair<int, int>> face;            // (got, table face)
    Tally<std::tuple<int, std::string>> texel;  // (face, hint)
    Tally<std::pair<int, int>> level;           // (got, expected)
    Tally<int> empty, invalid;
};

// Tallies pixel (x, y), decoded as `d`, under the first rule it breaks; false if it breaks none.
bool tallyWrong(WrongPixels& wrong, const core::Image8& actual,
                const rc::PixelExpectations& expected, const rc::PixelExpect& e,
                const rc::DecodedTexel& d, int x, int y) {
    const rc::AllowedView allowed = expected.allowed(e);
    if (d.kind == rc::Decoded::Background) {
        wrong.empty.add(0, x, y, [] { return std::string(); });
    } else if (d.kind == rc::Decoded::Invalid) {
        wrong.invalid.add(0, x, y, [&] {
            return fmt::format("{},{},{},{}", actual.at(x, y, 0), actual.at(x, y, 1),
                               actual.at(x, y, 2), actual.at(x, y, 3));
        });
    } else if (d.id.level != e.level) {
        wrong.level.add({d.id.level, e.level}, x, y, [] { return std::string(); });
    } else if (!allowed.allowsFace(d.id.face)) {
        wrong.face.add({d.id.face, e.tableFace}, x, y, [&] {
            const glm::dvec3 r = expected.sample(x, y).direction;
            return fmt::format("direction ({:.4f},{:.4f},{:.4f})", r.x, r.y, r.z);
        });
    } else if (!allowed.contains(d.id.face, d.id.i, d.id.j)) {
        const rc::TexelRange* r = nullptr;
        for (const rc::TexelRange& f : allowed.faces)
            if (f.face == d.id.face) r = &f;
        const std::string hint = orientationHint(*r, d.id.i, d.id.j, expected.size(e));
        wrong.texel.add({d.id.face, hint}, x, y, [&] {
            return fmt::format("texel ({},{}) where i {}, j {} are allowed", d.id.i, d.id.j,
                               range(r->iMin, r->iMax), range(r->jMin, r->jMax));
        });
    } else {
        return false;
    }
    return true;
}

// One line per kind of wrong pixel, the most frequent first; n pixels were checked.
std::vector<std::string> problemLines(const WrongPixels& wrong, std::size_t n,
                                      const std::string& levelRule, const CubeRuleText& rules) {
    struct Line {
        std::size_t count;
        std::string text;
    };
    std::vector<Line> lines;
    if (auto p = wrong.face.worst()) {
        const auto& [key, en] = *p;
        std::string others = wrong.face.total > en.count
                                 ? fmt::format("; {} more pixels sample another wrong face",
                                               wrong.face.total - en.count)
                                 : "";
        lines.push_back({wrong.face.total,
                         fmt::format("face {} sampled where the spec table selects {} at {} of {} "
                                     "pixels (first at {},{}: {}){}; {}",
                                     name(key.first), name(key.second), en.count, n, en.x, en.y,
                                     en.detail, others, rules.faceTable)});
    }
    if (auto p = wrong.texel.worst()) {
        const auto& [key, en] = *p;
        const auto& [face, hint] = key;
        lines.push_back(
            {wrong.texel.total,
             fmt::format("face {} sampled at the wrong texel{} at {} of {} pixels (first at "
                         "{},{}: {}); {}",
                         name(face), hint.empty() ? "" : " (" + hint + ")", wrong.texel.total, n,
                         en.x, en.y, en.detail, rules.texelRule)});
    }
    if (auto p = wrong.level.worst()) {
        const auto& [key, en] = *p;
        lines.push_back({wrong.level.total,
                         fmt::format("mip level {} sampled where {} selects level {} at {} of {} "
                                     "pixels (first at {},{}); {}",
                                     key.first, levelRule, key.second, wrong.level.total, n, en.x,
                                     en.y, rules.levelRule)});
    }
    // One key each (0): the worst entry is the first pixel of its kind.
    if (auto p = wrong.empty.worst())
        lines.push_back(
            {wrong.empty.total,
             fmt::format("no cube texel at {} of {} pixels the drawing "
                         "covers (first at {},{}): {}",
                         wrong.empty.total, n, p->second.x, p->second.y, rules.noTexel)});
    if (auto p = wrong.invalid.worst())
        lines.push_back(
            {wrong.invalid.total, fmt::format("{} of {} pixels hold a color that is no texel "
                                              "of the texture (first at {},{}: RGBA {}); {}",
                                              wrong.invalid.total, n, p->second.x, p->second.y,
                                              p->second.detail, rules.notATexel)});
    std::stable_sort(lines.begin(), lines.end(),
                     [](const Line& a, const Line& b) { return a.count > b.count; });
    std::vector<std::string> out;
    for (auto& l : lines) out.push_back(std::move(l.text));
    return out;
}

}  // namespace

CubeSampleCheck checkCubeSamples(const core::Image8& actual, const rc::PixelExpectations& expected,
                                 const std::string& levelRule, const CubeRuleText& rules) {
    const int w = actual.width, h = actual.height;
    CubeSampleCheck c;
    c.decodedFaces = core::Image8(w, h, 3, 0);
    c.expectedFaces = core::Image8(w, h, 3, 0);
    c.errorMap = core::Image8(w, h, 3, 0);
    WrongPixels wrong;
    // One bit per texel id the code can name (face, level, i, j): decodeTexel keeps each field
    // in range.
    constexpr int kIndices = rc::kMaxIndex + 1;
    std::vector<bool> seen(size_t(6) * rc::kLevelsPerFace * kIndices * kIndices, false);
    std::size_t distinct = 0;
    // Pixels come in runs of one group: its face counts are looked up once per run.
    int group = 0;
    std::map<int, std::size_t>* faces = nullptr;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const rc::PixelExpect& e = expected.at(x, y);
            if (!e.covered) continue;
            const rc::DecodedTexel d = rc::decodeTexel(&actual.at(x, y, 0));
            if (d.kind == rc::Decoded::Texel) {
                paint(c.decodedFaces, x, y, kFaceColors[d.id.face]);
                const size_t bit =
                    ((size_t(d.id.face) * rc::kLevelsPerFace + d.id.level) * kIndices + d.id.i) *
                        kIndices +
                    d.id.j;
                if (!seen[bit]) seen[bit] = true, ++distinct;
            }
            if (d.kind == rc::Decoded::Invalid) paint(c.decodedFaces, x, y, {255, 0, 255});
            paint(c.expectedFaces, x, y,
                  e.tie ? std::array<std::uint8_t, 3>{220, 220, 220} : kFaceColors[e.tableFace]);
            if (e.mayBeEmpty && d.kind == rc::Decoded::Background) continue;
            ++c.checked;
            if (e.tie) ++c.ties;
            if (!faces || e.group != group) faces = &c.groupFaces[e.group], group = e.group;
            (*faces)[d.kind == rc::Decoded::Texel ? d.id.face : -1]++;
            if (tallyWrong(wrong, actual, expected, e, d, x, y)) {
                ++c.errors;
                paint(c.errorMap, x, y, {255, 255, 255});
            }
        }
    }
    c.distinctTexels = distinct;
    c.problems = problemLines(wrong, c.checked, levelRule, rules);
    return c;
}

TieRule observeTieRule(const CubeSampleCheck& check, const std::map<int, glm::dvec3>& tieGroups,
                       const CubeRuleText& rules) {
    TieRule rule;
    // (tied axes, chosen axis) of each direction decided by exactly one face.
    std::vector<std::pair<std::vector<int>, int>> choices;
    std::string firstSplit;  // the first direction sampled from several faces
    std::size_t split = 0;
    for (const auto& [group, dir] : tieGroups) {
        const auto it = check.groupFaces.find(group);
        if (it == check.groupFaces.end()) continue;
        char label[64];
        std::snprintf(label, sizeof label, "tie (%+g,%+g,%+g)", dir.x, dir.y, dir.z);
        std::vector<std::string> parts;
        for (const auto& [face, count] : it->second)
            parts.push_back(fmt::format("{} at {} pixels", name(face), count));
        if (it->second.size() != 1 || it->second.begin()->first < 0) {
            rule.perDirection[label] = fmt::format("{}", fmt::join(parts, ", "));
            if (firstSplit.empty())
                firstSplit = fmt::format("{}: {}", label + 4, fmt::join(parts, " and "));
            ++split;
            continue;
        }
        const int face = it->second.begin()->first;
        rule.perDirection[label] = name(face);
        const double m = std::max({std::abs(dir.x), std::abs(dir.y), std::abs(dir.z)});
        std::vector<int> tied;
        for (int a = 0; a < 3; ++a)
            if (std::abs(dir[a]) == m) tied.push_back(a);
        choices.push_back({tied, face / 2});
    }
    if (split)
        rule.problems.push_back(fmt::format(
            "{} of {} tie directions were sampled from more than one face (first {}): the tie "
            "rule must be deterministic and depend only on (rx ry rz); {}",
            split, tieGroups.size(), firstSplit, rules.tieRule));
    std::array<int, 3> order = {0, 1, 2};
    std::vector<std::string> fits;
    do {
        bool all = true;
        for (const auto& [tied, chosen] : choices) {
            int first = -1;
            for (int a : order)
                if (first < 0 && std::find(tied.begin(), tied.end(), a) != tied.end()) first = a;
            all = all && first == chosen;
        }
        if (all)
            fits.push_back(fmt::format("{} before {} before {}", "xyz"[order[0]], "xyz"[order[1]],
                                       "xyz"[order[2]]));
    } while (std::next_permutation(order.begin(), order.end()));
    std::map<std::vector<int>, std::set<int>> chosenPerKind;
    for (const auto& [tied, chosen] : choices) chosenPerKind[tied].insert(chosen);
    std::vector<std::string> kinds;
    for (const auto& [tied, chosen] : chosenPerKind) {
        std::vector<std::string> eq, ax;
        for (int a : tied) eq.push_back(fmt::format("|{}|", "xyz"[a]));
        for (int a : chosen) ax.push_back(std::string(1, "xyz"[a]));
        kinds.push_back(fmt::format("{} -> {}", fmt::join(eq, "="), fmt::join(ax, " or ")));
    }
    rule.perKind = fmt::format("{}", fmt::join(kinds, "; "));
    if (choices.empty())
        rule.summary = "no tie direction was sampled by a single face";
    else if (fits.empty())
        rule.summary = "no fixed axis priority explains the choices";
    else
        rule.summary = fmt::format("{}", fmt::join(fits, " or "));
    return rule;
}

}  // namespace glassay::analysis::cubemap
