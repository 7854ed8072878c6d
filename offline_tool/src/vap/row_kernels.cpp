// row_kernels.cpp: see row_kernels.h. No FMA is enabled in any clone, so no multiply-add is contracted.
#include "vap/row_kernels.h"

#include "vap/instance.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace seamless::vap {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(__SANITIZE_ADDRESS__)
#define SEAMLESS_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SEAMLESS_VECTOR_CLONES
#endif

namespace {

// The lowest of values[0 .. k): four running minima (a min is exact, so the order does not matter), in
// GCC/clang vector types; inlined into each kernel's clone.
inline double lowest_of(const double* __restrict values, int k) {
    typedef double Lanes __attribute__((vector_size(32)));
    const double inf = std::numeric_limits<double>::infinity();
    Lanes low = {inf, inf, inf, inf};
    int s = 0;
    for (; s + 4 <= k; s += 4) {
        Lanes v;
        std::memcpy(&v, values + s, sizeof v);
        low = v < low ? v : low;
    }
    double result = std::min(std::min(low[0], low[1]), std::min(low[2], low[3]));
    for (; s < k; ++s) result = std::min(result, values[s]);
    return result;
}

}  // namespace

SEAMLESS_VECTOR_CLONES
void add_pair_terms(double* __restrict row, const double* __restrict a, double b, int n) {
    for (int c = 0; c < n; ++c) row[c] += pair_term(a[c], b);
}

SEAMLESS_VECTOR_CLONES
double add_pair_changes(double* __restrict row, double* __restrict change, const double* __restrict a_new,
                        const double* __restrict a_old, double b, int n) {
    if (!change) {
        for (int c = 0; c < n; ++c) row[c] += pair_term(a_new[c], b) - pair_term(a_old[c], b);
        return 0;
    }
    for (int c = 0; c < n; ++c) {
        change[c] = pair_term(a_new[c], b) - pair_term(a_old[c], b);
        row[c] += change[c];
    }
    return lowest_of(change, n);
}

SEAMLESS_VECTOR_CLONES
double add_pair_changes_at(double* __restrict row, double* __restrict change, const int32_t* __restrict cand,
                           const double* __restrict a_new, const double* __restrict a_old, double b, int k) {
    if (!change) {
        for (int s = 0; s < k; ++s) row[s] += pair_term(a_new[cand[s]], b) - pair_term(a_old[cand[s]], b);
        return 0;
    }
    for (int s = 0; s < k; ++s) {
        change[s] = pair_term(a_new[cand[s]], b) - pair_term(a_old[cand[s]], b);
        row[s] += change[s];
    }
    return lowest_of(change, k);
}

SEAMLESS_VECTOR_CLONES
void move_deltas(const RowDeltas& row, double* __restrict delta, int k) {
    const double* __restrict table_row = row.table_row;
    const double* __restrict snap = row.snap;
    const double* __restrict radius = row.radius;
    const int32_t* __restrict cand = row.cand;
    const double radius_left = row.radius_left, snap_rest = row.snap_rest, pair_here = row.pair_here;
    const double pair_weight = row.pair_weight, snap_weight = row.snap_weight, current_snap = row.current_snap;
    // As Evaluator::snap_part_after: r = max(R without i's corner, the new corner's radius), 0 when r is 0.
    const auto one = [&](int s, double corner_radius) {
        const double r = radius_left > corner_radius ? radius_left : corner_radius;
        const double share = (snap_rest + snap[s]) / (r > 0 ? r : 1.0);
        const double snap_part = r > 0 ? snap_weight * share : 0.0;
        return pair_weight * (table_row[s] - pair_here) + snap_part - current_snap;
    };
    if (cand) {
        for (int s = 0; s < k; ++s) delta[s] = one(s, radius[cand[s]]);
    } else {
        for (int s = 0; s < k; ++s) delta[s] = one(s, radius[s]);
    }
}

SEAMLESS_VECTOR_CLONES
void fidelity_floors(const double* __restrict delta, const double* __restrict gain, const double* __restrict background,
                     const RowFloors& row, double* __restrict floor, int k) {
    const double w3 = row.w3, current = row.current, intersection = row.intersection, union_left = row.union_left;
    const double guard = row.guard, excess = row.excess;
    for (int s = 0; s < k; ++s) {
        const double union_size = union_left + background[s];
        const double f3 = union_size > 0 ? 1.0 - (intersection + gain[s]) / (union_size > 0 ? union_size : 1.0) : 0.0;
        const double short_of = excess - gain[s];
        floor[s] = delta[s] + w3 * (f3 + guard * (short_of > 0 ? short_of : 0.0) - current);
    }
}

SEAMLESS_VECTOR_CLONES
double sum_pair_terms(const double* __restrict a_row, const int32_t* __restrict corner, const double* __restrict b, int count) {
    double lanes[4] = {0, 0, 0, 0};
    int j = 0;
    for (; j + 4 <= count; j += 4)
        for (int lane = 0; lane < 4; ++lane) lanes[lane] += pair_term(a_row[corner[j + lane]], b[j + lane]);
    for (int lane = 0; j < count; ++j, ++lane) lanes[lane] += pair_term(a_row[corner[j]], b[j]);
    return (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
}

SEAMLESS_VECTOR_CLONES
void inverses(const double* __restrict b, double* __restrict inverse, int count) {
    for (int j = 0; j < count; ++j) inverse[j] = 1.0 / b[j];
}

SEAMLESS_VECTOR_CLONES
double lowest(const double* __restrict values, int k) { return lowest_of(values, k); }

}  // namespace seamless::vap
