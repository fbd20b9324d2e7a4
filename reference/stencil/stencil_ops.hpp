#pragma once
// The stencil test and its ops on one stored value, exactly as glspec21 4.1.5 and EXT_stencil_wrap
// define them for an s-bit stencil buffer (the harness FBO has s = 8). Names only, no GL enums:
// the cases map these to GL tokens.
#include <array>
#include <cstdint>

namespace glassay::reference::stencil {

enum class Func : std::uint8_t { Never, Less, Lequal, Greater, Gequal, Equal, Notequal, Always };
enum class Op : std::uint8_t { Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap };

inline constexpr std::array<Func, 8> kAllFuncs{Func::Never,    Func::Less,   Func::Lequal,
                                               Func::Greater,  Func::Gequal, Func::Equal,
                                               Func::Notequal, Func::Always};
inline constexpr std::array<Op, 8> kAllOps{Op::Keep, Op::Zero,   Op::Replace,  Op::Incr,
                                           Op::Decr, Op::Invert, Op::IncrWrap, Op::DecrWrap};

// Which of the three ops a fragment's outcome selects.
enum class Slot : std::uint8_t { Sfail, Dpfail, Dppass };

const char* funcName(Func f);  // "LESS"
const char* opName(Op o);      // "INCR_WRAP"
const char* slotName(Slot s);  // "sfail"

// One face's stencil state as the application set it (ref and masks unclamped, as passed).
struct FaceState {
    Func func = Func::Always;
    std::int32_t ref = 0;
    std::uint32_t valueMask = ~0u;
    Op sfail = Op::Keep, dpfail = Op::Keep, dppass = Op::Keep;
    std::uint32_t writeMask = ~0u;
};

// How REPLACE writes a reference outside [0, 2^s - 1]. glspec21 4.1.5 clamps ref itself; later
// specs (3.0 onwards) clamp it for "comparison operations and queries" only, leaving the value
// REPLACE writes to the conversion of ref to s bits. Both are accepted, and reported.
enum class ReplaceRef : std::uint8_t { Clamped, LowBits };

inline constexpr int kStencilMax = 255;  // 2^s - 1 for s = 8

// ref clamped to [0, 2^s - 1] (glspec21 4.1.5).
constexpr int clampedRef(std::int32_t ref) {
    return ref < 0 ? 0 : ref > kStencilMax ? kStencilMax : static_cast<int>(ref);
}

// The stencil test: func applied to (clamped ref & mask) and (stored & mask), s low bits of mask.
bool stencilPasses(const FaceState& s, std::uint8_t stored);

// What op leaves in place of `stored` before the write mask applies.
std::uint8_t applyOp(Op op, std::uint8_t stored, std::int32_t ref, ReplaceRef replace);

struct FragmentOutcome {
    std::uint8_t value;  // the stored value after the op and the write mask (4.2.2)
    Slot slot;
    bool colorWritten;  // passed the stencil and the depth test
};

// One fragment of a drawn polygon meeting `stored`, with the depth test's outcome given.
FragmentOutcome stencilFragment(const FaceState& s, std::uint8_t stored, bool depthPasses,
                                ReplaceRef replace = ReplaceRef::Clamped);

}  // namespace glassay::reference::stencil
