#include "reference/stencil/stencil_ops.hpp"

namespace glassay::reference::stencil {

const char* funcName(Func f) {
    constexpr const char* kNames[] = {"NEVER",  "LESS",  "LEQUAL",   "GREATER",
                                      "GEQUAL", "EQUAL", "NOTEQUAL", "ALWAYS"};
    return kNames[static_cast<int>(f)];
}

const char* opName(Op o) {
    constexpr const char* kNames[] = {"KEEP", "ZERO",   "REPLACE",   "INCR",
                                      "DECR", "INVERT", "INCR_WRAP", "DECR_WRAP"};
    return kNames[static_cast<int>(o)];
}

const char* slotName(Slot s) {
    constexpr const char* kNames[] = {"sfail", "dpfail", "dppass"};
    return kNames[static_cast<int>(s)];
}

bool stencilPasses(const FaceState& s, std::uint8_t stored) {
    const unsigned mask = s.valueMask & kStencilMax;  // the s least significant bits of mask
    const unsigned r = static_cast<unsigned>(clampedRef(s.ref)) & mask;
    const unsigned v = stored & mask;
    // The masked reference is the left operand: LESS passes when ref < stored.
    switch (s.func) {
        case Func::Never:
            return false;
        case Func::Less:
            return r < v;
        case Func::Lequal:
            return r <= v;
        case Func::Greater:
            return r > v;
        case Func::Gequal:
            return r >= v;
        case Func::Equal:
            return r == v;
        case Func::Notequal:
            return r != v;
        case Func::Always:
            return true;
    }
    return true;
}

std::uint8_t applyOp(Op op, std::uint8_t stored, std::int32_t ref, ReplaceRef replace) {
    switch (op) {
        case Op::Keep:
            return stored;
        case Op::Zero:
            return 0;
        case Op::Replace:
            return static_cast<std::uint8_t>(replace == ReplaceRef::Clamped
                                                 ? clampedRef(ref)
                                                 : static_cast<std::uint32_t>(ref) & kStencilMax);
        case Op::Incr:
            return stored == kStencilMax ? stored : stored + 1;
        case Op::Decr:
            return stored == 0 ? stored : stored - 1;
        case Op::Invert:
            return static_cast<std::uint8_t>(~stored);
        case Op::IncrWrap:
            return static_cast<std::uint8_t>(stored + 1);
        case Op::DecrWrap:
            return static_cast<std::uint8_t>(stored - 1);
    }
    return stored;
}

FragmentOutcome stencilFragment(const FaceState& s, std::uint8_t stored, bool depthPasses,
                                ReplaceRef replace) {
    FragmentOutcome out{stored, Slot::Sfail, false};
    Op op = s.sfail;
    if (stencilPasses(s, stored)) {
        out.slot = depthPasses ? Slot::Dppass : Slot::Dpfail;
        op = depthPasses ? s.dppass : s.dpfail;
        out.colorWritten = depthPasses;
    }
    const auto mask = static_cast<std::uint8_t>(s.writeMask & kStencilMax);
    const std::uint8_t result = applyOp(op, stored, s.ref, replace);
    // glspec21 4.2.2: only the bits set in the write mask are written.
    out.value = static_cast<std::uint8_t>((stored & ~mask) | (result & mask));
    return out;
}

}  // namespace glassay::reference::stencil
