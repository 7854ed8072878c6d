// row_kernels.h: the gain table's inner loops over one row (gain_table.cpp), written so that the compiler
// vectorises them. Each entry gets exactly the arithmetic of the scalar expression it replaces, in the
// same order, so results are bit for bit the same whatever the vector width. On x86-64 each kernel is
// also compiled for AVX2 and picked at load time (GCC/clang target_clones; not under ASan); elsewhere it
// is plain C++. GCC or clang is needed either way: lowest() uses their vector types.
#pragma once

#include <cstdint>

namespace seamless::vap {

// row[c] += h(a[c], b) for c < n (h: pair_term, instance.h).
void add_pair_terms(double* row, const double* a, double b, int n);
// change[c] = h(a_new[c], b) - h(a_old[c], b) and row[c] += change[c] for c < n; returns the lowest
// change (lowest(change, n)), or 0 without a change buffer (change NULL: the row alone is updated).
double add_pair_changes(double* row, double* change, const double* a_new, const double* a_old, double b, int n);
// The same over the row's candidates: change[s] = h(a_new[cand[s]], b) - h(a_old[cand[s]], b), s < k.
double add_pair_changes_at(double* row, double* change, const int32_t* cand, const double* a_new, const double* a_old,
                           double b, int k);

// What a row's move deltas share (GainTableEvaluator::best_move; Evaluator::snap_part_after).
struct RowDeltas {
    const double* table_row;  // D[i][s]
    const double* snap;       // |v_i - g(cand[s])|^2
    const int32_t* cand;      // the row's candidates; NULL: the full neighbourhood (cand[s] = s)
    const double* radius;     // every corner's radius, by corner
    double radius_left;       // R without vertex i's corner
    double snap_rest;         // the f2 numerator without vertex i's term
    double pair_here;         // D[i][A_i]
    double pair_weight, snap_weight, current_snap;
};
// delta[s] = f's change when vertex i moves to cand[s], for s < k (delta() of the gain table, bit for bit).
void move_deltas(const RowDeltas& row, double* delta, int k);

// floor[s] = delta[s] + w3 (fidelity - current) for s < k, where fidelity is f3 + kCoverGuardWeight f4
// after a change of `gain[s]` in the intersection and `background[s]` less the row's uncover in the
// background (Coverage::fidelity_terms gives the rest): each move's change of F bounded below, up to
// rounding, for a scan to skip the moves that cannot win.
struct RowFloors {
    double w3, current;                            // w3, and f3 + kCoverGuardWeight f4 now
    double intersection, union_left, guard, excess;  // Coverage::FidelityTerms
};
void fidelity_floors(const double* delta, const double* gain, const double* background, const RowFloors& row,
                     double* floor, int k);

// sum_j h(a_row[corner[j]], b[j]) for j < count, added in four lanes (lane j % 4, then (0 + 1) + (2 + 3)),
// so the sum is the same whatever the vector width.
double sum_pair_terms(const double* a_row, const int32_t* corner, const double* b, int count);
// inverse[j] = 1 / b[j] for j < count (+inf for b[j] = 0).
void inverses(const double* b, double* inverse, int count);

// The lowest of values[0 .. k), +infinity when k is 0. Values must not be NaN.
double lowest(const double* values, int k);

}  // namespace seamless::vap
