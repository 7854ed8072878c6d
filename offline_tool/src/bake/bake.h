// bake.h: one bake, end to end: image + mesh (OBJ or glTF) -> corners -> VAP searches -> .seam (+ report,
// preview, glTF). The CLI
// (bake_main.cpp) parses options into BakeOptions and maps the exceptions to exit codes.
#pragma once

#include "bake/fidelity.h"
#include "bake/memory_budget.h"
#include "io/gltf_writer.h"
#include "corners/image_corners.h"
#include "seamless/seamless.h"
#include "vap/algorithm_table.h"
#include "vap/view_search.h"

#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace seamless::bake {

// The default weight of the fidelity term f3 (docs/vap.md; how it was chosen: docs/BENCHMARKS.md).
constexpr double kDefaultW3 = 0.5;
// The progress callback's best F and IoU while no search runs yet.
constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// How the view is chosen (docs/vap.md, "The view").
enum class ViewMode {
    Search,   // --view auto: search_views (view_search.h), the default
    Given,    // --view NAME or AZ,EL[,ROLL]: instance.view
    Up,       // --up z|y|x: instance.view, one of the legacy views; the outputs are those of the baker
              // before views were rotations (no glTF camera)
    UpTrial   // --up auto: the three --up views tried (ViewTrial), as before
};
// The near ties of --view auto whose greedy flat states are compared.
constexpr size_t kViewTiesTried = 3;

struct BakeOptions {
    std::string image_path, mesh_path, output_path;
    std::string report_path;       // empty: no report
    std::string corners_path;      // empty: detect
    std::string preview_path;      // empty: no preview; else a PNG contact sheet of frames t = 0..1
    int preview_frames = 8;
    int preview_size = 192;        // pixels per (square) frame
    CornerOptions corners;
    vap::InstanceOptions instance = default_instance_options();  // instance.view: the view when ViewMode::Given
    ViewMode view_mode = ViewMode::Search;
    vap::MeshUp mesh_up = vap::MeshUp::Y;  // the mesh's convention: named views, upright, the report's angles
    std::string view_request = "auto";     // what the user asked for (--view's or --up's value), for the report
    int coverage_size = kDefaultCoverageSize;
    std::vector<std::string> algorithms = vap::default_algorithm_names();  // run in this order; each starts from greedy
    vap::EvaluatorKind evaluator = vap::EvaluatorKind::GainTable;  // Full: --eval full
    int threads = 0;               // 0: all cores
    double time_limit_seconds = 0; // the whole bake (every phase; the algorithms share what is left); 0: none
    uint64_t iteration_limit = 0;
    uint64_t seed = 1;
    vap::AnnealingOptions annealing;
    vap::IteratedLocalSearchOptions ils;
    bool no_multilevel = false;    // ls-best without the multilevel start (docs/vap.md): from greedy at full resolution
    bool embed_image = false;
    bool quantize = false;         // --layout quantized (QPOS)
    bool compact = true;           // --layout compact, the default (docs/format.md, "The compact layout")
    int position_bits = 14;        // compact: the target grid's bits (make_compact)
    std::string gltf_path;         // empty: no glTF; else .glb, or .gltf with a .bin beside it
    seam_easing gltf_easing = seam_easing_linear();  // the glTF's weight animation
    std::string gltf_easing_name = "linear";
    double gltf_duration_seconds = 1.0;
    GltfCompression gltf_compression = GltfCompression::None;  // --gltf-compress (docs/gltf.md)
    int gltf_position_bits = kGltfDefaultPositionBits;         // --gltf-position-bits (gltf_quantized.h)
    MemoryLimits limits;           // --max-image-pixels, --max-table-memory
    const std::atomic<bool>* interrupt = nullptr;
    // Progress: algorithm or phase, seconds since the bake began, the time limit (0: none), best searched F
    // and IoU of the current state (both kNoValue while a phase runs before the searches).
    std::function<void(const std::string&, double, double, double, double)> progress;

    static vap::InstanceOptions default_instance_options() {
        vap::InstanceOptions o;
        o.w3 = kDefaultW3;
        return o;
    }
};

// A result "looks worse than greedy" when its IoU is below greedy's by more than this.
constexpr double kIouTolerance = 0.002;
// Below this IoU with the image's foreground the written flat state covers less than half of what the image
// shows and its union: the bake warns that t = 0 will not look like the image.
constexpr double kPoorCoverageIou = 0.5;

// --view auto's search as the report gives it.
struct ViewSearchOutcome {
    std::vector<vap::ViewCandidate> ranked;  // best score first
    std::vector<double> tie_greedy_iou;      // the near ties' greedy IoU, in ranked's order of them (empty: no tie)
    size_t chosen = 0;                       // index into ranked
    int views_scored = 0;
    double seconds = 0;  // silhouettes and near ties; not the chosen view's instance, which the bake builds anyway
    decltype(vap::ViewSearchResult::stage_seconds) stage_seconds{};
};

// One view axis tried by --up auto: the IoU with the image's foreground of the mesh seen along it
// (Instance::vertices_in_image) and of its greedy flat state. The higher view IoU wins, then the higher
// greedy IoU.
struct ViewTrial {
    vap::UpAxis up;
    double view_iou;
    double greedy_iou;
    bool better_than(const ViewTrial& other) const {
        return view_iou != other.view_iou ? view_iou > other.view_iou : greedy_iou > other.greedy_iou;
    }
};

struct BakeOutcome {
    std::vector<vap::SearchResult> results;
    std::vector<FidelityMetrics> fidelity;  // one per result
    bool line_art = false;   // the foreground is line art (silhouette_target): --view auto scores its filled shape
    double shape_iou = -1;   // line art: the written flat state's IoU with that filled shape (else -1); the
                             // poor-coverage warning reads it
    size_t best = 0;            // index into results: the lowest searched objective F
    vap::ViewRotation view;                 // the view used
    ViewSearchOutcome view_search;          // --view auto's search (ranked empty otherwise)
    std::vector<ViewTrial> view_trials;     // --up auto's trials, in the order tried (empty otherwise)
    int candidate_count = 0;                // k: corners a vertex may move to (corner_count: all)
    std::vector<std::string> warnings;      // for the summary: results that look worse than greedy, ...
    size_t up_index() const {               // the chosen trial in view_trials
        for (size_t k = 0; k < view_trials.size(); ++k)
            if (vap::legacy_view(view_trials[k].up) == view) return k;
        return 0;
    }
    bool interrupted = false;   // a search was interrupted; the best found so far was written
    int vertex_count = 0, triangle_count = 0, corner_count = 0;
    size_t welded_vertices = 0, unused_vertices = 0;  // glTF input (Mesh)
    int image_width = 0, image_height = 0;
    CornerDetection detection;  // what the detector did (method "file" in the report when --corners)
    uint64_t predicted_peak_bytes = 0;  // predict_bake_memory() before any large allocation
    uint64_t peak_bytes = 0;            // the process's peak resident memory once the searches are done
};

// The first output of `options` that would overwrite an input (the image, the mesh and `mesh_side_files`,
// the corners file) or another output, as a message ("--report a.seam would overwrite -o a.seam"); empty
// when none does. Paths are compared as files: through links, and by their normal form when they do not
// exist yet (made absolute first, so that `a.seam` and `./a.seam` agree); an output that is a device or FIFO
// is written through and conflicts with nothing. The CLI
// refuses such a command (exit 2); bake() checks it too, once it knows the side files.
std::string output_conflict(const BakeOptions& options, const std::vector<std::string>& mesh_side_files = {});

// Throws InputError (bad input: exit 1), OutputError (exit 3); anything else is a bug (exit 4) or, for
// std::bad_alloc, the machine lacking the memory predict_bake_memory() asks for (exit 5). Writes the
// outputs atomically, all or none: a failure on any leaves every old output as it was (commit_together).
BakeOutcome bake(const BakeOptions& options);

}  // namespace seamless::bake
