// bake_main.cpp: the seamless-bake command line (CLI11). Turns BakeOptions errors into messages and exit
// codes: 0 success, 1 bad input, 2 bad usage, 3 an output could not be written, 4 internal error (a bug),
// 5 out of memory, 130 interrupted (the best assignment found so far was written). docs/errors.md lists
// every message.
#include "bake/bake.h"
#include "cli/exit_codes.h"
#include "io/input_error.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <unistd.h>

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) {
    g_interrupted.store(true);
    std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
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
    app.add_option("image", options.image_path, "the 2D image (PNG, JPEG, ...)")->required();
    app.add_option("mesh", options.mesh_path, "the 3D mesh (Wavefront OBJ)")->required();
    app.add_option("-o,--output", options.output_path, "the .seam file to write")->required();
    app.add_option("--report", options.report_path, "also write a JSON report of every algorithm's result");

    std::vector<std::string> algorithms;
    app.add_option("--algo", algorithms,
                   "greedy, ls-first, ls-best, sa, ils or all; repeatable (default: greedy ls-best)")
        ->check(CLI::IsMember({"greedy", "ls-first", "ls-best", "sa", "ils", "all"}));
    app.add_option("--time-limit", options.time_limit_seconds, "seconds per algorithm (0: none)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--max-iterations", options.iteration_limit, "iterations per algorithm (0: none)");
    app.add_option("--seed", options.seed, "random seed (sa, ils)");
    double w1 = 0.5;
    app.add_option("--w1", w1, "weight of f1 (distance coherence); w2 = 1 - w1")->check(CLI::Range(0.0, 1.0));
    bool no_flip_y = false;
    app.add_flag("--no-flip-y", no_flip_y, "the thesis' literal eq. 4.2: (y - a.y) instead of (d.y - y)");
    std::string up = "z";
    app.add_option("--up", up, "the mesh's view axis: z (seen from +Z) or y (Y-up, Blender's OBJ export)")
        ->check(CLI::IsMember({"z", "y"}));
    app.add_flag("--harris", options.corners.harris, "Harris corners instead of Shi-Tomasi");
    app.add_option("--max-corners", options.corners.max_corners, "most corners to detect")->check(CLI::Range(2, 65536));
    app.add_option("--quality", options.corners.quality, "corner quality level, relative to the strongest")
        ->check(CLI::Range(1e-6, 1.0));
    app.add_option("--min-distance", options.corners.min_distance, "pixels between corners")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--corners", options.corners_path, "take the corners from {\"corners\": [[x, y], ...]}");
    std::string eval = "incremental";
    app.add_option("--eval", eval, "incremental (gain table, O(1)/O(m) per move) or full (O(m^2) per move)")
        ->check(CLI::IsMember({"incremental", "full"}));
    app.add_option("--threads", options.threads, "worker threads (0: all cores); results do not depend on it")
        ->check(CLI::Range(0, 256));
    app.add_option("--sa-t0", options.annealing.t0, "SA start temperature (default: derived)")->check(CLI::NonNegativeNumber);
    app.add_option("--sa-tf", options.annealing.tf, "SA final temperature (default: derived)")->check(CLI::NonNegativeNumber);
    app.add_option("--sa-steps", options.annealing.steps, "SA temperature steps M (default: derived)");
    app.add_option("--ils-patience", options.ils.patience, "ILS rounds without improvement before it stops")
        ->check(CLI::Range(1, 1000000));
    app.add_flag("--embed-image", options.embed_image, "store the image in the .seam file");
    app.add_option("--preview", options.preview_path,
                   "also render a PNG contact sheet of the transition, t = 0 to 1 (headless EGL)");
    app.add_option("--preview-frames", options.preview_frames, "frames in the preview sheet")->check(CLI::Range(2, 64));
    app.add_option("--preview-size", options.preview_size, "pixels per preview frame")->check(CLI::Range(16, 2048));
    app.add_flag("--quantize", options.quantize, "store positions as 16-bit integers");
    app.add_option("--max-image-pixels", options.limits.max_image_pixels,
                   "refuse images with more pixels (checked from the header, before decoding)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    uint64_t max_table_mib = options.limits.max_table_bytes >> 20;
    app.add_option("--max-table-memory", max_table_mib,
                   "MiB the solver's corner-distance and gain tables may take together (8 n^2 + 16 m n bytes)")
        ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 40))
        ->capture_default_str();
    bool quiet = false;
    app.add_flag("-q,--quiet", quiet, "no progress line");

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
    if (options.annealing.t0 > 0 && options.annealing.tf > 0 && options.annealing.tf >= options.annealing.t0) {
        std::cerr << "seamless-bake: --sa-tf must be below --sa-t0\n";
        return bake::kExitBadUsage;
    }
    options.limits.max_table_bytes = max_table_mib << 20;
    options.instance.w1 = w1;
    options.instance.flip_y = !no_flip_y;
    options.instance.up = up == "y" ? vap::UpAxis::Y : vap::UpAxis::Z;
    options.evaluator = eval == "full" ? vap::EvaluatorKind::Full : vap::EvaluatorKind::GainTable;
    if (!algorithms.empty()) {
        options.algorithms.clear();
        for (const std::string& a : algorithms) {
            if (a == "all") {
                for (const std::string& name : bake::algorithm_names()) options.algorithms.push_back(name);
            } else {
                options.algorithms.push_back(a);
            }
        }
        // keep the first occurrence of each
        std::vector<std::string> unique;
        for (const std::string& a : options.algorithms)
            if (std::find(unique.begin(), unique.end(), a) == unique.end()) unique.push_back(a);
        options.algorithms = unique;
    }

    const bool live = !quiet && isatty(STDERR_FILENO);
    if (live) {
        options.progress = [](const std::string& algorithm, double elapsed, double limit, double best) {
            if (limit > 0)
                std::fprintf(stderr, "\r\033[K%s  %.1f s / %.0f s  best f = %.7f", algorithm.c_str(), elapsed, limit, best);
            else
                std::fprintf(stderr, "\r\033[K%s  %.1f s  best f = %.7f", algorithm.c_str(), elapsed, best);
            std::fflush(stderr);
        };
    }
    options.interrupt = &g_interrupted;
    std::signal(SIGINT, on_interrupt);

    try {
        const bake::BakeOutcome outcome = bake::bake(options);
        if (live) std::fprintf(stderr, "\r\033[K");
        if (!quiet) {
            std::fprintf(stderr, "%d vertices, %d triangles, %d corners (%dx%d image)\n", outcome.vertex_count,
                         outcome.triangle_count, outcome.corner_count, outcome.image_width, outcome.image_height);
            for (size_t k = 0; k < outcome.results.size(); ++k) {
                const vap::SearchResult& r = outcome.results[k];
                std::fprintf(stderr, "%c %-8s f = %.7f  (f1 %.4f, f2 %.4f)  %8.3f s  %s\n", k == outcome.best ? '*' : ' ',
                             r.algorithm.c_str(), r.value.f, r.value.f1, r.value.f2, r.seconds,
                             vap::stop_reason_name(r.stop_reason));
            }
            std::fprintf(stderr, "wrote %s", options.output_path.c_str());
            if (!options.report_path.empty()) std::fprintf(stderr, ", %s", options.report_path.c_str());
            if (!options.preview_path.empty()) std::fprintf(stderr, ", %s", options.preview_path.c_str());
            std::fprintf(stderr, "\n");
        }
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
