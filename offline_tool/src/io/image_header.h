// image_header.h: an image file's format and size, read from its header without decoding anything, so
// that the baker can refuse an image too large for its memory limit before a decoder allocates for it.
// Covers the formats OpenCV decodes that the baker accepts: PNG, JPEG, BMP, WebP and PNM
// (PBM/PGM/PPM). Written by hand (no library reads the headers of all of them without decoding, and
// OpenCV 4.6 has no header-only API); each reader follows the field its OpenCV decoder sizes its buffer by.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace seamless::bake {

enum class ImageFormat { Png, Jpeg, Bmp, WebP, Pnm };

const char* image_format_name(ImageFormat format);

struct ImageHeader {
    ImageFormat format = ImageFormat::Png;
    uint64_t width = 0, height = 0;  // both >= 1 when read_image_header succeeds
    uint64_t pixels() const { return width * height; }  // < 2^64: each side < 2^32
};

// Reads the header of the `size` bytes of an image file. Returns false with the problem in *problem (no
// file name; e.g. "not an image the baker reads: PNG, ...", "PNG header: width 0") for an unknown
// format, a header cut short, or a side of 0. Safe for any bytes: every read is bounds-checked.
bool read_image_header(const uint8_t* bytes, size_t size, ImageHeader* header, std::string* problem);

// A whole PNG file's chunk structure: each chunk inside the file, the critical ones with a matching CRC
// (as libpng), up to IEND. Returns
// false with the problem (e.g. "PNG: the file ends inside chunk 2 (IDAT) at byte 33, which needs 3346 bytes
// of the 967 left: truncated?") so that a damaged file is refused by name before libpng prints its own line.
bool check_png_chunks(const uint8_t* bytes, size_t size, std::string* problem);

}  // namespace seamless::bake
