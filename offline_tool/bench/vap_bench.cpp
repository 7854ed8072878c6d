// vap_bench.cpp: measures the solver on cases of the thesis' sizes (Table 5.1: Cross 24, Dodecahedron 20,
// Plane 3,745, Map 9,364 vertices), each algorithm with the incremental evaluators and with --eval full,
// in one run, and prints a Markdown table. Speed is compared as moves evaluated per second, so a full
// evaluation that hits its time limit still gives a ratio. Usage:
//   seamless-vap-bench [--full-limit SECONDS] [--limit SECONDS] [--cases cross,dodecahedron,plane,map]
//   seamless-vap-bench --write-cases DIR   (writes DIR/NAME.obj and DIR/NAME.corners.json for seamless-bake)
#include "corners/image_corners.h"
#include "io/obj_mesh.h"
#include "vap/algorithm_table.h"
#include "vap/thread_pool.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace seamless;

namespace {

struct Case {
    std::string name;
    std::vector<double> corners, positions;
};

// A terrain-like height field of `m` vertices over a grid (the Plane and Map cases' kind: a flat picture
// that rises into relief), and `n` corners spread over a 256 x 256 image.
Case height_field(const std::string& name, int columns, int rows, int extra, int n, unsigned seed) {
    Case c{name, {}, {}};
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            const double x = 4.0 * i / (columns - 1) - 2, y = 4.0 * j / (rows - 1) - 2;
            const double z = 0.3 * std::sin(3 * x) * std::cos(2 * y) + ((std::fabs(x) < 0.7 && std::fabs(y) < 0.7) ? 0.5 : 0);
            c.positions.insert(c.positions.end(), {x, y, z});
        }
    for (int k = 0; k < extra; ++k)  // "buildings": tops above the grid
        c.positions.insert(c.positions.end(), {4 * unit(rng) - 2, 4 * unit(rng) - 2, 0.6 + unit(rng)});
    for (int k = 0; k < n; ++k) c.corners.insert(c.corners.end(), {255 * unit(rng), 255 * unit(rng)});
    return c;
}

// A regular dodecahedron (20 vertices), its image the orthographic projection of a turned copy.
Case dodecahedron() {
    const double p = (1 + std::sqrt(5.0)) / 2, q = 1 / p;
    std::vector<double> v;
    for (int a : {-1, 1})
        for (int b : {-1, 1})
            for (int d : {-1, 1}) v.insert(v.end(), {double(a), double(b), double(d)});
    for (int a : {-1, 1})
        for (int b : {-1, 1}) {
            v.insert(v.end(), {0, a * q, b * p});
            v.insert(v.end(), {a * q, b * p, 0});
            v.insert(v.end(), {a * p, 0, b * q});
        }
    Case c{"dodecahedron", {}, v};
    const double t = 0.35, s = 0.2;  // turn about x then y, so no two vertices project together
    for (size_t i = 0; i < v.size(); i += 3) {
        const double y1 = v[i + 1] * std::cos(t) - v[i + 2] * std::sin(t), z1 = v[i + 1] * std::sin(t) + v[i + 2] * std::cos(t);
        const double x2 = v[i] * std::cos(s) + z1 * std::sin(s);
        c.corners.insert(c.corners.end(), {128 + 60 * x2, 128 - 60 * y1});
    }
    return c;
}

Case cross(const std::string& examples) {
    const bake::Mesh mesh = bake::load_obj_mesh(examples + "/cross/cross.obj");
    const bake::LoadedImage image = bake::load_image(examples + "/cross/cross.png");
    return {"cross", bake::detect_corners(image, bake::CornerOptions{}).corners, mesh.positions};
}

// The case as files seamless-bake reads: the vertices as an OBJ (no faces) and the corners as JSON.
void write_case(const Case& c, const std::string& dir) {
    std::FILE* obj = std::fopen((dir + "/" + c.name + ".obj").c_str(), "w");
    std::FILE* json = std::fopen((dir + "/" + c.name + ".corners.json").c_str(), "w");
    if (!obj || !json) {
        std::fprintf(stderr, "seamless-vap-bench: cannot write into %s\n", dir.c_str());
        std::exit(1);
    }
    for (size_t i = 0; i < c.positions.size(); i += 3)
        std::fprintf(obj, "v %.17g %.17g %.17g\n", c.positions[i], c.positions[i + 1], c.positions[i + 2]);
    std::fprintf(json, "{\"corners\": [");
    for (size_t k = 0; k < c.corners.size(); k += 2)
        std::fprintf(json, "%s[%.17g, %.17g]", k ? ", " : "", c.corners[k], c.corners[k + 1]);
    std::fprintf(json, "]}\n");
    std::fclose(obj);
    std::fclose(json);
}

double moves_per_second(const vap::SearchResult& r) { return r.seconds > 0 ? r.moves_evaluated / r.seconds : 0; }

}  // namespace

int main(int argc, char** argv) {
    double full_limit = 10, limit = 0;
    std::string wanted = "cross,dodecahedron,plane,map", write_dir;
    for (int k = 1; k + 1 < argc; k += 2) {
        if (!std::strcmp(argv[k], "--full-limit")) full_limit = std::atof(argv[k + 1]);
        else if (!std::strcmp(argv[k], "--limit")) limit = std::atof(argv[k + 1]);
        else if (!std::strcmp(argv[k], "--cases")) wanted = argv[k + 1];
        else if (!std::strcmp(argv[k], "--write-cases")) write_dir = argv[k + 1];
    }
    std::vector<Case> cases;
    if (wanted.find("cross") != std::string::npos) cases.push_back(cross(SEAMLESS_EXAMPLES_DIR));
    if (wanted.find("dodecahedron") != std::string::npos) cases.push_back(dodecahedron());
    if (wanted.find("plane") != std::string::npos) cases.push_back(height_field("plane", 107, 35, 0, 35, 1));
    if (wanted.find("map") != std::string::npos) cases.push_back(height_field("map", 96, 97, 52, 35, 2));

    if (!write_dir.empty()) {
        for (const Case& c : cases) write_case(c, write_dir);
        return 0;
    }

    vap::ThreadPool pool(0);
    std::printf("| case | m | n | algorithm | f | seconds | stop | moves evaluated | moves/s | full: moves/s (stop) | speed-up |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Case& c : cases) {
        const vap::Instance instance(c.corners, c.positions, vap::InstanceOptions{});
        const vap::Assignment start = vap::greedy_assignment(instance);
        for (const vap::AlgorithmEntry& entry : vap::algorithm_table()) {
            if (!entry.searches) continue;
            const char* algorithm = entry.name;
            vap::SearchResult results[2];
            for (int full = 0; full < 2; ++full) {
                vap::SearchContext context;
                context.pool = &pool;
                context.evaluator = full ? vap::EvaluatorKind::Full : vap::EvaluatorKind::GainTable;
                context.limits.time_limit_seconds = full ? full_limit : limit;
                results[full] = entry.run(instance, start, context, vap::AlgorithmOptions{});
            }
            const vap::SearchResult& r = results[0];
            const double fast = moves_per_second(r), slow = moves_per_second(results[1]);
            std::printf("| %s | %d | %d | %s | %.7f | %.3f | %s | %llu | %.3g | %.3g (%s) | %.0fx |\n", c.name.c_str(),
                        instance.vertex_count(), instance.corner_count(), algorithm, r.value.f, r.seconds,
                        vap::stop_reason_name(r.stop_reason), static_cast<unsigned long long>(r.moves_evaluated), fast,
                        slow, vap::stop_reason_name(results[1].stop_reason), slow > 0 ? fast / slow : 0.0);
            std::fflush(stdout);
        }
    }

    // Threads: the gain table's build and a best-improvement descent on the Map case, 1 vs all cores.
    if (!cases.empty()) {
        const Case& c = cases.back();
        const vap::Instance instance(c.corners, c.positions, vap::InstanceOptions{});
        const vap::Assignment start = vap::greedy_assignment(instance);
        double seconds[2] = {0, 0};
        vap::Assignment found[2];
        for (int k = 0; k < 2; ++k) {
            vap::ThreadPool threads(k == 0 ? 1 : 0);
            vap::SearchContext context;
            context.pool = &threads;
            const vap::SearchResult r = vap::local_search_best(instance, start, context);
            seconds[k] = r.seconds;
            found[k] = r.assignment;
        }
        std::printf("\nls-best on %s: 1 thread %.3f s, %d threads %.3f s: %.2fx; same assignment: %s\n", c.name.c_str(),
                    seconds[0], pool.size(), seconds[1], seconds[0] / seconds[1], found[0] == found[1] ? "yes" : "NO");
    }
    return 0;
}
