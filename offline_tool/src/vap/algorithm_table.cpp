// algorithm_table.cpp: see algorithm_table.h.
#include "vap/algorithm_table.h"

#include <cassert>

namespace seamless::vap {

const std::vector<AlgorithmEntry>& algorithm_table() {
    static const std::vector<AlgorithmEntry> table{
        {AlgorithmId::Greedy, "greedy", "each vertex to its nearest corner (the start of every search)", false,
         [](const Instance& instance, const Assignment&, const SearchContext& context, const AlgorithmOptions&) {
             return run_greedy(instance, context.pool);
         }},
        {AlgorithmId::LsFirst, "ls-first", "local search, first improvement", true,
         [](const Instance& instance, const Assignment& start, const SearchContext& context, const AlgorithmOptions&) {
             return local_search_first(instance, start, context);
         }},
        {AlgorithmId::LsBest, "ls-best", "local search, best improvement", true,
         [](const Instance& instance, const Assignment& start, const SearchContext& context, const AlgorithmOptions&) {
             return local_search_best(instance, start, context);
         }},
        {AlgorithmId::Sa, "sa", "simulated annealing (Lundy-Mees schedule)", true,
         [](const Instance& instance, const Assignment& start, const SearchContext& context, const AlgorithmOptions& o) {
             return simulated_annealing(instance, start, context, o.annealing);
         }},
        {AlgorithmId::Ils, "ils", "iterated local search", true,
         [](const Instance& instance, const Assignment& start, const SearchContext& context, const AlgorithmOptions& o) {
             return iterated_local_search(instance, start, context, o.ils);
         }},
    };
    return table;
}

const AlgorithmEntry* find_algorithm(const std::string& name) {
    for (const AlgorithmEntry& entry : algorithm_table())
        if (name == entry.name) return &entry;
    return nullptr;
}

const char* algorithm_name(AlgorithmId id) {
    for (const AlgorithmEntry& entry : algorithm_table())
        if (entry.id == id) return entry.name;
    assert(false && "every AlgorithmId has a table entry");
    return "";
}

std::vector<std::string> default_algorithm_names() {
    return {algorithm_name(AlgorithmId::Greedy), algorithm_name(AlgorithmId::LsBest)};
}

}  // namespace seamless::vap
