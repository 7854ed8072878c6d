// pair_bins.cpp: see pair_bins.h.
#include "vap/pair_bins.h"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <limits>

namespace seamless::vap {
namespace {

// b's cell: the top bits of its exponent and mantissa, kCellsPerOctave to an octave from 2^-kOctaves up
// (so the cells follow squared distances, which crowd near 0); cell 0 is everything below, and the last
// cell everything from 1 (b <= 1 but for rounding).
constexpr int kMantissaBits = 6;
constexpr int kOctaves = 24;
static_assert(PairBins::kCells == (kOctaves << kMantissaBits) + 2, "one cell below the octaves, one from 1");
constexpr uint64_t kFirstOctave = uint64_t(1023 - kOctaves) << kMantissaBits;  // 2^-kOctaves's top bits

inline int cell_of(double b) {
    uint64_t bits;
    std::memcpy(&bits, &b, sizeof bits);
    const int64_t raw = static_cast<int64_t>(bits >> (52 - kMantissaBits)) - static_cast<int64_t>(kFirstOctave);
    return static_cast<int>(std::clamp<int64_t>(raw + 1, 0, PairBins::kCells - 1));
}
// The least b of cell c > 0.
double cell_edge(int cell) {
    const uint64_t bits = (kFirstOctave + static_cast<uint64_t>(cell - 1)) << (52 - kMantissaBits);
    double edge;
    std::memcpy(&edge, &bits, sizeof edge);
    return edge;
}

// The pairs' bins: r = the number of group l's thresholds <= b, from the group's table of cells (the values
// below the cell's least b) and a step up over the thresholds in b's cell below b, then the two sums of copy
// j % Copies of bin r.
template <int Copies>
void add_pairs(const double* b, const double* inverse, const int32_t* group, int count, int skip, const double* thresholds,
               const uint16_t* cells, double* sums, int32_t* zeros, int bins) {
    for (int j = 0; j < count; ++j) {
        if (j == skip) continue;
        const double bj = b[j];
        const int l = group[j];
        if (!(bj > 0)) {
            ++zeros[l];
            continue;
        }
        const double* t = thresholds + static_cast<size_t>(l) * bins;
        int r = cells[static_cast<size_t>(l) * PairBins::kCells + cell_of(bj)];
        while (t[r] <= bj) ++r;  // t[bins - 1] is +inf
        double* at = sums + ((static_cast<size_t>(l) * bins + r) * Copies + (j % Copies)) * 2;
        at[0] += bj;
        at[1] += inverse[j];
    }
}

}  // namespace

bool PairBins::pays(int corners, int width, int pairs) {
    // A binned pair costs about three plain terms (a division, the lookup, two additions); a row's prefix
    // sums read every copy of every bin.
    const double saved = static_cast<double>(pairs) * (width - 3);
    const double row_cost = 4.0 * corners * (kCopies * (corners + 1.0) + width);
    return saved > row_cost;
}

size_t PairBins::bytes(int corners) {
    const size_t n = static_cast<size_t>(corners), bins = n + 1;
    return n * n * (sizeof(double) + sizeof(int32_t))            // values_, rank_
           + n * bins * (sizeof(double) + kCopies * 2 * sizeof(double))  // thresholds_, sums_
           + n * (kCells * sizeof(uint16_t) + sizeof(int32_t))   // cells_, zeros_
           + 2 * bins * sizeof(double);                          // below_, above_
}

void PairBins::prepare(const double* corner_pairs, int corners) {
    corners_ = corners;
    const size_t n = static_cast<size_t>(corners);
    values_.assign(corner_pairs, corner_pairs + n * n);
    std::vector<std::vector<double>> distinct(n);
    size_t most = 0;
    for (size_t l = 0; l < n; ++l) {
        std::vector<double>& values = distinct[l];
        for (size_t c = 0; c < n; ++c) {
            const double a = values_[l * n + c];
            assert(a >= 0 && a < std::numeric_limits<double>::infinity());
            if (a > 0) values.push_back(a);
        }
        std::sort(values.begin(), values.end());
        values.erase(std::unique(values.begin(), values.end()), values.end());
        most = std::max(most, values.size());
    }
    bins_ = static_cast<int>(most) + 1;
    thresholds_.assign(n * bins_, std::numeric_limits<double>::infinity());
    rank_.resize(n * n);
    cells_.assign(n * kCells, 0);
    for (size_t l = 0; l < n; ++l) {
        const std::vector<double>& values = distinct[l];
        std::copy(values.begin(), values.end(), thresholds_.begin() + l * bins_);
        for (size_t c = 0; c < n; ++c) {
            const double a = values_[l * n + c];
            rank_[l * n + c] = a > 0 ? static_cast<int32_t>(std::lower_bound(values.begin(), values.end(), a) - values.begin()) : -1;
        }
        // Cell c counts the values below its least b (none for cell 0).
        size_t below = 0;
        for (int cell = 1; cell < kCells; ++cell) {
            const double edge = cell_edge(cell);
            while (below < values.size() && values[below] < edge) ++below;
            cells_[l * kCells + cell] = static_cast<uint16_t>(below);
        }
    }
    sums_.assign(n * bins_ * kCopies * 2, 0.0);
    zeros_.assign(n, 0);
    below_.resize(bins_);
    above_.resize(bins_ + 1);
}

void PairBins::add(const double* b, const double* inverse, const int32_t* group, int count, int skip) {
    add_pairs<kCopies>(b, inverse, group, count, skip, thresholds_.data(), cells_.data(), sums_.data(), zeros_.data(), bins_);
}

void PairBins::finish(const int32_t* slot, int width, const int32_t* group_size, double* sums) {
    const size_t n = static_cast<size_t>(corners_);
    for (size_t l = 0; l < n; ++l) {
        if (group_size[l] == 0) continue;
        const double* cells = &sums_[l * bins_ * kCopies * 2];
        double running = 0;
        for (int r = 0; r < bins_; ++r) {
            for (int c = 0; c < kCopies; ++c) running += cells[(r * kCopies + c) * 2];
            below_[r] = running;  // sum of b over bins 0 .. r
        }
        running = 0;
        above_[bins_] = 0;
        for (int r = bins_; r-- > 0;) {
            for (int c = 0; c < kCopies; ++c) running += cells[(r * kCopies + c) * 2 + 1];
            above_[r] = running;  // sum of 1/b over bins r ..
        }
        const double size = group_size[l];
        for (int s = 0; s < width; ++s) {
            const size_t at = l * n + slot[s];
            const int rank = rank_[at];
            if (rank < 0) {
                sums[s] += size - zeros_[l];  // h(0, b) = 1 for b > 0, h(0, 0) = 0
                continue;
            }
            // Bin r holds thresholds[r - 1] <= b < thresholds[r]: those below a are the bins up to its rank.
            const double a = values_[at];
            sums[s] += size - below_[rank] / a - a * above_[rank + 1];
        }
    }
    std::fill(sums_.begin(), sums_.end(), 0.0);
    std::fill(zeros_.begin(), zeros_.end(), 0);
}

}  // namespace seamless::vap
