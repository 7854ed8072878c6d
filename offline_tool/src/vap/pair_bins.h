// pair_bins.h: many sums of the thesis' pair term h (instance.h, pair_term) over one vertex's pairs at once,
// for the gain table's build (gain_table.cpp; docs/vap.md, "The table and its build").
//
// A row of the table needs, for each of its slots (corners c), sum_j h(a(c, A_j), b_j) over the other
// vertices j. Group the j by their corner l. For a > 0, h(a, b) = 1 - b/a when b < a and 1 - a/b when
// b >= a, so
//     sum_{j in l} h(a, b_j) = N_l - (1/a) sum_{b_j < a} b_j - a sum_{b_j >= a, b_j > 0} 1/b_j
// (b_j = 0 gives h = 1), and for a = 0 the sum is the number of b_j > 0. Binning each b_j among the
// distinct values a(c, l) over every corner c (a table lookup), then among the row's own slot values (a
// second lookup), and keeping two sums a bin (b and 1/b) gives every slot's sum from prefix sums over the
// row's bins: one division a pair instead of one a slot. A row's sums do not depend
// on the order rows are built in or on the thread, but they are not bit for bit pair_term's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace seamless::vap {

class PairBins {
public:
    // The corners' values a(c, l) = corner_pairs[l * corners + c], each >= 0 and finite, for rows of at most
    // `width` slots. Clears the bins.
    void prepare(const double* corner_pairs, int corners, int width);
    // Whether binning pays over `width` plain terms a pair, for rows of `pairs` pairs over `corners` corners:
    // a row's prefix sums read every bin, O(corners^2).
    static bool pays(int corners, int width, int pairs);
    // The row's slots (its corners; width of them, at most the width given to prepare()), before its pairs.
    void begin_row(const int32_t* slot, int width);
    // What prepare() allocates for `corners` corners and rows of `width` slots (an upper bound).
    static size_t bytes(int corners, int width);

    // Adds pairs j = 0 .. count-1 but `skip` (b[j] = b_j >= 0, inverse[j] = 1 / b[j], group[j] = its corner).
    void add(const double* b, const double* inverse, const int32_t* group, int count, int skip);
    // sums[s] += sum over the groups l of sum_{j added to l} h(a(slot[s], l), b_j) for the row's slots, given
    // each group's pair count (group_size[l]); then the bins are cleared for the next row.
    void finish(const int32_t* group_size, double* sums);

    // A group's lookup table of b's bin has this many cells (pair_bins.cpp, cell_of).
    static constexpr int kCells = (24 << 10) + 2;

private:
    static constexpr int kCopies = 4;  // pair j adds to copy j % 4: four independent chains of additions
    static constexpr uint16_t kNoBin = 0xffff;  // slot_bin_ of a slot whose value is 0
    int corners_ = 0, bins_ = 0;       // bins_: one more than the most distinct values a group has
    int width_ = 0, row_bins_ = 0;     // the row's slots; row_bins_: one more than the most slots
    std::vector<double> values_;       // corners x corners: a(c, l) at [l * corners + c]
    std::vector<double> thresholds_;   // corners x bins_: group l's distinct values > 0, ascending, then +inf
    std::vector<uint16_t> cells_;      // corners x kCells: no more than the global bin of any b in the cell
    std::vector<int32_t> rank_;        // corners x corners: a(c, l)'s index in group l's thresholds, -1 for 0
    std::vector<int32_t> slots_;       // the row's slots
    std::vector<uint16_t> row_bin_;    // corners x bins_: a global bin's row bin (how many slot values are below)
    std::vector<uint16_t> slot_bin_;   // corners x width: the row bin below which b < a(slot, l)
    std::vector<double> sums_;         // corners x row_bins_ x kCopies x 2: sum b and sum 1/b of the bin's pairs
    std::vector<int32_t> zeros_;       // corners: pairs with b = 0
    std::vector<double> below_, above_;  // finish's prefix sums of b and suffix sums of 1/b over a group's bins
    std::vector<uint8_t> present_;       // begin_row's: which global bins hold one of the row's values
};

}  // namespace seamless::vap
