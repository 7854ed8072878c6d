// bake.cpp: the bake pipeline. Reads and checks every input before any search, and writes every output
// only at the end, each to a temporary file, then puts them in place together (commit_together), so a
// failed or interrupted bake changes nothing on disk, and a successful one leaves every output complete.
#include "bake/bake.h"

#include "bake/report.h"
#include "corners/image_tools.h"
#include "io/atomic_file.h"
#include "io/gltf_writer.h"
#include "io/seam_compact.h"
#include "io/input_error.h"
#include "io/mesh_input.h"
#include "io/seam_writer.h"
#include "vap/algorithm_table.h"
#include "seamless/seam_format.h"
#include "seamless/seamless.h"
#if SEAMLESS_HAVE_PREVIEW
#include "seamless_platform/preview.h"
#endif
#include "vap/thread_pool.h"

#include <meshoptimizer.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <vector>

namespace seamless::bake {

namespace {

uint64_t mesh_file_bytes(const std::string& path) {
    std::error_code error;
    const uintmax_t bytes = std::filesystem::file_size(path, error);
    return error ? 0 : static_cast<uint64_t>(bytes);
}

vap::SearchResult run_algorithm(const std::string& name, const vap::Instance& instance, const vap::Assignment& start,
                                const vap::SearchContext& context, const BakeOptions& options) {
    const vap::AlgorithmEntry* entry = vap::find_algorithm(name);
    if (!entry) throw std::invalid_argument("unknown algorithm '" + name + "'");
    return entry->run(instance, start, context, vap::AlgorithmOptions{options.annealing, options.ils});
}

SeamContents transition_contents(const BakeOptions& options, const vap::Instance& instance, const Mesh& mesh,
                                 const LoadedImage& image, const vap::SearchResult& best) {
    SeamContents c;
    const int m = instance.vertex_count();
    c.flat.reserve(static_cast<size_t>(m) * 3);
    c.uvs.reserve(static_cast<size_t>(m) * 2);
    for (int i = 0; i < m; ++i) {
        const int corner = best.assignment[i];
        const vap::Vec3 flat = instance.flat_corner_mesh(corner);
        c.flat.insert(c.flat.end(), {static_cast<float>(flat.x), static_cast<float>(flat.y), static_cast<float>(flat.z)});
        // Pixel centres sit at integer coordinates (OpenCV's convention), texel centres at (k + 0.5) / size.
        c.uvs.push_back(std::clamp(static_cast<float>((instance.corner_x(corner) + 0.5) / image.width), 0.0f, 1.0f));
        c.uvs.push_back(std::clamp(static_cast<float>((instance.corner_y(corner) + 0.5) / image.height), 0.0f, 1.0f));
        c.assignment.push_back(static_cast<uint32_t>(corner));
    }
    c.target.assign(mesh.positions.begin(), mesh.positions.end());
    c.indices = mesh.indices;
    c.corners.assign(instance.corners().begin(), instance.corners().end());
    if (options.embed_image) c.image = image.file_bytes;
    c.objective = best.value.f;
    c.f1 = best.value.f1;
    c.f2 = best.value.f2;
    c.w1 = instance.w1();
    c.w2 = instance.w2();
    c.seed = options.seed;
    c.image_width = static_cast<uint32_t>(image.width);
    c.image_height = static_cast<uint32_t>(image.height);
    c.flip_y = options.instance.flip_y;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) c.view[static_cast<size_t>(3 * r + k)] = instance.options().view.m[r][k];
    c.algorithm = best.algorithm;
    c.tool_version = SEAMLESS_VERSION;
    c.quantize = options.quantize;
    // The flat mapping (docs/format.md, FMAP): flat_corner_view's layout taken to mesh coordinates by R^T.
    const vap::ViewRotation& view = instance.options().view;
    const double flip = instance.options().flip_y ? -1.0 : 1.0;
    const vap::Vec3 origin = view.to_mesh({instance.layout_x(), instance.layout_y(), instance.flat_depth()});
    const vap::Vec3 x_axis = view.to_mesh({instance.layout_scale(), 0, 0});
    const vap::Vec3 y_axis = view.to_mesh({0, flip * instance.layout_scale(), 0});
    c.flat_map = FlatMap{origin.x, origin.y, origin.z, x_axis.x, x_axis.y, x_axis.z, y_axis.x, y_axis.y, y_axis.z};
    if (options.compact && !options.quantize) return make_compact(c, options.position_bits).contents;
    return c;
}

// The encoded transition as the runtime loads it; a file the runtime refuses is a bug of the baker's checks.
seam_asset* load_encoded(const std::vector<uint8_t>& seam) {
    seam_asset* asset = nullptr;
    seam_diagnostic diagnostic;
    if (seam_asset_load_memory(seam.data(), seam.size(), nullptr, &asset, &diagnostic) != SEAM_OK)
        throw std::logic_error(std::string("the encoded transition does not load: ") + diagnostic.message);
    return asset;
}

// Renders the contact sheet of the encoded transition through the runtime and the headless platform,
// exactly as a device would play it, with a strip under the frames that names the result and its figures,
// into PNG bytes.
std::vector<uint8_t> render_preview(const BakeOptions& options, const std::vector<uint8_t>& seam, const std::string& label) {
#if !SEAMLESS_HAVE_PREVIEW
    (void)seam, (void)label;
    throw OutputError(options.preview_path, "cannot render the preview: this baker was built without platform/ "
                                            "(SEAMLESS_BUILD_PLATFORM=OFF)");
#else
    seam_asset* asset = load_encoded(seam);
    platform::SheetOptions sheet;
    sheet.frames = options.preview_frames;
    sheet.frame.width = sheet.frame.height = options.preview_size;
    std::string error;
    std::vector<uint8_t> png;
    const bool ok = platform::render_contact_sheet_png(asset, sheet, &png, &error);
    seam_asset_free(asset);
    if (!ok) throw OutputError(options.preview_path, "cannot render the preview: " + error);
    std::vector<uint8_t> labelled = captioned_png(png, label);
    if (labelled.empty()) throw OutputError(options.preview_path, "cannot label the rendered preview");
    return labelled;
#endif
}

// Whether every triangle of the mesh has zero area (its corners on a line, up to 1e-12 of the angle's sine):
// then t = 1 draws nothing.
bool every_triangle_flat(const Mesh& mesh) {
    const auto at = [&](uint32_t v, int axis) { return static_cast<double>(mesh.positions[3 * static_cast<size_t>(v) + axis]); };
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        double e[2][3];
        for (int k = 0; k < 2; ++k)
            for (int a = 0; a < 3; ++a) e[k][a] = at(mesh.indices[t + 1 + k], a) - at(mesh.indices[t], a);
        const double cross[3] = {e[0][1] * e[1][2] - e[0][2] * e[1][1], e[0][2] * e[1][0] - e[0][0] * e[1][2],
                                 e[0][0] * e[1][1] - e[0][1] * e[1][0]};
        const double twice_area = std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
        const double sides = std::sqrt((e[0][0] * e[0][0] + e[0][1] * e[0][1] + e[0][2] * e[0][2]) *
                                       (e[1][0] * e[1][0] + e[1][1] * e[1][1] + e[1][2] * e[1][2]));
        if (twice_area > 1e-12 * sides) return false;
    }
    return true;
}

// What a user should know before trusting the output: vertices no face uses (an OBJ keeps them, as the
// thesis counts them), a mesh with no area, a written flat state that covers the image poorly, results
// that look worse than greedy's.
void add_warnings(const BakeOptions& options, const Mesh& mesh, BakeOutcome* outcome) {
    std::vector<char> used(mesh.vertex_count(), 0);
    for (uint32_t index : mesh.indices) used[index] = 1;
    const size_t faceless = static_cast<size_t>(std::count(used.begin(), used.end(), 0));
    if (faceless > 0)
        outcome->warnings.push_back(std::to_string(faceless) + " of the mesh's " + std::to_string(mesh.vertex_count()) +
                                    (faceless == 1 ? " vertices is" : " vertices are") +
                                    " used by no face: matched and written but drawn nowhere, and widening the mesh's box "
                                    "(the flat layout, R, the camera); remove them if they are strays");
    if (every_triangle_flat(mesh))
        outcome->warnings.push_back("every triangle of the mesh has zero area (its corners on a line): t = 1 draws nothing");
    // Line art's flat state is measured against the shape its strokes draw: a mesh spread over that shape
    // shows the strokes in its texture, and no mesh covers thin strokes alone.
    const double written = outcome->fidelity.empty() ? 1.0 : outcome->line_art ? outcome->shape_iou : outcome->fidelity[outcome->best].iou;
    if (written < kPoorCoverageIou) {
        char text[360];
        const std::string view = vap::view_description(options.mesh_up, outcome->view);
        std::snprintf(text, sizeof text,
                      "the written flat state covers the image poorly (IoU %.3f with %s): t = 0 will not look "
                      "like the image; the mesh seen from %s %s",
                      written, outcome->line_art ? "the shape its outline encloses" : "its foreground", view.c_str(),
                      options.view_mode == ViewMode::Search ? "was the view most like it (--view auto)"
                      : options.view_mode == ViewMode::UpTrial ? "was the view most like it of the three (--up auto)"
                                                               : "may not be the view that resembles it (try --view auto)");
        outcome->warnings.push_back(text);
    }
    const std::string greedy_name = vap::algorithm_name(vap::AlgorithmId::Greedy);
    const auto greedy = std::find_if(outcome->results.begin(), outcome->results.end(),
                                     [&](const vap::SearchResult& r) { return r.algorithm == greedy_name; });
    const double greedy_iou = greedy != outcome->results.end()
                                  ? outcome->fidelity[static_cast<size_t>(greedy - outcome->results.begin())].iou
                                  : outcome->view_trials.empty() ? -1.0 : outcome->view_trials[outcome->up_index()].greedy_iou;
    for (size_t k = 0; k < outcome->results.size(); ++k) {
        const double iou = outcome->fidelity[k].iou;
        if (greedy_iou >= 0 && iou < greedy_iou - kIouTolerance) {
            char text[200];
            std::snprintf(text, sizeof text, "%s%s covers the image less than greedy (IoU %.3f against %.3f)%s",
                          k == outcome->best ? "the written result, " : "", outcome->results[k].algorithm.c_str(), iou,
                          greedy_iou, options.instance.w3 == 0 ? "; --w3 0 ignores coverage" : "; try a larger --w3");
            outcome->warnings.push_back(text);
        }
    }
}

// The bake's one time limit over every phase: each algorithm gets an equal share of what is left when
// it starts (what one leaves unused goes to those after it), and the progress line names the phase.
class BakeClock {
    using Clock = std::chrono::steady_clock;

public:
    explicit BakeClock(const BakeOptions& options) : options_(options), start_(Clock::now()) {}
    double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
    // Past the time limit, or interrupted.
    bool stopped() const {
        if (options_.interrupt && options_.interrupt->load(std::memory_order_relaxed)) return true;
        return options_.time_limit_seconds > 0 && elapsed() >= options_.time_limit_seconds;
    }
    // The deadline of the next of `runs` algorithms left (max(): no limit).
    Clock::time_point share(size_t runs) const {
        if (!(options_.time_limit_seconds > 0)) return Clock::time_point::max();
        const auto end = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.time_limit_seconds));
        const auto now = Clock::now();
        if (now >= end) return end;
        return now + (end - now) / static_cast<Clock::rep>(std::max<size_t>(runs, 1));
    }
    void phase(const char* name) const {
        if (options_.progress) options_.progress(name, elapsed(), options_.time_limit_seconds, kNoValue, kNoValue);
    }

private:
    const BakeOptions& options_;
    Clock::time_point start_;
};

// The view search's first stages draw the mesh simplified to at most this many triangles (meshoptimizer,
// within kViewSearchSimplifyError of the mesh's extent: under a cell of their 40- and 80-cell grids); its
// final ranking draws the mesh itself.
constexpr size_t kViewSearchTriangles = 1000;
constexpr float kViewSearchSimplifyError = 0.01f;

// Each triangle of `indices` once, in its first winding and place, without those with a repeated vertex:
// a copy adds nothing to a silhouette (SilhouetteScorer keeps each once too), and 1,000,000 copies of
// `f 1 2 3` kept meshopt_simplify busy for more than a minute.
std::vector<uint32_t> distinct_triangles(const std::vector<uint32_t>& indices) {
    struct Key {
        std::array<uint32_t, 3> sorted;
        size_t first;
    };
    std::vector<Key> keys;
    keys.reserve(indices.size() / 3);
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        std::array<uint32_t, 3> k = {indices[t], indices[t + 1], indices[t + 2]};
        std::sort(k.begin(), k.end());
        if (k[0] != k[1] && k[1] != k[2]) keys.push_back({k, t});
    }
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.sorted != b.sorted ? a.sorted < b.sorted : a.first < b.first; });
    keys.erase(std::unique(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.sorted == b.sorted; }), keys.end());
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.first < b.first; });
    std::vector<uint32_t> distinct;
    distinct.reserve(3 * keys.size());
    for (const Key& k : keys) distinct.insert(distinct.end(), indices.begin() + k.first, indices.begin() + k.first + 3);
    return distinct;
}

std::vector<uint32_t> simplified_for_view_search(const Mesh& mesh) {
    if (mesh.triangle_count() <= kViewSearchTriangles) return {};
    const std::vector<uint32_t> distinct = distinct_triangles(mesh.indices);
    if (distinct.size() / 3 <= kViewSearchTriangles) return {};
    const std::vector<float> xyz(mesh.positions.begin(), mesh.positions.end());
    std::vector<uint32_t> simplified(distinct.size());
    simplified.resize(meshopt_simplify(simplified.data(), distinct.data(), distinct.size(), xyz.data(),
                                       mesh.vertex_count(), 3 * sizeof(float), kViewSearchTriangles * 3,
                                       kViewSearchSimplifyError));
    return simplified;
}

// A path's normal form as a file name: made absolute (a bare relative name too), through the links of its
// existing part, without "." and "..": two spellings of one file that does not exist yet compare equal.
std::filesystem::path file_name_form(const std::string& path, std::error_code& error) {
    const std::filesystem::path absolute = std::filesystem::absolute(path, error);
    if (error) return {};
    return std::filesystem::weakly_canonical(absolute, error).lexically_normal();
}

// Whether a and b name one file: the same existing file, or the same normal form.
bool same_file(const std::string& a, const std::string& b) {
    std::error_code error;
    if (std::filesystem::equivalent(a, b, error)) return true;
    const std::filesystem::path x = file_name_form(a, error);
    if (error) return false;
    const std::filesystem::path y = file_name_form(b, error);
    return !error && x == y;
}

}  // namespace

std::string output_conflict(const BakeOptions& options, const std::vector<std::string>& mesh_side_files) {
    struct Named {
        std::string what, path;
    };
    std::vector<Named> outputs = {{"-o", options.output_path}, {"--report", options.report_path},
                                  {"--preview", options.preview_path}, {"--gltf", options.gltf_path}};
    if (!options.gltf_path.empty() && is_gltf_json_path(options.gltf_path))
        outputs.push_back({"--gltf's buffer", std::filesystem::path(options.gltf_path).replace_extension(".bin").string()});
    std::vector<Named> inputs = {{"the input image", options.image_path}, {"the input mesh", options.mesh_path},
                                 {"the corners file", options.corners_path}};
    for (const std::string& side : mesh_side_files) inputs.push_back({"a file the input mesh reads", side});
    for (size_t k = 0; k < outputs.size(); ++k) {
        const Named& out = outputs[k];
        std::error_code error;
        const std::filesystem::file_status status = std::filesystem::status(out.path, error);
        // A device or FIFO (-o /dev/null) is written through, never replaced (atomic_file.h): no conflict.
        if (out.path.empty() || std::filesystem::is_character_file(status) || std::filesystem::is_block_file(status) ||
            std::filesystem::is_fifo(status))
            continue;
        for (const Named& in : inputs)
            if (!in.path.empty() && same_file(out.path, in.path)) return out.what + " " + out.path + " would overwrite " + in.what;
        for (size_t j = 0; j < k; ++j)
            if (!outputs[j].path.empty() && same_file(out.path, outputs[j].path))
                return out.what + " " + out.path + " would overwrite " + outputs[j].what + " " + outputs[j].path;
    }
    return {};
}

// The corners the bake matches to: detected in the image, or read from --corners. Throws InputError for
// a one-colour image (nothing to detect), fewer than 2 corners or more than a .seam file holds.
struct CornerInput {
    CornerDetection detection;  // empty with --corners
    std::vector<double> corners;
    bool from_file = false;
    std::string source;         // the file the corners come from, for messages
};
CornerInput read_corners(const BakeOptions& options, const LoadedImage& image, const BakeClock& clock) {
    CornerInput in;
    in.from_file = !options.corners_path.empty();
    in.source = in.from_file ? options.corners_path : options.image_path;
    if (!in.from_file) {
        // Nothing to detect in one flat colour (an image bomb: 8000 x 8000 zeros in a 60 KB PNG; docs/errors.md,
        // row 31b, has what detecting it would cost).
        if (const std::string colour = one_flat_colour(image); !colour.empty())
            throw InputError(options.image_path, "found 0 corner(s); at least 2 distinct corners are needed (the image is one "
                                                 "flat colour, every pixel " + colour + " in the decoder's channel order: "
                                                 "nothing to detect; give --corners FILE.json)");
        clock.phase("detecting corners");
        in.detection = detect_corners(image, options.corners);
        in.corners = in.detection.corners;
    } else {
        in.corners = load_corners_json(options.corners_path, image.width, image.height);
    }
    const CornerDetection& detection = in.detection;
    const size_t count = in.corners.size() / 2;
    if (count < 2)
        throw InputError(in.source, "found " + std::to_string(count) + " corner(s); at least 2 distinct corners are needed" +
                                        (in.from_file ? ""
                                         : detection.method == Detector::Contour
                                             ? " (the contour detector found no more outline vertices; try --detector shi-tomasi or give --corners FILE.json)"
                                         : detection.contour_vertices >= 0
                                             ? " (--detector auto: the outlines gave " + std::to_string(detection.contour_vertices) +
                                                   " vertices, so shi-tomasi instead; try a lower --quality or give --corners FILE.json)"
                                             : " (try a lower --quality or give --corners FILE.json)"));
    if (count > SEAM_MAX_CORNERS)
        throw InputError(in.source, std::to_string(count) + " corners, more than the " + std::to_string(SEAM_MAX_CORNERS) +
                                        " a .seam file holds" +
                                        (in.from_file ? std::string()
                                                      : " (--max-corners " + std::to_string(SEAM_MAX_CORNERS) +
                                                            " keeps the strongest; a larger --min-distance gives fewer)"));
    return in;
}

// The bake's memory predicted from its sizes (memory_budget.h); throws InputError when the solver's tables,
// its largest allocations, would exceed the limit, before any of them is made.
MemoryBudget check_memory(const BakeOptions& options, const Mesh& mesh, const LoadedImage& image, const CornerInput& in) {
    BakeSize size;
    size.vertices = mesh.vertex_count();
    size.triangles = mesh.triangle_count();
    size.corners = in.corners.size() / 2;
    size.image_pixels = static_cast<uint64_t>(image.width) * static_cast<uint64_t>(image.height);
    size.image_file_bytes = image.file_bytes.size();
    size.image_channels = static_cast<uint64_t>(image.pixels.channels());
    size.colour_regions = in.detection.colour_regions;
    size.feature_detector = !in.from_file && in.detection.method != Detector::Contour;
    // The OBJ's text stays resident (its three copies); a glTF's loader freed what it held when it returned.
    size.mesh_file_bytes = mesh.load_size.file_bytes > 0 ? 0 : mesh_file_bytes(options.mesh_path);
    size.mesh_loading = gltf_load_bytes(mesh.load_size);
    size.gain_table = options.evaluator == vap::EvaluatorKind::GainTable &&
                      std::any_of(options.algorithms.begin(), options.algorithms.end(), [](const std::string& name) {
                          return name != vap::algorithm_name(vap::AlgorithmId::Greedy);
                      });
    size.candidates = static_cast<uint64_t>(
        vap::candidate_count_for(static_cast<int>(size.corners), options.instance.candidates, options.instance.w3 > 0));
    const GridSize grid = working_grid(image.width, image.height, options.coverage_size);
    size.grid_pixels = static_cast<uint64_t>(grid.width) * static_cast<uint64_t>(grid.height);
    size.fidelity = options.instance.w3 > 0;
    size.instances = options.view_mode == ViewMode::Search || options.view_mode == ViewMode::UpTrial ? 2 : 1;
    size.threads = static_cast<uint64_t>(options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency()));
    if (!options.preview_path.empty()) {
        size.preview_frames = static_cast<uint64_t>(options.preview_frames);
        size.preview_size = static_cast<uint64_t>(options.preview_size);
    }
    const MemoryBudget budget = predict_bake_memory(size);
    check_solver_tables(budget, size, options.limits, in.source);
    return budget;
}

// What choosing the view needs: the instance of a view, and the greedy flat state's IoU of an instance.
struct ViewChoice {
    const BakeOptions& options;
    const Mesh& mesh;
    const Foreground& foreground;
    const vap::CoverageTarget& shape;  // what the view search compares silhouettes with (silhouette_target)
    const vap::CoverageModel& coverage;
    const BakeClock& clock;
    vap::ThreadPool& pool;
    std::function<std::unique_ptr<vap::Instance>(const vap::ViewRotation&)> make_instance;
    double greedy_iou(const vap::Instance& trial) const { return vap::Coverage(coverage, vap::greedy_assignment(trial)).iou(); }
};

// --view auto: the views whose silhouettes look most like the image (view_search.h); near ties go to the
// one whose greedy flat state covers the image best (the first of equals).
std::unique_ptr<vap::Instance> searched_view(const ViewChoice& v, BakeOutcome* outcome) {
    v.clock.phase("choosing the view");
    const auto began = std::chrono::steady_clock::now();
    vap::ViewSearchOptions search;
    search.mesh_up = v.options.mesh_up;
    search.stopped = [&] { return v.clock.stopped(); };
    search.pool = &v.pool;
    ViewSearchOutcome& report = outcome->view_search;
    const vap::SilhouetteScorer scorer(v.mesh.positions, v.mesh.indices, v.shape, simplified_for_view_search(v.mesh));
    const vap::ViewSearchResult found = vap::search_views(scorer, search);
    report.ranked = found.ranked;
    report.views_scored = found.views_scored;
    report.stage_seconds = found.stage_seconds;
    const size_t ties = std::min<size_t>(found.preferred.size(), kViewTiesTried);
    std::unique_ptr<vap::Instance> instance;
    double best_iou = -1;
    const auto since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    double kept_build_seconds = 0;  // the kept view's instance is the bake's own, not the search's cost
    for (size_t k = 0; k < ties; ++k) {
        if (instance && v.clock.stopped()) break;
        const auto build_began = std::chrono::steady_clock::now();
        auto trial = v.make_instance(found.preferred[k].view);
        const double build_seconds = since(build_began);
        const double iou = ties > 1 ? v.greedy_iou(*trial) : -1;
        if (ties > 1) report.tie_greedy_iou.push_back(iou);
        if (!instance || iou > best_iou) {
            instance = std::move(trial);
            best_iou = iou;
            outcome->view = found.preferred[k].view;
            kept_build_seconds = build_seconds;
        }
    }
    for (size_t k = 0; k < report.ranked.size(); ++k)
        if (report.ranked[k].view == outcome->view) report.chosen = k;
    report.seconds = since(began) - kept_build_seconds;
    return instance;
}

// --up auto: each --up view, by how well the mesh seen along it matches the image (its triangles where g's
// rule backwards lays them, every vertex where it lies), then how well its greedy flat state covers it. The
// first of the best wins (z, then y, then x). Past the time limit (or on Ctrl-C) the axes not yet tried are
// left out.
std::unique_ptr<vap::Instance> tried_up_view(const ViewChoice& v, BakeOutcome* outcome) {
    vap::Assignment own_place(v.mesh.vertex_count());
    std::iota(own_place.begin(), own_place.end(), 0);
    std::unique_ptr<vap::Instance> instance;
    for (vap::UpAxis up : {vap::UpAxis::Z, vap::UpAxis::Y, vap::UpAxis::X}) {
        if (instance && v.clock.stopped()) break;
        auto trial = v.make_instance(vap::legacy_view(up));
        const vap::CoverageModel seen(trial->vertices_in_image(), static_cast<int>(v.mesh.vertex_count()), v.mesh.indices,
                                      v.foreground.target);
        const ViewTrial tried{up, vap::Coverage(seen, own_place).iou(), v.greedy_iou(*trial)};
        outcome->view_trials.push_back(tried);
        if (!instance || tried.better_than(outcome->view_trials[outcome->up_index()])) {
            instance = std::move(trial);
            outcome->view = vap::legacy_view(up);
        }
    }
    return instance;
}

// Every output encoded and written to its temporary, then all put in place together (commit_together).
void write_outputs(const BakeOptions& options, const vap::Instance& instance, const Mesh& mesh, const LoadedImage& image,
                   const BakeOutcome& outcome) {
    const vap::SearchResult& best = outcome.results[outcome.best];
    const SeamContents contents = transition_contents(options, instance, mesh, image, best);
    const std::vector<uint8_t> seam = encode_seam(contents);
    seam_asset_free(load_encoded(seam));  // never write a file the runtime would refuse
    std::vector<std::unique_ptr<AtomicFile>> files;
    files.push_back(std::make_unique<AtomicFile>(options.output_path, seam));
    if (!options.report_path.empty()) {
        const std::string text = report_json(options, instance, outcome);
        files.push_back(std::make_unique<AtomicFile>(options.report_path, std::vector<uint8_t>(text.begin(), text.end())));
    }
    if (!options.preview_path.empty()) {
        char label[160];
        std::snprintf(label, sizeof label, "%s   f = %.5f   IoU %.4f   PSNR %.1f dB   (t = 0 .. 1)", best.algorithm.c_str(),
                      best.value.f, outcome.fidelity[outcome.best].iou, outcome.fidelity[outcome.best].psnr);
        files.push_back(std::make_unique<AtomicFile>(options.preview_path, render_preview(options, seam, label)));
    }
    if (!options.gltf_path.empty()) {
        GltfTransition transition;
        transition.seam = &contents;
        transition.view_camera = options.view_mode == ViewMode::Search || options.view_mode == ViewMode::Given;
        transition.w3 = instance.w3();
        transition.f3 = best.value.f3;
        transition.searched = best.value.searched;
        if (!gltf_image_bytes(image, &transition.image, &transition.image_mime))
            throw InputError(options.image_path, "the image cannot be re-encoded as PNG for the glTF output");
        transition.easing = options.gltf_easing;
        transition.easing_name = options.gltf_easing_name;
        transition.duration_seconds = options.gltf_duration_seconds;
        transition.compression = options.gltf_compression;
        transition.position_bits = options.gltf_position_bits;
        const GltfFiles gltf = encode_gltf(transition, options.gltf_path);
        if (!gltf.bin_path.empty()) files.push_back(std::make_unique<AtomicFile>(gltf.bin_path, gltf.bin));
        files.push_back(std::make_unique<AtomicFile>(options.gltf_path, gltf.main));
    }
    std::vector<AtomicFile*> all;
    for (const auto& file : files) all.push_back(file.get());
    commit_together(all);
}

// Runs options.algorithms in order from `start`, each with its share of the time left, into
// outcome->results and ->fidelity (stopping after one the user interrupted); outcome->best the lowest F.
void run_searches(const BakeOptions& options, const vap::Instance& instance, const vap::Assignment& start,
                  vap::ThreadPool& pool, const BakeClock& clock, const vap::CoverageModel& coverage,
                  const Foreground& foreground, const Mesh& mesh, BakeOutcome* out) {
    BakeOutcome& outcome = *out;
    for (size_t k = 0; k < options.algorithms.size(); ++k) {
        const std::string& name = options.algorithms[k];
        vap::SearchContext context;
        context.evaluator = options.evaluator;
        context.pool = &pool;
        context.seed = options.seed;
        context.limits.deadline = clock.share(options.algorithms.size() - k);
        context.limits.iteration_limit = options.iteration_limit;
        if (options.no_multilevel) context.multilevel_min_vertices = std::numeric_limits<int>::max();
        for (const vap::SearchResult& done : outcome.results)  // greedy's result is the start every search is given
            if (done.algorithm == vap::algorithm_name(vap::AlgorithmId::Greedy)) context.start_objective = done.value.searched;
        context.limits.interrupt = options.interrupt;
        if (options.progress)
            context.limits.progress = [&](double, double best_f, double iou) {
                options.progress(name, clock.elapsed(), options.time_limit_seconds, best_f, iou);
            };
        outcome.results.push_back(run_algorithm(name, instance, start, context, options));
        outcome.fidelity.push_back(
            measure_fidelity(instance, coverage, foreground, mesh.indices, outcome.results.back().assignment));
        if (outcome.results.back().stop_reason == vap::StopReason::Interrupted) {
            outcome.interrupted = true;
            break;  // the remaining algorithms are skipped: the user asked to stop
        }
    }
    for (size_t k = 1; k < outcome.results.size(); ++k)
        if (outcome.results[k].value.searched < outcome.results[outcome.best].value.searched) outcome.best = k;
}

BakeOutcome bake(const BakeOptions& given) {
    BakeOptions options = given;
    const BakeClock clock(options);
    clock.phase("reading the mesh");
    const Mesh mesh = load_mesh(options.mesh_path);
    if (const std::string conflict = output_conflict(options, mesh.side_files); !conflict.empty())
        throw OutputError(options.output_path, conflict + "; nothing was written");
    const LoadedImage image = load_image(options.image_path, options.limits);
    if (options.embed_image && image.format != ImageFormat::Png && image.format != ImageFormat::Jpeg)
        throw InputError(options.image_path, std::string("--embed-image stores PNG or JPEG images only (the runtime "
                                                         "decodes those); this one is ") +
                                                 image_format_name(image.format));
    const CornerInput in = read_corners(options, image, clock);
    const MemoryBudget budget = check_memory(options, mesh, image, in);

    // The fidelity model: the image's foreground on the working grid, the mesh's triangles.
    clock.phase("setting up");
    const Foreground foreground = image_foreground(image, options.coverage_size, in.detection.background_region);
    bool line_art = false;
    const vap::CoverageTarget shape = silhouette_target(foreground.target, &line_art);
    const auto coverage = std::make_shared<const vap::CoverageModel>(in.corners, static_cast<int>(mesh.vertex_count()),
                                                                     mesh.indices, foreground.target);
    vap::ThreadPool pool(options.threads);
    const ViewChoice choice{options, mesh, foreground, shape, *coverage, clock, pool, [&](const vap::ViewRotation& view) {
        vap::InstanceOptions instance_options = options.instance;
        instance_options.view = view;
        try {
            return std::make_unique<vap::Instance>(in.corners, mesh.positions, instance_options, coverage);
        } catch (const vap::DegenerateInstance& e) {
            throw InputError(e.part == vap::DegenerateInstance::Part::Corners ? in.source : options.mesh_path,
                             std::string("degenerate problem: ") + e.what());
        }
    }};
    BakeOutcome outcome;
    std::unique_ptr<vap::Instance> instance;
    switch (options.view_mode) {
        case ViewMode::Search: instance = searched_view(choice, &outcome); break;
        case ViewMode::UpTrial: instance = tried_up_view(choice, &outcome); break;
        case ViewMode::Given:
        case ViewMode::Up:
            instance = choice.make_instance(options.instance.view);
            outcome.view = options.instance.view;
            break;
    }
    options.instance.view = outcome.view;

    const vap::Assignment start = vap::greedy_assignment(*instance);
    const std::string annealing = vap::algorithm_name(vap::AlgorithmId::Sa);
    if (std::find(options.algorithms.begin(), options.algorithms.end(), annealing) != options.algorithms.end())
        options.annealing = vap::derive_annealing_options(*instance, start, options.annealing, options.seed);

    outcome.vertex_count = instance->vertex_count();
    outcome.triangle_count = static_cast<int>(mesh.triangle_count());
    outcome.corner_count = instance->corner_count();
    outcome.welded_vertices = mesh.welded_vertices;
    outcome.unused_vertices = mesh.unused_vertices;
    outcome.candidate_count = instance->candidate_count();
    outcome.image_width = image.width;
    outcome.image_height = image.height;
    outcome.detection = in.detection;
    outcome.detection.corners.clear();  // the instance holds them
    run_searches(options, *instance, start, pool, clock, *coverage, foreground, mesh, &outcome);
    outcome.line_art = line_art;
    if (line_art)  // the flat state against the shape the strokes draw, which its texture shows them on
        outcome.shape_iou = vap::Coverage(vap::CoverageModel(in.corners, static_cast<int>(mesh.vertex_count()), mesh.indices, shape),
                                          outcome.results[outcome.best].assignment)
                                .iou();
    outcome.predicted_peak_bytes = budget.peak();
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) == 0) outcome.peak_bytes = static_cast<uint64_t>(usage.ru_maxrss) * 1024;  // KiB on Linux
    add_warnings(options, mesh, &outcome);
    write_outputs(options, *instance, mesh, image, outcome);
    return outcome;
}

}  // namespace seamless::bake
