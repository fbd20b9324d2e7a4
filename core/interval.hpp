#pragma once
// A closed interval of real values: the set of results a conforming implementation may produce
// for one quantity. Combiner functions are multilinear in their arguments, so evaluating them at
// the corners of the argument box gives their exact range (reference/dot3/combiner.cpp uses it so).
#include <algorithm>
#include <array>

namespace glassay::core {

struct Interval {
    double lo = 0.0, hi = 0.0;

    static Interval exact(double v) { return {v, v}; }
    // An 8-bit value b, meaning b / 255 (glspec21 2.14.9).
    static Interval byte(int b) { return exact(b / 255.0); }
    double width() const { return hi - lo; }
    bool contains(double v) const { return v >= lo && v <= hi; }
};

inline Interval hull(Interval a, Interval b) {
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}
inline Interval operator+(Interval a, Interval b) {
    return {a.lo + b.lo, a.hi + b.hi};
}
inline Interval operator-(Interval a, Interval b) {
    return {a.lo - b.hi, a.hi - b.lo};
}
inline Interval operator+(Interval a, double d) {
    return {a.lo + d, a.hi + d};
}
inline Interval operator*(Interval a, double k) {
    return k >= 0 ? Interval{a.lo * k, a.hi * k} : Interval{a.hi * k, a.lo * k};
}
inline Interval operator*(Interval a, Interval b) {
    const std::array<double, 4> c = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return {*std::min_element(c.begin(), c.end()), *std::max_element(c.begin(), c.end())};
}
inline Interval oneMinus(Interval a) {
    return {1.0 - a.hi, 1.0 - a.lo};
}
inline Interval clamp01(Interval a) {
    return {std::clamp(a.lo, 0.0, 1.0), std::clamp(a.hi, 0.0, 1.0)};
}

// R, G, B, A.
using ColorInterval = std::array<Interval, 4>;

inline ColorInterval bytesColor(int r, int g, int b, int a) {
    return {Interval::byte(r), Interval::byte(g), Interval::byte(b), Interval::byte(a)};
}

}  // namespace glassay::core
