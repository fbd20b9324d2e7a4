#include "harness/runner/run_stats.hpp"

namespace glassay::runner {

double monotonicSeconds(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}

void noteFirstReply(WorkerStartup& st, std::chrono::steady_clock::time_point launched,
                    const nlohmann::json& reply, double& readyAt) {
    st.first_reply_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - launched).count();
    if (!reply.contains("worker")) return;
    const double at = monotonicSeconds(launched);
    const double entered = reply["worker"].value("entered_ns", 0.0) * 1e-9;
    const double ready = reply["worker"].value("ready_ns", 0.0) * 1e-9;
    st.to_main_s = entered - at;
    st.backend_s = ready - entered;
    readyAt = ready;
}

CaseCost caseCost(std::string id, int attempt, double sent, double now,
                  const nlohmann::json& harness) {
    CaseCost c;
    c.id = std::move(id);
    c.attempt = attempt;
    c.roundtrip_s = now - sent;
    if (!harness.is_object()) return c;
    c.harness.clean_s = harness.value("clean_s", 0.0);
    c.harness.context_s = harness.value("context_s", 0.0);
    c.harness.fbo_s = harness.value("fbo_s", 0.0);
    c.harness.body_s = harness.value("body_s", 0.0);
    c.harness.teardown_s = harness.value("teardown_s", 0.0);
    c.harness.memo_hits = harness.value("memo_hits", 0);
    c.harness.memo_misses = harness.value("memo_misses", 0);
    if (harness.contains("received_ns") && harness.contains("replied_ns")) {
        c.to_worker_s = harness.value("received_ns", 0.0) * 1e-9 - sent;
        c.to_runner_s = now - harness.value("replied_ns", 0.0) * 1e-9;
    }
    return c;
}

}  // namespace glassay::runner
