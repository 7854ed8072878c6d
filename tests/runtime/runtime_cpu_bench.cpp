// runtime_cpu_bench: the runtime's CPU costs for docs/BENCHMARKS.md (not a test; no timing is asserted
// anywhere): loading a .seam (CRC-32 and validation), CPU interpolation and the player. Needs no GL, so it
// runs under qemu as well (scripts/cross-test). Grids made with the .seam writer:
//   runtime_cpu_bench [LOAD_N [INTERPOLATE_N]]   (defaults 100: 10,000 vertices, ~600 KB; 1024)
#include "crc32.h"
#include "io/seam_writer.h"
#include "seam_samples.h"
#include "seamless/seamless.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

double seconds_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best of `repeats` runs of `calls` calls of f(i), in seconds per call.
template <class F>
double best_per_call(int repeats, int calls, F f) {
    double best = 1e30;
    for (int r = 0; r < repeats; ++r) {
        const double start = seconds_now();
        for (int i = 0; i < calls; ++i) f(i);
        best = std::min(best, (seconds_now() - start) / calls);
    }
    return best;
}

std::vector<uint8_t> grid_seam(int n) {
    return seamless::bake::encode_seam(seamless::testing::grid_contents(n, 0.5f, 6.28f, 6.28f, 256));
}

// The byte-at-a-time CRC the reader used before (the baseline of the load figures).
uint32_t crc32_bytewise(uint32_t crc, const uint8_t* p, size_t n) {
    static uint32_t table[256];
    if (!table[1])
        for (uint32_t i = 0; i < 256; ++i) {
            uint32_t c = i;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            table[i] = c;
        }
    crc = ~crc;
    for (size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
    return ~crc;
}

}  // namespace

int main(int argc, char** argv) {
    setvbuf(stdout, nullptr, _IOLBF, 0);
    const int load_n = argc > 1 ? std::max(2, atoi(argv[1])) : 100;
    const int n = argc > 2 ? std::max(2, atoi(argv[2])) : 1024;
    volatile float sink = 0;
    volatile uint32_t crc_sink = 0;

    // ---- load ----
    const std::vector<uint8_t> file = grid_seam(load_n);
    // The buffer a host would read the file into: 16-byte aligned, so SEAM_LOAD_BORROW can point into it.
    std::vector<uint32_t> aligned((file.size() + 3) / 4);
    memcpy(aligned.data(), file.data(), file.size());
    const double bytes = static_cast<double>(file.size());
    const int calls = std::max(20, static_cast<int>(2e8 / bytes));
    printf("load: %d x %d grid, %d vertices, %.0f bytes; CRC-32 path: %s\n", load_n, load_n, load_n * load_n, bytes,
           seam_runtime::crc32_method());
    const auto gbps = [&](double seconds) { return bytes / seconds / 1e9; };
    double s = best_per_call(7, calls, [&](int) { crc_sink = crc_sink + seam_crc32(0, aligned.data(), file.size()); });
    const double crc_fast = s;
    printf("  seam_crc32 of the whole file:            %8.1f us  %6.2f GB/s\n", s * 1e6, gbps(s));
    s = best_per_call(7, calls / 4, [&](int) {
        crc_sink = crc_sink + seam_runtime::crc32_slice8(0, reinterpret_cast<const uint8_t*>(aligned.data()), file.size());
    });
    printf("  slice-by-8 CRC-32 (portable path):       %8.1f us  %6.2f GB/s\n", s * 1e6, gbps(s));
    s = best_per_call(5, calls / 16, [&](int) {
        crc_sink = crc_sink + crc32_bytewise(0, reinterpret_cast<const uint8_t*>(aligned.data()), file.size());
    });
    const double crc_old = s;
    printf("  byte-at-a-time CRC-32 (before):          %8.1f us  %6.2f GB/s  (%.1fx slower than seam_crc32)\n", s * 1e6,
           gbps(s), crc_old / crc_fast);
    for (int borrow = 0; borrow < 2; ++borrow) {
        seam_load_options options{};
        options.flags = borrow ? static_cast<uint32_t>(SEAM_LOAD_BORROW) : 0u;
        bool ok = true;
        s = best_per_call(7, calls, [&](int) {
            seam_asset* asset = nullptr;
            ok = ok && seam_asset_load_memory(aligned.data(), file.size(), &options, &asset, nullptr) == SEAM_OK;
            seam_asset_free(asset);
        });
        if (!ok) {
            fprintf(stderr, "the grid does not load\n");
            return 1;
        }
        printf("  seam_asset_load_memory + free%s %8.1f us  %6.2f GB/s\n", borrow ? ", BORROW:   " : ":           ",
               s * 1e6, gbps(s));
    }

    // ---- CPU interpolation and the player ----
    const std::vector<uint8_t> big = grid_seam(n);
    seam_asset* asset = nullptr;
    if (seam_asset_load_memory(big.data(), big.size(), nullptr, &asset, nullptr) != SEAM_OK) return 1;
    const size_t m = static_cast<size_t>(n) * n;
    std::vector<float> out(m * 3), keys(m);
    seam_stagger_desc sd{};
    sd.source = SEAM_STAGGER_HEIGHT;
    seam_stagger_keys(asset, &sd, keys.data(), nullptr);
    printf("interpolation: %zu vertices\n", m);
    seam_frame f{};
    f.easing = seam_easing_linear();
    const int frames = std::max(10, static_cast<int>(200000000 / m / 20));
    s = best_per_call(5, frames, [&](int i) {
        f.progress = (i % 100) / 100.0f;
        seam_interpolate(asset, &f, nullptr, out.data());
        sink = sink + out[i % (m * 3)];
    });
    printf("  seam_interpolate, no stagger:            %.3f ns per vertex (%.2f ms per frame)\n", s * 1e9 / m, s * 1e3);
    f.easing = seam_easing_from_preset(SEAM_EASE_IN_OUT);
    f.stagger = 0.5f;
    s = best_per_call(3, std::max(3, frames / 10), [&](int i) {
        f.progress = (i % 100) / 100.0f;
        seam_interpolate(asset, &f, keys.data(), out.data());
        sink = sink + out[i % (m * 3)];
    });
    printf("  seam_interpolate, stagger + ease-in-out: %.3f ns per vertex (cubic-bezier solved per vertex)\n", s * 1e9 / m);
    f.easing = seam_easing_smoothstep();
    s = best_per_call(3, std::max(3, frames / 10), [&](int i) {
        f.progress = (i % 100) / 100.0f;
        seam_interpolate(asset, &f, keys.data(), out.data());
        sink = sink + out[i % (m * 3)];
    });
    printf("  seam_interpolate, stagger + smoothstep:  %.3f ns per vertex\n", s * 1e9 / m);
    seam_asset_free(asset);

    seam_player p;
    const seam_easing e = seam_easing_from_preset(SEAM_EASE);
    seam_player_init(&p, 0.3f, &e);
    s = best_per_call(5, 1000000, [&](int i) {
        if (i % 30 == 0) seam_player_play(&p, (i / 30) % 2 ? SEAM_REVERSE : SEAM_FORWARD);
        seam_player_advance(&p, 1.0f / 60);
        sink = sink + seam_player_value(&p);
    });
    printf("seam_player_advance + seam_player_value (ease): %.1f ns per call\n", s * 1e9);
    return sink == 12345.0f && crc_sink == 1;
}
