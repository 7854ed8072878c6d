// algorithm_table.h: every algorithm's name and entry point, in one table. The CLI's --algo choices, the
// bake pipeline's dispatch, the benchmark and each SearchResult::algorithm (hence the report and the .seam
// META) read their names from here and nowhere else.
#pragma once

#include "vap/algorithms.h"

#include <string>
#include <vector>

namespace seamless::vap {

enum class AlgorithmId { Greedy, LsFirst, LsBest, Sa, Ils };

// The options of the algorithms that take any.
struct AlgorithmOptions {
    AnnealingOptions annealing;
    IteratedLocalSearchOptions ils;
};

struct AlgorithmEntry {
    AlgorithmId id;
    const char* name;     // as --algo takes it and SearchResult::algorithm reports it
    const char* summary;  // one line for --help
    bool searches;        // false for the greedy construction (it ignores `start`)
    SearchResult (*run)(const Instance& instance, const Assignment& start, const SearchContext& context,
                        const AlgorithmOptions& options);
};

// Every algorithm, in the order `--algo all` runs them.
const std::vector<AlgorithmEntry>& algorithm_table();

// The entry of `name`, or nullptr when no algorithm is called that.
const AlgorithmEntry* find_algorithm(const std::string& name);

const char* algorithm_name(AlgorithmId id);

// What a bake runs when no --algo is given.
std::vector<std::string> default_algorithm_names();

}  // namespace seamless::vap
