// load_bench: the whole load of a ~600 KB .seam (a 100 x 100 grid, 10,000 vertices) through the public API
// only, so that scripts/bench-load can build it against an older reader too and compare both in one run.
//   load_bench [N]   prints: bytes, then GB/s of seam_asset_load_memory + seam_asset_free, copied and borrowed
#include "io/seam_writer.h"
#include "seam_samples.h"
#include "seamless/seamless.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

int main(int argc, char** argv) {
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
