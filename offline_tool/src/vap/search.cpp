// search.cpp: stop reasons and the search clock.
#include "vap/search.h"

namespace seamless::vap {

const char* stop_reason_name(StopReason reason) {
    switch (reason) {
        case StopReason::Constructed: return "constructed";
        case StopReason::LocalOptimum: return "local_optimum";
        case StopReason::ScheduleEnd: return "schedule_end";
        case StopReason::NoImprovement: return "no_improvement";
        case StopReason::IterationLimit: return "iteration_limit";
        case StopReason::TimeLimit: return "time_limit";
        case StopReason::Interrupted: return "interrupted";
    }
    return "unknown";
}

SearchClock::SearchClock(const SearchLimits& limits)
    : limits_(limits), start_(std::chrono::steady_clock::now()), last_report_(start_) {}

double SearchClock::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool SearchClock::should_stop(uint64_t iterations, StopReason* reason) {
    if (limits_.interrupt && limits_.interrupt->load(std::memory_order_relaxed)) {
        *reason = StopReason::Interrupted;
        return true;
    }
    if (limits_.iteration_limit && iterations >= limits_.iteration_limit) {
        *reason = StopReason::IterationLimit;
        return true;
    }
    if ((limits_.time_limit_seconds > 0 && elapsed() >= limits_.time_limit_seconds) ||
        (limits_.deadline != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() >= limits_.deadline)) {
        *reason = StopReason::TimeLimit;
        return true;
    }
    return false;
}

void SearchClock::report(double best_f, double iou) {
    if (!limits_.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report_ < std::chrono::milliseconds(100)) return;
    last_report_ = now;
    limits_.progress(elapsed(), best_f, iou);
}

}  // namespace seamless::vap
