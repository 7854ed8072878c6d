// report.cpp: the report as nlohmann-json; doubles are written with 17 significant digits (exact).
#include "bake/report.h"

#include <nlohmann/json.hpp>

#include <optional>

namespace seamless::bake {
namespace {

constexpr size_t kReportedViewCandidates = 5;

// A view as the report gives it: R (rows: screen-right, screen-up, towards the viewer, in mesh coordinates),
// the direction towards the viewer, its angles and name in the mesh's convention.
nlohmann::json view_json(vap::MeshUp up, const vap::ViewRotation& view) {
    using nlohmann::json;
    json matrix = json::array();
    for (const auto& row : view.m) matrix.push_back({row[0], row[1], row[2]});
    const vap::ViewAngles angles = vap::view_angles(up, view);
    const std::string name = vap::view_name(up, view);
    return {{"matrix", matrix},
            {"direction", {view.m[2][0], view.m[2][1], view.m[2][2]}},
            {"azimuth", angles.azimuth},
            {"elevation", angles.elevation},
            {"roll", angles.roll},
            {"name", name.empty() ? json(nullptr) : json(name)},
            {"axis_aligned", vap::axis_aligned(view)},
            {"upright", vap::upright(up, view)}};
}

nlohmann::json inputs_json(const BakeOptions& options, const BakeOutcome& outcome) {
    using nlohmann::json;
    return {{"image", options.image_path},
            {"mesh", options.mesh_path},
            {"corners_file", options.corners_path.empty() ? json(nullptr) : json(options.corners_path)},
            {"image_width", outcome.image_width},
            {"image_height", outcome.image_height},
            {"vertex_count", outcome.vertex_count},
            {"triangle_count", outcome.triangle_count},
            {"corner_count", outcome.corner_count},
            {"welded_vertices", outcome.welded_vertices},
            {"unused_vertices", outcome.unused_vertices},
            {"line_art", outcome.line_art}};
}

nlohmann::json detector_json(const BakeOptions& options, const CornerDetection& detection) {
    using nlohmann::json;
    const bool from_file = !options.corners_path.empty();
    return {{"requested", from_file ? "file" : detector_name(options.corners.detector)},
            {"method", from_file ? "file" : detector_name(detection.method)},
            {"flat_share", detection.flat_share >= 0 ? json(detection.flat_share) : json(nullptr)},
            {"bound_by", from_file ? json(nullptr) : json(detection_limit_name(detection.bound_by))},
            {"candidates", from_file ? json(nullptr) : json(detection.candidates)},
            {"contour_vertices", detection.contour_vertices >= 0 ? json(detection.contour_vertices) : json(nullptr)},
            {"max_corners", options.corners.max_corners},
            {"quality", options.corners.quality},
            {"min_distance", options.corners.min_distance}};
}

nlohmann::json options_json(const BakeOptions& options, const vap::Instance& instance, const BakeOutcome& outcome) {
    using nlohmann::json;
    const bool from_up = options.view_mode == ViewMode::Up || options.view_mode == ViewMode::UpTrial;
    const std::optional<vap::UpAxis> legacy = from_up ? vap::legacy_axis_of(outcome.view) : std::nullopt;
    json view_trials = json::array();
    for (const ViewTrial& trial : outcome.view_trials)
        view_trials.push_back({{"up", vap::up_axis_name(trial.up)}, {"view_iou", trial.view_iou}, {"greedy_iou", trial.greedy_iou}});
    const bool meshopt = options.gltf_compression == GltfCompression::Meshopt;
    return {{"w1", instance.w1()},
            {"w2", instance.w2()},
            {"w3", options.instance.w3},
            {"flip_y", options.instance.flip_y},
            {"view", options.view_request},
            {"mesh_up", vap::mesh_up_name(options.mesh_up)},
            {"up", legacy ? json(vap::up_axis_name(*legacy)) : json(nullptr)},
            {"up_auto", options.view_mode == ViewMode::UpTrial ? json(view_trials) : json(nullptr)},
            {"coverage", {{"grid_width", instance.coverage() ? instance.coverage()->width() : 0},
                          {"grid_height", instance.coverage() ? instance.coverage()->height() : 0},
                          {"size", options.coverage_size}}},
            {"neighbourhood", {{"candidates", outcome.candidate_count},
                               {"complete", outcome.candidate_count == outcome.corner_count}}},
            {"layout", options.quantize ? "quantized" : options.compact ? "compact" : "raw"},
            {"position_bits", options.compact && !options.quantize ? json(options.position_bits) : json(nullptr)},
            {"gltf_compress", options.gltf_path.empty() ? json(nullptr) : json(meshopt ? "meshopt" : "none")},
            {"gltf_position_bits", !options.gltf_path.empty() && meshopt ? json(options.gltf_position_bits) : json(nullptr)},
            {"seed", options.seed},
            {"eval", options.evaluator == vap::EvaluatorKind::Full ? "full" : "incremental"},
            {"time_limit", options.time_limit_seconds},
            {"max_iterations", options.iteration_limit},
            {"detector", detector_json(options, outcome.detection)},
            {vap::algorithm_name(vap::AlgorithmId::Sa), {{"t0", options.annealing.t0}, {"tf", options.annealing.tf}, {"steps", options.annealing.steps}}},
            {vap::algorithm_name(vap::AlgorithmId::Ils), {{"patience", options.ils.patience}}},
            {"multilevel", !options.no_multilevel}};
}

// The chosen view, and with --view auto what the search found beside it.
nlohmann::json chosen_view_json(vap::MeshUp up, const BakeOutcome& outcome) {
    using nlohmann::json;
    json view = view_json(up, outcome.view);
    const ViewSearchOutcome& search = outcome.view_search;
    if (search.ranked.empty()) return view;
    view["score"] = search.ranked[search.chosen].score;
    json others = json::array();
    for (size_t k = 0; k < search.ranked.size() && others.size() < kReportedViewCandidates; ++k)
        if (k != search.chosen) {
            json candidate = view_json(up, search.ranked[k].view);
            candidate["score"] = search.ranked[k].score;
            others.push_back(candidate);
        }
    view["next_candidates"] = others;
    // The best of the views the preference favours (docs/vap.md, "The view search"), if any was ranked.
    for (const auto& [key, wanted] : {std::pair<const char*, bool vap::ViewCandidate::*>{"best_upright", &vap::ViewCandidate::upright},
                                      {"best_axis_aligned", &vap::ViewCandidate::axis_aligned}}) {
        view[key] = nullptr;
        for (const vap::ViewCandidate& c : search.ranked)
            if (c.*wanted) {
                view[key] = view_json(up, c.view);
                view[key]["score"] = c.score;
                break;
            }
    }
    view["tie_greedy_iou"] = search.tie_greedy_iou;
    view["views_scored"] = search.views_scored;
    view["seconds"] = search.seconds;
    json stages = json::object();
    for (size_t k = 0; k < search.stage_seconds.size(); ++k) stages[vap::ViewSearchResult::kStageNames[k]] = search.stage_seconds[k];  // docs/vap.md's stages
    view["stage_seconds"] = stages;
    return view;
}

nlohmann::json result_json(const vap::SearchResult& r, const FidelityMetrics& fidelity) {
    return {{"algorithm", r.algorithm},
            {"objective", r.value.f},
            {"f1", r.value.f1},
            {"f2", r.value.f2},
            {"f3", r.value.f3},
            {"f4", r.value.f4},
            {"searched", r.value.searched},
            {"iou", fidelity.iou},
            {"psnr", fidelity.psnr},
            {"flipped_triangles", fidelity.flipped_triangles},
            {"largest_corner_load", fidelity.largest_corner_load},
            {"neighbourhood", r.neighbourhood},
            {"seconds", r.seconds},
            {"iterations", r.iterations},
            {"moves_evaluated", r.moves_evaluated},
            {"stop_reason", vap::stop_reason_name(r.stop_reason)},
            {"assignment", r.assignment}};
}

}  // namespace

std::string report_json(const BakeOptions& options, const vap::Instance& instance, const BakeOutcome& outcome) {
    using nlohmann::json;
    json report;
    report["tool"] = {{"name", "seamless-bake"}, {"version", SEAMLESS_VERSION}};
    report["inputs"] = inputs_json(options, outcome);
    report["options"] = options_json(options, instance, outcome);
    json corners = json::array();
    for (int c = 0; c < instance.corner_count(); ++c) corners.push_back({instance.corner_x(c), instance.corner_y(c)});
    report["corners"] = corners;
    report["view"] = chosen_view_json(options.mesh_up, outcome);
    json results = json::array();
    for (size_t k = 0; k < outcome.results.size(); ++k) results.push_back(result_json(outcome.results[k], outcome.fidelity[k]));
    report["results"] = results;
    // The whole process's peak resident memory after the searches (getrusage), and docs/errors.md's prediction.
    report["memory"] = {{"peak_bytes", outcome.peak_bytes}, {"predicted_peak_bytes", outcome.predicted_peak_bytes}};
    const vap::SearchResult& best = outcome.results[outcome.best];
    report["best"] = {{"algorithm", best.algorithm},
                      {"objective", best.value.f},
                      {"searched", best.value.searched},
                      {"iou", outcome.fidelity[outcome.best].iou},
                      {"shape_iou", outcome.line_art ? json(outcome.shape_iou) : json(nullptr)},
                      {"index", outcome.best}};
    report["warnings"] = outcome.warnings;
    report["output"] = options.output_path;
    report["gltf"] = options.gltf_path.empty() ? json(nullptr) : json(options.gltf_path);
    report["interrupted"] = outcome.interrupted;
    return report.dump(2) + "\n";
}

}  // namespace seamless::bake
