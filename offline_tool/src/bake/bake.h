// bake.h: one bake, end to end: image + OBJ -> corners -> VAP searches -> .seam (+ report). The CLI
// (bake_main.cpp) parses options into BakeOptions and maps the exceptions to exit codes.
#pragma once

#include "bake/fidelity.h"
#include "io/image_corners.h"
#include "vap/algorithm_table.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace seamless::bake {

// The default weight of the fidelity term f3 (docs/vap.md; how it was chosen: docs/BENCHMARKS.md).
constexpr double kDefaultW3 = 0.5;

struct BakeOptions {
    std::string image_path, mesh_path, output_path;
    std::string report_path;       // empty: no report
    std::string corners_path;      // empty: detect
    std::string preview_path;      // empty: no preview; else a PNG contact sheet of frames t = 0..1
    int preview_frames = 8;
    int preview_size = 192;        // pixels per (square) frame
    CornerOptions corners;
    vap::InstanceOptions instance = default_instance_options();
    bool auto_up = true;           // try the view axes z, y, x and keep the one whose greedy flat state covers best
    int coverage_size = kDefaultCoverageSize;
    std::vector<std::string> algorithms = vap::default_algorithm_names();  // run in this order; each starts from greedy
    vap::EvaluatorKind evaluator = vap::EvaluatorKind::GainTable;  // Full: --eval full
    int threads = 0;               // 0: all cores
    double time_limit_seconds = 0; // per algorithm; 0: none
    uint64_t iteration_limit = 0;
    uint64_t seed = 1;
    vap::AnnealingOptions annealing;
    vap::IteratedLocalSearchOptions ils;
    bool embed_image = false;
    bool quantize = false;
    const std::atomic<bool>* interrupt = nullptr;
    // Progress: algorithm, seconds elapsed, the time limit (0: none), best searched F, IoU of the current state.
    std::function<void(const std::string&, double, double, double, double)> progress;

    static vap::InstanceOptions default_instance_options() {
        vap::InstanceOptions o;
        o.w3 = kDefaultW3;
        return o;
    }
};

// A result "looks worse than greedy" when its IoU is below greedy's by more than this.
constexpr double kIouTolerance = 0.002;

// One view axis tried by --up auto, and how well its greedy flat state covers the image.
struct ViewTrial {
    vap::UpAxis up;
    double greedy_iou;
};

struct BakeOutcome {
    std::vector<vap::SearchResult> results;
    std::vector<FidelityMetrics> fidelity;  // one per result
    size_t best = 0;            // index into results: the lowest searched objective F
    vap::UpAxis up = vap::UpAxis::Z;        // the view axis used
    std::vector<ViewTrial> view_trials;     // --up auto's trials, in the order tried (empty: --up given)
    int candidate_count = 0;                // k: corners a vertex may move to (corner_count: all)
    std::vector<std::string> warnings;      // for the summary: results that look worse than greedy, ...
    size_t up_index() const {               // the chosen trial in view_trials
        for (size_t k = 0; k < view_trials.size(); ++k)
            if (view_trials[k].up == up) return k;
        return 0;
    }
    bool interrupted = false;   // a search was interrupted; the best found so far was written
    int vertex_count = 0, triangle_count = 0, corner_count = 0;
    int image_width = 0, image_height = 0;
    CornerDetection detection;  // what the detector did (method "file" in the report when --corners)
};

// Throws InputError (bad input: exit 1), OutputError (exit 3). Writes the outputs atomically, all or none.
BakeOutcome bake(const BakeOptions& options);

}  // namespace seamless::bake
