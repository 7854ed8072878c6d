// crc32.h: the format's CRC-32 (zlib's: reflected polynomial 0xEDB88320, initial and final complement),
// behind seam_crc32 (seamless.h). Three interchangeable ways to compute it, chosen per call by what the CPU
// has: carry-less multiply folding (x86-64 with PCLMULQDQ and SSE4.1), the CRC32 instructions (AArch64 with
// the CRC extension), and slice-by-8 tables anywhere else. All give the same value for every input.
#ifndef SEAMLESS_CRC32_H
#define SEAMLESS_CRC32_H

#include <cstddef>
#include <cstdint>

namespace seam_runtime {

// The portable path (also the reference for the others' tests).
uint32_t crc32_slice8(uint32_t crc, const uint8_t* data, size_t size);

// Whether this CPU runs a faster path than crc32_slice8, and its name ("pclmul", "armv8-crc", "slice-by-8").
const char* crc32_method();

}  // namespace seam_runtime

#endif
