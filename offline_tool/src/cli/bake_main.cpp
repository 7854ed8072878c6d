// bake_main.cpp: the seamless-bake command line (CLI11). Turns BakeOptions errors into messages and exit
// codes: 0 success, 1 bad input, 2 bad usage, 3 an output could not be written, 4 internal error (a bug),
// 5 out of memory, 130 interrupted (the best assignment found so far was written). docs/errors.md lists
// every message.
#include "bake/bake.h"
#include "cli/exit_codes.h"
#include "cli/help_formatter.h"
#include "io/input_error.h"
#include "io/gltf_writer.h"
#include "io/mesh_input.h"
#include "seamless_platform/easing_name.h"
#if SEAMLESS_HAVE_PREVIEW
#include "seamless_platform/headless_gl.h"
#endif

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>
#include <unistd.h>

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) {
    g_interrupted.store(true);
    std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}


constexpr const char* kAllAlgorithms = "all";  // --algo all: every algorithm of the table, in its order

// Says which limit stopped detection when it stopped short of --max-corners (or cut the outlines).
void print_detection_note(const seamless::bake::CornerOptions& options, const seamless::bake::BakeOutcome& outcome) {
    using seamless::bake::DetectionLimit;
    const seamless::bake::CornerDetection& d = outcome.detection;
    const char* method = seamless::bake::detector_name(d.method);
    if (d.contour_vertices >= 0)
        std::fprintf(stderr,
                     "note: --detector auto: the image is flat-coloured (flat share %.2f) but its outlines gave %d "
                     "vertices, too few for a polygon (JPEG artefacts at the edges?); shi-tomasi instead\n",
                     d.flat_share, d.contour_vertices);
    if (d.bound_by == DetectionLimit::MaxCorners && d.method == seamless::bake::Detector::Contour)
        std::fprintf(stderr, "note: %d outline vertices; --max-corners %d kept the sharpest\n", d.candidates,
                     options.max_corners);
    else if (d.bound_by == DetectionLimit::MinDistance)
        std::fprintf(stderr,
                     "note: %s found %d corners, bound by --min-distance %g: %d candidates passed --quality %g (a lower "
                     "--min-distance gives more)\n",
                     method, outcome.corner_count, options.min_distance, d.candidates, options.quality);
    else if (d.bound_by == DetectionLimit::Quality)
        std::fprintf(stderr,
                     "note: %s found %d corners, bound by --quality %g: every candidate above it was kept (a lower "
                     "--quality gives more)\n",
                     method, outcome.corner_count, options.quality);
}

// What the command line holds that BakeOptions does not take as it is: names to translate, and flags.
struct CommandLine {
    std::vector<std::pair<const char*, CLI::Option*>> file_options;  // each with the name its message uses
    std::vector<std::string> algorithms;
    double w1 = 0;
    bool no_flip_y = false;
    std::string view = "auto", up, mesh_up = "y";
    std::string detector;
    bool harris = false;
    std::string eval = "incremental";
    std::string layout = "compact";
    std::string gltf_compress = "none";
    uint64_t max_table_mib = 0;
    bool quiet = false;
};

// The add_*_options functions declare the options in the order --help lists them.
void add_file_options(CLI::App& app, seamless::bake::BakeOptions& options, CommandLine& line) {
    line.file_options.emplace_back("the image", app.add_option("image", options.image_path, "the 2D image (PNG, JPEG, ...)")->required());
    line.file_options.emplace_back("the mesh", app.add_option("mesh", options.mesh_path, "the 3D mesh (Wavefront OBJ, or glTF 2.0 .gltf/.glb)")->required());
    line.file_options.emplace_back("-o", app.add_option("-o,--output", options.output_path, "the .seam file to write")->required());
    line.file_options.emplace_back("--report", app.add_option("--report", options.report_path, "also write a JSON report of every algorithm's result"));
}

void add_objective_options(CLI::App& app, seamless::bake::BakeOptions& options, CommandLine& line) {
    using namespace seamless;
    std::vector<std::string> algorithm_choices;
    std::string algorithm_help;
    for (const vap::AlgorithmEntry& entry : vap::algorithm_table()) {
        algorithm_choices.push_back(entry.name);
        algorithm_help += std::string(entry.name) + " (" + entry.summary + "), ";
    }
    algorithm_choices.push_back(kAllAlgorithms);
    std::string default_help;
    for (const std::string& name : options.algorithms) default_help += (default_help.empty() ? "" : " ") + name;
    app.add_option("--algo", line.algorithms,
                   algorithm_help + "or " + kAllAlgorithms + "; repeatable (default: " + default_help + ")")
        ->check(CLI::IsMember(algorithm_choices));
    app.add_option("--time-limit", options.time_limit_seconds, "seconds for the whole bake: corner detection, set-up and the searches, which share what is left (0: none)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--max-iterations", options.iteration_limit, "iterations per algorithm (0: none)");
    app.add_option("--seed", options.seed, "random seed (sa, ils)");
    line.w1 = options.instance.w1;
    app.add_option("--w1", line.w1, "weight of f1 (distance coherence); w2 = 1 - w1")->check(CLI::Range(0.0, 1.0));
    app.add_option("--w3", options.instance.w3,
                   "weight of f3 = 1 - IoU of the flat state and the image's foreground, and of the cover guard f4 "
                   "(0: the thesis' objective)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--coverage-size", options.coverage_size, "longest side of the grid f3 and IoU are measured on")
        ->check(CLI::Range(16, 4096));
    app.add_option("--candidates", options.instance.candidates,
                   "corners each vertex may move to, nearest first (0: 16 when --w3 > 0; else all up to 256 corners, else 32)")
        ->check(CLI::Range(0, 65536));
    app.add_flag("--no-flip-y", line.no_flip_y, "the thesis' literal eq. 4.2: (y - a.y) instead of (d.y - y)");
}

void add_view_options(CLI::App& app, CommandLine& line) {
    app.add_option("--view", line.view,
                   "the view the transition ends on (t = 1): auto (the view whose silhouette looks most like the image), "
                   "front, back, left, right, top, bottom (in the mesh's convention, --mesh-up), or AZ,EL[,ROLL] in "
                   "degrees (azimuth about the up axis from the front towards the right, elevation, roll "
                   "counter-clockwise)")
        ->capture_default_str();
    app.add_option("--mesh-up", line.mesh_up,
                   "the mesh's up axis for --view's names and angles: y (Y-up, +Z in front: glTF, most OBJ exports) or z "
                   "(Z-up, -Y in front: CAD, some scans)")
        ->check(CLI::IsMember({"y", "z"}))
        ->capture_default_str();
    app.add_option("--up", line.up,
                   "the three views of earlier versions instead of --view: z (seen from +Z), y (from +Y, the back up), x "
                   "(from +X, +Z up), or auto (the one of them whose silhouette best matches the image)")
        ->check(CLI::IsMember({"auto", "z", "y", "x"}))
        ->excludes(app.get_option("--view"));
}

void add_corner_options(CLI::App& app, seamless::bake::BakeOptions& options, CommandLine& line) {
    using namespace seamless;
    std::vector<std::string> detector_names;
    for (const bake::DetectorName& entry : bake::kDetectorNames) detector_names.push_back(entry.name);
    line.detector = bake::detector_name(options.corners.detector);
    app.add_option("--detector", line.detector,
                   "contour (outline polygons of flat-coloured regions), shi-tomasi or harris (photographs); auto "
                   "picks contour when most pixels lie in flat-colour regions")
        ->check(CLI::IsMember(detector_names))
        ->capture_default_str();
    app.add_flag("--harris", line.harris, "the same as --detector harris");
    app.add_option("--max-corners", options.corners.max_corners, "most corners to detect (0: as many as the image has)")
        ->check(CLI::Range(0, 65536))
        ->capture_default_str();
    app.add_option("--quality", options.corners.quality, "shi-tomasi/harris: corner quality level, relative to the strongest")
        ->check(CLI::Range(1e-6, 1.0))
        ->capture_default_str();
    app.add_option("--min-distance", options.corners.min_distance, "shi-tomasi/harris: pixels between corners")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    line.file_options.emplace_back("--corners", app.add_option("--corners", options.corners_path, "take the corners from {\"corners\": [[x, y], ...]}"));
}

void add_solver_options(CLI::App& app, seamless::bake::BakeOptions& options, CommandLine& line) {
    app.add_option("--eval", line.eval, "incremental (gain table, O(1)/O(m) per move) or full (O(m^2) per move)")
        ->check(CLI::IsMember({"incremental", "full"}));
    app.add_option("--threads", options.threads, "worker threads (0: all cores); results do not depend on it")
        ->check(CLI::Range(0, 256));
    app.add_option("--sa-t0", options.annealing.t0, "SA start temperature (default: derived)")->check(CLI::NonNegativeNumber);
    app.add_option("--sa-tf", options.annealing.tf, "SA final temperature (default: derived)")->check(CLI::NonNegativeNumber);
    app.add_option("--sa-steps", options.annealing.steps, "SA temperature steps M (default: derived)");
    app.add_option("--ils-patience", options.ils.patience, "ILS rounds without improvement before it stops")
        ->check(CLI::Range(1, 1000000));
    app.add_flag("--no-multilevel", options.no_multilevel,
                 "ls-best descends from greedy on the full mesh alone, without the coarser levels' start (the thesis' descent; "
                 "slower from 2,000 vertices)");
}

void add_output_options(CLI::App& app, seamless::bake::BakeOptions& options, CommandLine& line) {
    using namespace seamless;
    app.add_flag("--embed-image", options.embed_image, "store the image in the .seam file");
    line.file_options.emplace_back("--preview", app.add_option("--preview", options.preview_path,
                                                               "also render a PNG contact sheet of the transition, t = 0 to 1 (headless EGL)"));
    app.add_option("--preview-frames", options.preview_frames, "frames in the preview sheet")->check(CLI::Range(2, 64));
    app.add_option("--preview-size", options.preview_size, "pixels per preview frame")->check(CLI::Range(16, 2048));
    CLI::Option* layout_option =
        app.add_option("--layout", line.layout,
                       "the .seam layout: compact (default; 1.2, quantised and compressed, docs/format.md), quantized "
                       "(QPOS, 16-bit positions) or raw (float positions, 1.0/1.1)")
            ->check(CLI::IsMember({"raw", "quantized", "compact"}));
    app.add_flag("--quantize", options.quantize, "the same as --layout quantized")->excludes(layout_option);
    app.add_option("--position-bits", options.position_bits,
                   "compact layout: bits of the target positions' grid over the box's largest side (13 or more keeps "
                   "the error below 1/4096 of it)")
        ->check(CLI::Range(8, 16))
        ->capture_default_str();
    line.file_options.emplace_back("--gltf", app.add_option("--gltf", options.gltf_path,
                                                            "also write the transition as glTF 2.0: OUT.glb, or OUT.gltf with OUT.bin beside it"));
    app.add_option("--gltf-ease", options.gltf_easing_name, "the easing of the glTF's animation: " SEAMLESS_EASING_NAMES)
        ->check([](const std::string& name) {
            seam_easing easing;
            return seamless::platform::parse_easing_name(name, &easing) ? std::string() : "not an easing: '" + name + "' (" SEAMLESS_EASING_NAMES "; a bezier's points finite, x1 and x2 in [0, 1])";
        });
    app.add_option("--gltf-duration", options.gltf_duration_seconds, "seconds of the glTF's animation")
        ->check(CLI::Range(1e-3, 3600.0));
    app.add_option("--gltf-compress", line.gltf_compress,
                   "none (float attributes, any glTF loader) or meshopt (KHR_mesh_quantization + "
                   "EXT_meshopt_compression, both required; docs/gltf.md)")
        ->check(CLI::IsMember({"none", "meshopt"}))
        ->capture_default_str();
    app.add_option("--gltf-position-bits", options.gltf_position_bits,
                   "meshopt: bits of the positions' grid over the largest side of the box of both states (a "
                   "coordinate moves by at most half a step)")
        ->check(CLI::Range(bake::kGltfMinPositionBits, bake::kGltfMaxPositionBits))
        ->capture_default_str();
}

void add_limit_options(CLI::App& app, seamless::bake::BakeOptions& options, CommandLine& line) {
    app.add_option("--max-image-pixels", options.limits.max_image_pixels,
                   "refuse images with more pixels (checked from the header, before decoding)")
        ->check(CLI::Range(uint64_t{1}, std::numeric_limits<uint64_t>::max()))
        ->capture_default_str();
    line.max_table_mib = options.limits.max_table_bytes >> 20;
    app.add_option("--max-table-memory", line.max_table_mib,
                   "MiB the solver's tables may take together: corner distances, candidate lists, gain tables and the "
                   "coverage grid (docs/errors.md, \"Memory\")")
        ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 40))
        ->capture_default_str();
    app.add_flag("-q,--quiet", line.quiet, "no progress line or summary (warnings and errors are still printed)");
}

// --view or --up into the options; an error message for a bad --view, else empty.
std::string apply_view(const CommandLine& line, seamless::bake::BakeOptions& options) {
    using namespace seamless;
    options.mesh_up = line.mesh_up == "z" ? vap::MeshUp::Z : vap::MeshUp::Y;
    if (!line.up.empty()) {
        options.view_request = "--up " + line.up;
        options.view_mode = line.up == "auto" ? bake::ViewMode::UpTrial : bake::ViewMode::Up;
        options.instance.view =
            vap::legacy_view(line.up == "y" ? vap::UpAxis::Y : line.up == "x" ? vap::UpAxis::X : vap::UpAxis::Z);
    } else if (line.view != "auto") {
        options.view_request = line.view;
        options.view_mode = bake::ViewMode::Given;
        if (const std::optional<vap::ViewRotation> named = vap::named_view(options.mesh_up, line.view)) {
            options.instance.view = *named;
        } else {
            vap::ViewAngles angles;
            std::string error;
            if (!vap::parse_view_angles(line.view, &angles, &error)) return error;
            options.instance.view = vap::view_from_angles(options.mesh_up, angles.azimuth, angles.elevation, angles.roll);
        }
    }
    return {};
}

// --algo's names in order, "all" expanded, each once.
std::vector<std::string> algorithms_named(const std::vector<std::string>& given) {
    std::vector<std::string> names;
    const auto add = [&](const std::string& name) {
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    };
    for (const std::string& a : given) {
        if (a == kAllAlgorithms) {
            for (const seamless::vap::AlgorithmEntry& entry : seamless::vap::algorithm_table()) add(entry.name);
        } else {
            add(a);
        }
    }
    return names;
}

// The parsed command line into the options. An error message for a usage error, else empty.
std::string apply_command_line(const CommandLine& line, seamless::bake::BakeOptions& options) {
    using namespace seamless;
    // An empty name is no file: given as an output it would fail only at the end, after the searches.
    for (const auto& [what, option] : line.file_options)
        if (option->count() > 0 && option->as<std::string>().empty()) return std::string(what) + " was given an empty file name";
    if (options.annealing.t0 > 0 && options.annealing.tf > 0 && options.annealing.tf >= options.annealing.t0)
        return "--sa-tf must be below --sa-t0";
    for (const bake::DetectorName& entry : bake::kDetectorNames)
        if (line.detector == entry.name) options.corners.detector = entry.detector;
    if (line.harris) options.corners.detector = bake::Detector::Harris;
    options.limits.max_table_bytes = line.max_table_mib << 20;
    if (line.layout == "quantized") options.quantize = true;
    options.compact = line.layout == "compact" && !options.quantize;
    options.gltf_compression = line.gltf_compress == "meshopt" ? bake::GltfCompression::Meshopt : bake::GltfCompression::None;
    options.instance.w1 = line.w1;
    options.instance.flip_y = !line.no_flip_y;
    if (std::string error = apply_view(line, options); !error.empty()) return error;
    seamless::platform::parse_easing_name(options.gltf_easing_name, &options.gltf_easing);
    if (!options.gltf_path.empty() && !bake::is_gltf_path(options.gltf_path)) return "--gltf needs a .glb or .gltf path";
#if SEAMLESS_HAVE_PREVIEW
    if (!options.preview_path.empty() && platform::names_another_image_format(options.preview_path))
        return "--preview " + options.preview_path + ": the preview sheet is written as PNG; give it a .png name";
#endif
    if (std::string conflict = bake::output_conflict(options); !conflict.empty()) return conflict;
#if !SEAMLESS_HAVE_PREVIEW
    if (!options.preview_path.empty())
        return "--preview needs platform/ (headless EGL), and this baker was built without it (SEAMLESS_BUILD_PLATFORM=OFF)";
#endif
    options.evaluator = line.eval == "full" ? vap::EvaluatorKind::Full : vap::EvaluatorKind::GainTable;
    if (!line.algorithms.empty()) options.algorithms = algorithms_named(line.algorithms);
    return {};
}

// The progress line on a terminal: the phase, its time and, once a search runs, its best F and IoU.
void print_progress(const std::string& algorithm, double elapsed, double limit, double best, double iou) {
    if (std::isnan(best)) {  // a phase before the searches
        if (limit > 0)
            std::fprintf(stderr, "\r\033[K%s  %.1f s / %.0f s", algorithm.c_str(), elapsed, limit);
        else
            std::fprintf(stderr, "\r\033[K%s  %.1f s", algorithm.c_str(), elapsed);
    } else if (limit > 0)
        std::fprintf(stderr, "\r\033[K%s  %.1f s / %.0f s  best F = %.7f  IoU %.4f", algorithm.c_str(), elapsed,
                     limit, best, iou);
    else
        std::fprintf(stderr, "\r\033[K%s  %.1f s  best F = %.7f  IoU %.4f", algorithm.c_str(), elapsed, best, iou);
    std::fflush(stderr);
}

// The summary without --quiet: what was read, the view, each algorithm's result and the files written.
void print_summary(const seamless::bake::BakeOptions& options, const seamless::bake::BakeOutcome& outcome) {
    using namespace seamless;
    const bool detected = options.corners_path.empty();
    std::fprintf(stderr, "%d vertices, %d triangles, %d corners (%dx%d image, %s), seen from the %s",
                 outcome.vertex_count, outcome.triangle_count, outcome.corner_count, outcome.image_width,
                 outcome.image_height, detected ? bake::detector_name(outcome.detection.method) : "from file",
                 vap::view_description(options.mesh_up, outcome.view).c_str());
    if (!outcome.view_search.ranked.empty())
        std::fprintf(stderr, " (--view auto: silhouette score %.3f, %d views in %.2f s)",
                     outcome.view_search.ranked[outcome.view_search.chosen].score, outcome.view_search.views_scored,
                     outcome.view_search.seconds);
    if (!outcome.view_trials.empty()) {
        std::fprintf(stderr, " (--up auto, the view's IoU / greedy's:");
        for (const bake::ViewTrial& trial : outcome.view_trials)
            std::fprintf(stderr, " %s %.3f / %.3f", vap::up_axis_name(trial.up), trial.view_iou, trial.greedy_iou);
        std::fprintf(stderr, ")");
    }
    std::fprintf(stderr, "\n");
    if (detected) print_detection_note(options.corners, outcome);
    if (outcome.welded_vertices || outcome.unused_vertices)
        std::fprintf(stderr, "glTF: %zu vertices welded into an equal position, %zu unused ones dropped\n",
                     outcome.welded_vertices, outcome.unused_vertices);
    for (size_t k = 0; k < outcome.results.size(); ++k) {
        const vap::SearchResult& r = outcome.results[k];
        std::fprintf(stderr, "%c %-8s F = %.7f  f = %.7f  IoU %.4f  PSNR %5.1f dB  %8.3f s  %s\n",
                     k == outcome.best ? '*' : ' ', r.algorithm.c_str(), r.value.searched, r.value.f,
                     outcome.fidelity[k].iou, outcome.fidelity[k].psnr, r.seconds, vap::stop_reason_name(r.stop_reason));
    }
    std::fprintf(stderr,
                 "* the lowest F = f + %g (f3 + %g f4) (f3 = 1 - IoU, f4: foreground uncovered beyond greedy's): "
                 "the result written\n",
                 options.instance.w3, vap::kCoverGuardWeight);
    std::fprintf(stderr, "wrote %s", options.output_path.c_str());
    for (const std::string* path : {&options.report_path, &options.preview_path, &options.gltf_path})
        if (!path->empty()) std::fprintf(stderr, ", %s", path->c_str());
    std::fprintf(stderr, "\n");
}

// Bakes and says how it went; the exit code.
int run_bake(seamless::bake::BakeOptions& options, bool quiet) {
    using namespace seamless;
    const bool live = !quiet && isatty(STDERR_FILENO);
    if (live) options.progress = print_progress;
    options.interrupt = &g_interrupted;
    std::signal(SIGINT, on_interrupt);
    try {
        const bake::BakeOutcome outcome = bake::bake(options);
        if (live) std::fprintf(stderr, "\r\033[K");
        if (!quiet) print_summary(options, outcome);
        // Even with --quiet: a build pipeline should see them.
        for (const std::string& warning : outcome.warnings) std::fprintf(stderr, "seamless-bake: warning: %s\n", warning.c_str());
        if (outcome.interrupted) {
            std::fprintf(stderr, "seamless-bake: interrupted; wrote the best assignment found so far\n");
            return bake::kExitInterrupted;
        }
        return bake::kExitSuccess;
    } catch (...) {
        if (live) std::fprintf(stderr, "\r\033[K");
        std::string message;
        const int code = bake::exit_code_for_exception(std::current_exception(), &message);
        std::cerr << "seamless-bake: " << message << "\n";
        return code;
    }
}

}  // namespace

int main(int argc, char** argv) {
    using namespace seamless;
    bake::BakeOptions options;
    CLI::App app{"seamless-bake: matches every vertex of a mesh to a corner of an image (the Vertex Assignment "
                 "Problem) and writes the transition as a .seam file.\n\nExit codes: 0 success, 1 bad input, 2 bad "
                 "usage, 3 an output could not be written, 4 internal error (a bug: please report it), 5 out of "
                 "memory, 130 interrupted (best found so far written). docs/errors.md lists every message."};
    app.set_version_flag("--version", std::string("seamless-bake ") + SEAMLESS_VERSION);
    app.formatter(std::make_shared<cli::HelpFormatter>());
    app.option_defaults()->always_capture_default();
    CommandLine line;
    add_file_options(app, options, line);
    add_objective_options(app, options, line);
    add_view_options(app, line);
    add_corner_options(app, options, line);
    add_solver_options(app, options, line);
    add_output_options(app, options, line);
    add_limit_options(app, options, line);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return bake::kExitSuccess;
    } catch (const CLI::CallForVersion&) {
        std::cout << app.version() << "\n";
        return bake::kExitSuccess;
    } catch (const CLI::ParseError& e) {
        std::cerr << "seamless-bake: " << e.what() << "\nRun with --help for the options.\n";
        return bake::kExitBadUsage;
    }
    if (const std::string error = apply_command_line(line, options); !error.empty()) {
        std::cerr << "seamless-bake: " << error << "\n";
        return bake::kExitBadUsage;
    }
    return run_bake(options, line.quiet);
}
