// image_header_fuzz.cpp: the fuzz target of the baker's image path (offline_tool/src/io/image_header.cpp and
// load_image in image_corners.cpp): the header checks that run before any decode. Each input is read by
// read_image_header (and a PNG by check_png_chunks) from the end of its own heap block (a read past the input is an ASan error), then
// written to a scratch file and loaded by load_image with a limit of 2^14 pixels. The contracts: a header
// that reads gives sides >= 1; load_image ends in an InputError or an image of the header's size within the
// limit, and never decodes an image the header check refused (libFuzzer's -malloc_limit_mb catches a
// decoder allocating for pixels the check did not see). A broken contract aborts.
#include "fuzz_scratch.h"
#include "corners/image_corners.h"
#include "io/image_header.h"
#include "io/input_error.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

void check(bool ok, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "image_header_fuzz: contract broken: %s\n", what);
    std::abort();
}

constexpr uint64_t kMaxPixels = 1u << 14;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace seamless::bake;
    uint8_t* copy = static_cast<uint8_t*>(std::malloc(size ? size : 1));
    if (size) std::memcpy(copy, data, size);
    ImageHeader header;
    std::string problem;
    const bool readable = read_image_header(copy, size, &header, &problem);
    if (readable && header.format == ImageFormat::Png) {
        std::string chunk_problem;
        check(check_png_chunks(copy, size, &chunk_problem) || !chunk_problem.empty(), "a refused PNG has no problem");
    }
    std::free(copy);
    check(readable ? header.width >= 1 && header.height >= 1 : !problem.empty(), "header sides or problem");

    std::FILE* file = std::fopen(fuzz_scratch_path(), "wb");
    if (!file) std::abort();
    if (size) std::fwrite(data, 1, size, file);
    std::fclose(file);
    MemoryLimits limits;
    limits.max_image_pixels = kMaxPixels;
    try {
        const LoadedImage image = load_image(fuzz_scratch_path(), limits);
        check(readable, "an image loaded although its header does not read");
        check(static_cast<uint64_t>(image.width) == header.width && static_cast<uint64_t>(image.height) == header.height,
              "decoded size differs from the header's");
        check(header.pixels() <= kMaxPixels, "an image above the pixel limit was decoded");
        check(image.gray.cols == image.width && image.gray.rows == image.height, "grey image size");
    } catch (const InputError&) {
        // the documented outcome of bad input
    }
    return 0;
}
