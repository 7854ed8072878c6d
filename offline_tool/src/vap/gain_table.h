// gain_table.h: the gain-table evaluator (see evaluator.h). Memory: m x k doubles twice, and with f3 the cached
// pixel changes (docs/errors.md, "Memory").
#pragma once

#include "vap/evaluator.h"

#include <cstddef>

namespace seamless::vap {

// With candidate lists the build lays each row's corner pairs out by corner, (n + 1)(k + 1) doubles a
// thread, when that is at most this many (2 MiB); above, it reads them pair by pair.
constexpr size_t kGainTableBuildRunsMax = size_t(1) << 18;
// A binned build (pair_bins.h) computes this many pairs' b and 1 / b at a time, in each thread's buffers.
constexpr int kGainTableBinnedBlock = 1024;
// Each pricing thread keeps this many prepared fans (Coverage::Pricer).
constexpr int kPricersPerThread = 8;

// pool may be NULL (single-threaded). Building the table costs O(m^2) pairs (build_rows), split over the
// pool's threads.
// Null when `stop` (optional) returns true during the build (make_evaluator).
std::unique_ptr<Evaluator> make_gain_table_evaluator(const Instance& instance, Assignment start, ThreadPool* pool,
                                                     const std::function<bool()>* stop);

}  // namespace seamless::vap
