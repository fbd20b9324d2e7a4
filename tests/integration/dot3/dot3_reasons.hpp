// Why a dot3 fault's case failed, read from its message (tests/integration/dot3/
// test_dot3_faults.cpp): the colour half and the stage drawn at the first wrong pixel, or the
// rule's words.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "glassay_process.hpp"

namespace glassay::testing {

// Why a dot3 case failed, as its message must show: for a stage-level fault, the colour half
// (RGB or alpha) of the first wrong pixel and a word of the environment drawn there in that
// half (a function, operand, source or scale: what the fault breaks); for the others, a word of
// the rule anywhere in the message. Alternatives are separated by '|'.
struct Reason {
    enum class Half { Any, Rgb, Alpha };
    Half half;
    const char* token;
};
constexpr Reason rgb(const char* t) {
    return {Reason::Half::Rgb, t};
}
constexpr Reason alpha(const char* t) {
    return {Reason::Half::Alpha, t};
}
constexpr Reason rule(const char* t) {
    return {Reason::Half::Any, t};
}

// The environment drawn at the first wrong pixel, split into its RGB and alpha halves ("...,
// alpha ..." in the lattice and the DOT3 bands; a DOT3_RGBA stage has one half for both).
struct DrawnStage {
    std::string rgb, alpha;
};
inline DrawnStage drawnStage(const std::string& msg) {
    const std::size_t at = msg.find("drawn there: ");
    if (at == std::string::npos) return {};
    std::string text = msg.substr(at + 13, msg.find("; ", at) - at - 13);
    if (const std::size_t colon = text.find("): ");
        text.rfind("tile ", 0) == 0 && colon != std::string::npos)
        text = text.substr(colon + 3);  // "tile k (column c, row r): " names the place
    const std::size_t split = text.find(", alpha ");
    if (split == std::string::npos) return {text, text};
    return {text.substr(0, split), text.substr(split + 8)};
}

// The channel of the first wrong pixel ("first at x,y: green 111, ...").
inline std::string firstChannel(const std::string& msg) {
    const std::size_t at = msg.find("(first at ");
    if (at == std::string::npos) return "";
    const std::size_t colon = msg.find(": ", at);
    const std::size_t space = msg.find(' ', colon + 2);
    return colon == std::string::npos ? "" : msg.substr(colon + 2, space - colon - 2);
}

// The message shows the reason the fault targets, not only that something failed.
inline ::testing::AssertionResult showsReason(const std::string& msg, const Reason& r) {
    if (r.half == Reason::Half::Any) {
        if (containsAnyOf(msg, r.token)) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "no '" << r.token << "' in: " << msg;
    }
    const bool wantAlpha = r.half == Reason::Half::Alpha;
    const std::string channel = firstChannel(msg);
    if ((channel == "alpha") != wantAlpha)
        return ::testing::AssertionFailure()
               << "the first wrong pixel is in " << channel << ", not the "
               << (wantAlpha ? "alpha" : "RGB") << " half the fault breaks: " << msg;
    const DrawnStage stage = drawnStage(msg);
    const std::string& half = wantAlpha ? stage.alpha : stage.rgb;
    if (containsAnyOf(half, r.token)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "the " << (wantAlpha ? "alpha" : "RGB") << " half of the stage drawn there ('" << half
           << "') has no '" << r.token << "': " << msg;
}

}  // namespace glassay::testing
