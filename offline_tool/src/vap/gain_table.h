// gain_table.h: the gain-table evaluator (see evaluator.h). Memory: m * n doubles.
#pragma once

#include "vap/evaluator.h"

namespace seamless::vap {

// pool may be NULL (single-threaded). Building the table costs O(m^2 n), split over the pool's threads.
// Null when `stop` (optional) returns true during the build (make_evaluator).
std::unique_ptr<Evaluator> make_gain_table_evaluator(const Instance& instance, Assignment start, ThreadPool* pool,
                                                     const std::function<bool()>* stop);

}  // namespace seamless::vap
