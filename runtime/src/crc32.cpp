// crc32.cpp: see crc32.h. Hand-written because the runtime takes no dependency beyond the standard library,
// GLES and stb_image; the folding constants are those of Intel's "Fast CRC Computation for Generic
// Polynomials Using PCLMULQDQ" for the reflected polynomial (as used by Linux and zlib-ng).
#include "crc32.h"

#include "seamless/seamless.h"

#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SEAM_CRC32_PCLMUL 1
#include <immintrin.h>
#endif
#if defined(__aarch64__) && defined(__linux__) && (defined(__GNUC__) || defined(__clang__))
#define SEAM_CRC32_ARMV8 1
#include <arm_acle.h>
#include <asm/hwcap.h>
#include <sys/auxv.h>
#endif

namespace seam_runtime {
namespace {

constexpr uint32_t kPolynomial = 0xEDB88320u;

// t[0] is the byte-at-a-time table; t[k][b] is the CRC of byte b followed by k zero bytes.
struct Slice8Tables {
    uint32_t t[8][256];
    constexpr Slice8Tables() : t() {
        for (uint32_t i = 0; i < 256; ++i) {
            uint32_t c = i;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? kPolynomial ^ (c >> 1) : c >> 1;
            t[0][i] = c;
        }
        for (int k = 1; k < 8; ++k)
            for (int i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFF];
    }
};
constexpr Slice8Tables kTables{};

// On the complemented register, as all the paths below.
uint32_t slice8_raw(uint32_t crc, const uint8_t* p, size_t n) {
    const auto& t = kTables.t;
    for (; n >= 8; p += 8, n -= 8) {
        uint32_t lo, hi;
        memcpy(&lo, p, 4);  // little-endian words (seam_reader.cpp refuses big-endian hosts)
        memcpy(&hi, p + 4, 4);
        lo ^= crc;
        crc = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^ t[4][lo >> 24] ^
              t[3][hi & 0xFF] ^ t[2][(hi >> 8) & 0xFF] ^ t[1][(hi >> 16) & 0xFF] ^ t[0][hi >> 24];
    }
    for (; n > 0; ++p, --n) crc = t[0][(crc ^ *p) & 0xFF] ^ (crc >> 8);
    return crc;
}

#if SEAM_CRC32_PCLMUL
bool have_pclmul() { return __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse4.1"); }

#define SEAM_PCLMUL_TARGET __attribute__((target("pclmul,sse4.1")))

SEAM_PCLMUL_TARGET inline __m128i load16(const uint8_t* q) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(q)); }

// x * x^(k bits) folded onto the next 128 bits: both halves of x carry-less multiplied by their constant.
SEAM_PCLMUL_TARGET inline __m128i fold(__m128i x, __m128i k, __m128i next) {
    return _mm_xor_si128(_mm_xor_si128(_mm_clmulepi64_si128(x, k, 0x00), _mm_clmulepi64_si128(x, k, 0x11)), next);
}

// Folds 64 bytes at a time into four 128-bit lanes, then one lane, then Barrett-reduces to 32 bits.
// Requires n >= 64 and n % 16 == 0.
SEAM_PCLMUL_TARGET uint32_t pclmul_raw(uint32_t crc, const uint8_t* p, size_t n) {
    const __m128i k1k2 = _mm_set_epi64x(0x1c6e41596, 0x154442bd4);
    const __m128i k3k4 = _mm_set_epi64x(0x0ccaa009e, 0x1751997d0);
    const __m128i k5 = _mm_set_epi64x(0, 0x163cd6124);
    const __m128i poly_mu = _mm_set_epi64x(0x1f7011641, 0x1db710641);
    const __m128i mask32 = _mm_set_epi32(0, 0, 0, -1);
    __m128i x1 = _mm_xor_si128(load16(p), _mm_cvtsi32_si128(static_cast<int>(crc)));
    __m128i x2 = load16(p + 16), x3 = load16(p + 32), x4 = load16(p + 48);
    p += 64;
    n -= 64;
    for (; n >= 64; p += 64, n -= 64) {
        x1 = fold(x1, k1k2, load16(p));
        x2 = fold(x2, k1k2, load16(p + 16));
        x3 = fold(x3, k1k2, load16(p + 32));
        x4 = fold(x4, k1k2, load16(p + 48));
    }
    x1 = fold(x1, k3k4, x2);
    x1 = fold(x1, k3k4, x3);
    x1 = fold(x1, k3k4, x4);
    for (; n >= 16; p += 16, n -= 16) x1 = fold(x1, k3k4, load16(p));
    // 128 -> 64 bits (appending 32 zero bits), then 64 -> 32 by Barrett reduction.
    x1 = _mm_xor_si128(_mm_clmulepi64_si128(x1, k3k4, 0x10), _mm_srli_si128(x1, 8));
    x1 = _mm_xor_si128(_mm_clmulepi64_si128(_mm_and_si128(x1, mask32), k5, 0x00), _mm_srli_si128(x1, 4));
    __m128i t = _mm_clmulepi64_si128(_mm_and_si128(x1, mask32), poly_mu, 0x10);
    t = _mm_clmulepi64_si128(_mm_and_si128(t, mask32), poly_mu, 0x00);
    return static_cast<uint32_t>(_mm_extract_epi32(_mm_xor_si128(x1, t), 1));
}
#endif

#if SEAM_CRC32_ARMV8
bool have_armv8_crc() { return (getauxval(AT_HWCAP) & HWCAP_CRC32) != 0; }

__attribute__((target("+crc"))) uint32_t armv8_raw(uint32_t crc, const uint8_t* p, size_t n) {
    for (; n >= 32; p += 32, n -= 32) {
        uint64_t w[4];
        memcpy(w, p, sizeof w);
        crc = __crc32d(__crc32d(__crc32d(__crc32d(crc, w[0]), w[1]), w[2]), w[3]);
    }
    for (; n >= 8; p += 8, n -= 8) {
        uint64_t w;
        memcpy(&w, p, 8);
        crc = __crc32d(crc, w);
    }
    for (; n > 0; ++p, --n) crc = __crc32b(crc, *p);
    return crc;
}
#endif

}  // namespace

uint32_t crc32_slice8(uint32_t crc, const uint8_t* data, size_t size) { return ~slice8_raw(~crc, data, size); }

const char* crc32_method() {
#if SEAM_CRC32_PCLMUL
    if (have_pclmul()) return "pclmul";
#endif
#if SEAM_CRC32_ARMV8
    if (have_armv8_crc()) return "armv8-crc";
#endif
    return "slice-by-8";
}

}  // namespace seam_runtime

extern "C" uint32_t seam_crc32(uint32_t crc, const void* data, size_t size) {
    if (!data) return crc;  // a caller's bug: as no bytes
    const uint8_t* p = static_cast<const uint8_t*>(data);
    uint32_t c = ~crc;
#if SEAM_CRC32_PCLMUL
    if (size >= 64 && seam_runtime::have_pclmul()) {
        const size_t folded = size & ~static_cast<size_t>(15);
        c = seam_runtime::pclmul_raw(c, p, folded);
        p += folded;
        size -= folded;
    }
#endif
#if SEAM_CRC32_ARMV8
    if (size >= 8 && seam_runtime::have_armv8_crc()) return ~seam_runtime::armv8_raw(c, p, size);
#endif
    return ~seam_runtime::slice8_raw(c, p, size);
}
