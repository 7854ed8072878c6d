// pair_bins.cpp: see pair_bins.h.
#include "vap/pair_bins.h"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <limits>

namespace seamless::vap {
namespace {

// b's cell: the top bits of its exponent and mantissa, 2^kMantissaBits cells an octave from 2^-kOctaves up
// (so the cells follow squared distances, which crowd near 0); cell 0 is everything below, and the last
// cell everything from 1 (b <= 1 but for rounding).
constexpr int kMantissaBits = 10;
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

// The pairs' bins: g = the number of group l's values <= b (the global bin), from the group's table of
// cells (the values below the cell's least b) and a step up over the values in b's cell below b; then the
// row's bin of g, and the two sums of copy j % Copies of that bin.
template <int Copies>
void add_pairs(const double* b, const double* inverse, const int32_t* group, int count, int skip, const double* thresholds,
               const uint16_t* cells, const uint16_t* row_bin, double* sums, int32_t* zeros, int bins, int row_bins) {
    for (int j = 0; j < count; ++j) {
        if (j == skip) continue;
        const double bj = b[j];
        const int l = group[j];
        if (!(bj > 0)) {
            ++zeros[l];
            continue;
        }
        const double* t = thresholds + static_cast<size_t>(l) * bins;
        int g = cells[static_cast<size_t>(l) * PairBins::kCells + cell_of(bj)];
        while (t[g] <= bj) ++g;  // t[bins - 1] is +inf
        const int q = row_bin[static_cast<size_t>(l) * bins + g];
        double* at = sums + ((static_cast<size_t>(l) * row_bins + q) * Copies + (j % Copies)) * 2;
        at[0] += bj;
        at[1] += inverse[j];
    }
}

}  // namespace

bool PairBins::pays(int corners, int width, int pairs) {
    // In units of one plain term: a binned pair costs about three (a division, the lookups, two additions); a
    // row's own bins cost about a third of one a global bin, and its prefix sums read every copy of its bins.
    const double saved = static_cast<double>(pairs) * (width - 3);
    const double row_cost = corners * ((corners + 1.0) / 3 + kCopies * (width + 1.0) + width);
    return saved > 4 * row_cost;
}

size_t PairBins::bytes(int corners, int width) {
    const size_t n = static_cast<size_t>(corners), bins = n + 1, w = static_cast<size_t>(width);
    return n * n * (sizeof(double) + sizeof(int32_t))                          // values_, rank_
           + n * bins * (sizeof(double) + sizeof(uint16_t))                     // thresholds_, row_bin_
           + n * (kCells * sizeof(uint16_t) + sizeof(int32_t))                  // cells_, zeros_
           + n * w * sizeof(uint16_t) + w * sizeof(int32_t)                     // slot_bin_, slots_
           + n * (w + 1) * kCopies * 2 * sizeof(double) + 2 * (w + 2) * sizeof(double);  // sums_, below_, above_
}

void PairBins::prepare(const double* corner_pairs, int corners, int width) {
    corners_ = corners, width_ = 0, row_bins_ = width + 1;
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
    slots_.clear();
    row_bin_.assign(n * bins_, 0);
    slot_bin_.assign(n * width, 0);
    sums_.assign(n * row_bins_ * kCopies * 2, 0.0);
    zeros_.assign(n, 0);
    below_.resize(row_bins_);
    above_.resize(row_bins_ + 1);
}

void PairBins::begin_row(const int32_t* slot, int width) {
    assert(width + 1 <= row_bins_);
    if (width == width_ && std::equal(slot, slot + width, slots_.begin())) return;  // the last row's bins
    width_ = width;
    slots_.assign(slot, slot + width);
    const size_t n = static_cast<size_t>(corners_);
    present_.resize(bins_);
    for (size_t l = 0; l < n; ++l) {
        // Global bin g's row bin: how many of the row's slot values (their global ranks) are below g.
        std::fill(present_.begin(), present_.end(), 0);
        for (int s = 0; s < width; ++s)
            if (const int rank = rank_[l * n + slot[s]]; rank >= 0) present_[rank] = 1;
        uint16_t* row_bin = &row_bin_[l * bins_];
        uint16_t count = 0;
        for (int g = 0; g < bins_; ++g) {
            row_bin[g] = count;
            count = static_cast<uint16_t>(count + present_[g]);
        }
        // b < a(slot, l) exactly when b's row bin is at most the row bin of a's global rank.
        for (int s = 0; s < width; ++s) {
            const int rank = rank_[l * n + slot[s]];
            slot_bin_[l * width + s] = rank >= 0 ? row_bin[rank] : kNoBin;
        }
    }
}

void PairBins::add(const double* b, const double* inverse, const int32_t* group, int count, int skip) {
    add_pairs<kCopies>(b, inverse, group, count, skip, thresholds_.data(), cells_.data(), row_bin_.data(), sums_.data(),
                       zeros_.data(), bins_, row_bins_);
}

void PairBins::finish(const int32_t* group_size, double* sums) {
    const size_t n = static_cast<size_t>(corners_);
    const int row_bins = width_ + 1;  // the row's bins in use: 0 .. its slots' count
    for (size_t l = 0; l < n; ++l) {
        if (group_size[l] == 0) continue;
        double* cells = &sums_[l * row_bins_ * kCopies * 2];
        double running = 0;
        for (int q = 0; q < row_bins; ++q) {
            for (int c = 0; c < kCopies; ++c) running += cells[(q * kCopies + c) * 2];
            below_[q] = running;  // sum of b over row bins 0 .. q
        }
        running = 0;
        above_[row_bins] = 0;
        for (int q = row_bins; q-- > 0;) {
            for (int c = 0; c < kCopies; ++c) running += cells[(q * kCopies + c) * 2 + 1];
            above_[q] = running;  // sum of 1/b over row bins q ..
        }
        std::fill(cells, cells + static_cast<size_t>(row_bins) * kCopies * 2, 0.0);
        const double size = group_size[l];
        for (int s = 0; s < width_; ++s) {
            const int bin = slot_bin_[l * width_ + s];
            if (bin == kNoBin) {
                sums[s] += size - zeros_[l];  // h(0, b) = 1 for b > 0, h(0, 0) = 0
                continue;
            }
            const double a = values_[l * n + slots_[s]];
            sums[s] += size - below_[bin] / a - a * above_[bin + 1];
        }
        zeros_[l] = 0;
    }
}

}  // namespace seamless::vap
