// load_bench: the whole load of a ~600 KB .seam (a 100 x 100 grid, 10,000 vertices) through the public API
// only, so that scripts/bench-load can build it against an older reader too and compare both in one run.
//   load_bench [N]   prints: bytes, then GB/s of seam_asset_load_memory + seam_asset_free, copied and borrowed
//   load_bench --compact FILE   loads a compact FILE (best of 31): GB/s of decoded output (the arrays the API returns:
//                               36 B a vertex + 12 B a triangle), and memcpy of as many bytes, in one run
//   load_bench --write-compact N FILE   (built with SEAM_BENCH_WRITE_COMPACT: the baker's encoder, host only)
//                               writes the compact file of an N x N grid (64 corners) for --compact
#include "io/seam_writer.h"
#include "seam_samples.h"
#include "seamless/seamless.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#ifdef SEAM_BENCH_WRITE_COMPACT
#include "compact_samples.h"
#include "io/seam_compact.h"
#include <cstdio>
#endif

namespace {

// Best of `repeats` runs of `calls` calls of f, in seconds a call.
template <typename F>
double best_seconds(int calls, F f, int repeats = 7) {
    double best = 1e30;
    for (int repeat = 0; repeat < repeats; ++repeat) {
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < calls; ++i) f();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / calls);
    }
    return best;
}

int compact_bench(const char* path) {
    FILE* in = fopen(path, "rb");
    if (!in || fseek(in, 0, SEEK_END) != 0) return 2;
    const long length = ftell(in);
    if (length <= 0 || fseek(in, 0, SEEK_SET) != 0) return 2;
    std::vector<uint32_t> aligned((static_cast<size_t>(length) + 3) / 4);  // aligned, as a host reads a file
    const size_t size = fread(aligned.data(), 1, static_cast<size_t>(length), in);
    fclose(in);
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    if (seam_asset_load_memory(aligned.data(), size, nullptr, &asset, &d) != SEAM_OK) {
        fprintf(stderr, "load_bench: %s\n", d.message);
        return 1;
    }
    seam_info info;
    seam_asset_get_info(asset, &info);
    seam_asset_free(asset);
    const size_t decoded = static_cast<size_t>(info.vertex_count) * 36 + static_cast<size_t>(info.triangle_count) * 12;
    // Short timed windows, many of them: on a shared machine the best window is the one nobody preempted.
    const int calls = std::max(2, static_cast<int>(2e7 / static_cast<double>(decoded)));
    const double load = best_seconds(calls, [&] {
        seam_asset* a = nullptr;
        if (seam_asset_load_memory(aligned.data(), size, nullptr, &a, nullptr) != SEAM_OK) exit(1);
        seam_asset_free(a);
    }, 31);
    std::vector<uint8_t> from(decoded, 1), to(decoded);
    const double copy = best_seconds(calls, [&] {
        memcpy(to.data(), from.data(), decoded);
        asm volatile("" : : "r"(to.data()) : "memory");
    }, 31);
    printf("%zu bytes, %u vertices, %u triangles, %zu decoded bytes: load %.3f GB/s decoded (%.1f us), memcpy %.3f GB/s (%.1f us)\n",
           size, info.vertex_count, info.triangle_count, decoded, decoded / load / 1e9, load * 1e6, decoded / copy / 1e9, copy * 1e6);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 3 && strcmp(argv[1], "--compact") == 0) return compact_bench(argv[2]);
#ifdef SEAM_BENCH_WRITE_COMPACT
    if (argc == 4 && strcmp(argv[1], "--write-compact") == 0) {
        const std::vector<uint8_t> file = seamless::bake::encode_seam(
            seamless::bake::make_compact(seamless::testing::mappable_grid_contents(std::max(2, atoi(argv[2])), 0.5f, 1024, 8)).contents);
        FILE* out = fopen(argv[3], "wb");
        if (!out || fwrite(file.data(), 1, file.size(), out) != file.size() || fclose(out) != 0) return 2;
        return 0;
    }
#endif
    const int n = argc > 1 ? std::max(2, atoi(argv[1])) : 100;
    const std::vector<uint8_t> file = seamless::bake::encode_seam(seamless::testing::grid_contents(n, 0.5f, 6.28f, 6.28f, 256));
    std::vector<uint32_t> aligned((file.size() + 3) / 4);  // as a host reads a file: aligned, so BORROW applies
    memcpy(aligned.data(), file.data(), file.size());
    const int calls = std::max(10, static_cast<int>(1e8 / static_cast<double>(file.size())));
    printf("%zu bytes", file.size());
    for (uint32_t flags : {0u, static_cast<uint32_t>(SEAM_LOAD_BORROW)}) {
        seam_load_options options{};
        options.flags = flags;
        double best = 1e30;
        for (int repeat = 0; repeat < 7; ++repeat) {
            const auto start = std::chrono::steady_clock::now();
            for (int i = 0; i < calls; ++i) {
                seam_asset* asset = nullptr;
                if (seam_asset_load_memory(aligned.data(), file.size(), &options, &asset, nullptr) != SEAM_OK) return 1;
                seam_asset_free(asset);
            }
            best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / calls);
        }
        printf("  %s %.3f GB/s (%.1f us)", flags ? "borrowed" : "copied", static_cast<double>(file.size()) / best / 1e9,
               best * 1e6);
    }
    printf("\n");
    return 0;
}
