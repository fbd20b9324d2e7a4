#include "reports/gate_text.hpp"

namespace glassay::reports {

bool isGateStatus(Status s) {
    return s == Status::ExpectedFail || s == Status::UnexpectedPass || s == Status::KnownFlake ||
           s == Status::Flake;
}

bool isFlaky(Status s) {
    return s == Status::KnownFlake || s == Status::Flake;
}

std::string gateSentence(const CaseResult& c) {
    if (!c.gate.empty()) return c.gate;
    switch (c.status) {
        case Status::UnexpectedPass:
            return "fails the gate: passed although the baseline lists it; remove that line from "
                   "the baseline";
        case Status::ExpectedFail:
            return "expected: the baseline lists it as it ended; does not fail the gate";
        case Status::KnownFlake:
            return "failed, but the flakes list names it; does not fail the gate";
        case Status::Flake:
            return "flaky: failed, then passed on a retry; does not fail the gate, but fix it or "
                   "list it in --flakes";
        case Status::Skip:
            return "not run; does not fail the gate";
        default:
            return isFailure(c.status)
                       ? "fails the gate: unexpected " + std::string(toString(c.status))
                       : "does not fail the gate";
    }
}

std::string_view firstLine(std::string_view s) {
    s = s.substr(0, s.find('\n'));
    if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
    return s;
}

}  // namespace glassay::reports
