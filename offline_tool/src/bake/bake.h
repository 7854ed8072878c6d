// bake.h: one bake, end to end: image + OBJ -> corners -> VAP searches -> .seam (+ report). The CLI
// (bake_main.cpp) parses options into BakeOptions and maps the exceptions to exit codes.
#pragma once

#include "bake/memory_budget.h"
#include "io/image_corners.h"
#include "vap/algorithms.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace seamless::bake {

struct BakeOptions {
    std::string image_path, mesh_path, output_path;
    std::string report_path;       // empty: no report
    std::string corners_path;      // empty: detect
    std::string preview_path;      // empty: no preview; else a PNG contact sheet of frames t = 0..1
    int preview_frames = 8;
    int preview_size = 192;        // pixels per (square) frame
    CornerOptions corners;
    vap::InstanceOptions instance;
    std::vector<std::string> algorithms{"greedy", "ls-best"};  // run in this order; each starts from greedy
    vap::EvaluatorKind evaluator = vap::EvaluatorKind::GainTable;  // Full: --eval full
    int threads = 0;               // 0: all cores
    double time_limit_seconds = 0; // per algorithm; 0: none
    uint64_t iteration_limit = 0;
    uint64_t seed = 1;
    vap::AnnealingOptions annealing;
    vap::IteratedLocalSearchOptions ils;
    bool embed_image = false;
    bool quantize = false;
    MemoryLimits limits;           // --max-image-pixels, --max-table-memory
    const std::atomic<bool>* interrupt = nullptr;
    // Progress: algorithm, seconds elapsed, the time limit (0: none), best f.
    std::function<void(const std::string&, double, double, double)> progress;
};

struct BakeOutcome {
    std::vector<vap::SearchResult> results;
    size_t best = 0;            // index into results
    bool interrupted = false;   // a search was interrupted; the best found so far was written
    int vertex_count = 0, triangle_count = 0, corner_count = 0;
    int image_width = 0, image_height = 0;
};

// The algorithm names --algo takes, in the order `all` runs them.
const std::vector<std::string>& algorithm_names();

// Throws InputError (bad input: exit 1), OutputError (exit 3); anything else is a bug (exit 4) or, for
// std::bad_alloc, the machine lacking the memory predict_bake_memory() asks for (exit 5). Writes the
// outputs atomically, all or none.
BakeOutcome bake(const BakeOptions& options);

}  // namespace seamless::bake
