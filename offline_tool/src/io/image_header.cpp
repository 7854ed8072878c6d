// image_header.cpp: header readers for the image formats the baker accepts (image_header.h). Each one reads
// the very fields its OpenCV 4.6 decoder (libpng, libjpeg, libwebp, OpenCV's own BMP and PNM readers)
// sizes the decoded image by, so that the size checked here is the size a decode allocates for.
#include "io/image_header.h"

#include "seamless/seamless.h"  // seam_crc32: PNG's CRC is the same CRC-32

#include <algorithm>
#include <cctype>
#include <string>

namespace seamless::bake {

namespace {

// Bounds-checked reads: false when [offset, offset + n) is not inside the buffer.
struct Bytes {
    const uint8_t* data;
    size_t size;
    bool has(size_t offset, size_t n) const { return offset <= size && n <= size - offset; }
    uint32_t be16(size_t o) const { return static_cast<uint32_t>(data[o]) << 8 | data[o + 1]; }
    uint32_t be32(size_t o) const { return be16(o) << 16 | be16(o + 2); }
    uint32_t le16(size_t o) const { return static_cast<uint32_t>(data[o + 1]) << 8 | data[o]; }
    uint32_t le24(size_t o) const { return le16(o) | static_cast<uint32_t>(data[o + 2]) << 16; }
    uint32_t le32(size_t o) const { return le16(o) | le16(o + 2) << 16; }
    bool starts_with(const char* text, size_t n) const {
        if (!has(0, n)) return false;
        for (size_t i = 0; i < n; ++i)
            if (data[i] != static_cast<uint8_t>(text[i])) return false;
        return true;
    }
};

bool fail(std::string* problem, const std::string& what) {
    *problem = what;
    return false;
}

bool set_size(ImageHeader* header, ImageFormat format, uint64_t width, uint64_t height, std::string* problem) {
    if (width == 0 || height == 0)
        return fail(problem, std::string(image_format_name(format)) + " header: the image is " + std::to_string(width) +
                                 "x" + std::to_string(height) + " pixels");
    header->format = format;
    header->width = width;
    header->height = height;
    return true;
}

// libpng's default user limits (PNG_USER_WIDTH_MAX, PNG_USER_HEIGHT_MAX; OpenCV sets no others): a wider or
// taller PNG is one libpng refuses to decode, however few its pixels.
constexpr uint32_t kLibpngLargestSide = 1000000;
// libjpeg's JPEG_MAX_DIMENSION: a side above it is refused by the decoder.
constexpr uint32_t kLibjpegLargestSide = 65500;

// PNG: the IHDR chunk must come first (libpng refuses anything else): width and height, big-endian, < 2^31,
// and within libpng's limits.
bool read_png(const Bytes& b, ImageHeader* header, std::string* problem) {
    if (!b.has(8, 8 + 13) || b.be32(8) != 13 || !Bytes{b.data + 12, 4}.starts_with("IHDR", 4))
        return fail(problem, "PNG header: no IHDR chunk after the signature");
    const uint32_t width = b.be32(16), height = b.be32(20);
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width > 0x7fffffffu || height > 0x7fffffffu) return fail(problem, "PNG header: a side above 2^31 - 1 (" + size + ")");
    if (width > kLibpngLargestSide || height > kLibpngLargestSide)
        return fail(problem, "PNG header: the image is " + size + " pixels; libpng decodes at most " +
                                 std::to_string(kLibpngLargestSide) + " columns and " + std::to_string(kLibpngLargestSide) +
                                 " rows (its default limits): split the image or save it with shorter sides");
    return set_size(header, ImageFormat::Png, width, height, problem);
}

// JPEG: markers after SOI, as libjpeg's next_marker() reads them (bytes before a 0xFF are skipped, 0xFF fill
// bytes too) up to the first frame header (SOFn), whose height and width it sizes the image by.
bool read_jpeg(const Bytes& b, ImageHeader* header, std::string* problem) {
    size_t at = 2;
    for (;;) {
        while (at < b.size && b.data[at] != 0xFF) ++at;
        while (at < b.size && b.data[at] == 0xFF) ++at;
        if (at >= b.size) return fail(problem, "JPEG header: the file ends before a frame header (SOF)");
        const uint8_t marker = b.data[at++];
        const bool standalone = marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7);
        if (standalone) continue;
        if (marker == 0xD8 || marker == 0xD9 || marker == 0xDA)
            return fail(problem, "JPEG header: no frame header (SOF) before the image data");
        if (!b.has(at, 2)) return fail(problem, "JPEG header: a marker segment is cut short");
        const uint32_t length = b.be16(at);
        if (length < 2) return fail(problem, "JPEG header: a marker segment has length " + std::to_string(length));
        const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (frame) {
            if (length < 8 || !b.has(at, 8)) return fail(problem, "JPEG header: the frame header (SOF) is cut short");
            const uint32_t width = b.be16(at + 5), height = b.be16(at + 3);
            if (width > kLibjpegLargestSide || height > kLibjpegLargestSide)
                return fail(problem, "JPEG header: the image is " + std::to_string(width) + "x" + std::to_string(height) +
                                         " pixels; libjpeg decodes at most " + std::to_string(kLibjpegLargestSide) +
                                         " a side (JPEG_MAX_DIMENSION)");
            return set_size(header, ImageFormat::Jpeg, width, height, problem);
        }
        if (!b.has(at, length)) return fail(problem, "JPEG header: a marker segment runs past the end of the file");
        at += length;
    }
}

// BMP: OpenCV's reader takes int32 width and height from a BITMAPINFOHEADER (or larger, size >= 36; a
// negative height means top-down rows) or uint16 ones from an OS/2 BITMAPCOREHEADER (size 12).
bool read_bmp(const Bytes& b, ImageHeader* header, std::string* problem) {
    if (!b.has(14, 4)) return fail(problem, "BMP header: cut short");
    const uint32_t info_size = b.le32(14);
    if (info_size == 12) {
        if (!b.has(18, 4)) return fail(problem, "BMP header: cut short");
        return set_size(header, ImageFormat::Bmp, b.le16(18), b.le16(20), problem);
    }
    if (info_size < 36 || !b.has(18, 8)) return fail(problem, "BMP header: unknown info header of " + std::to_string(info_size) + " bytes");
    const int64_t width = static_cast<int32_t>(b.le32(18)), height = static_cast<int32_t>(b.le32(22));
    if (width < 0) return fail(problem, "BMP header: negative width " + std::to_string(width));
    return set_size(header, ImageFormat::Bmp, static_cast<uint64_t>(width), static_cast<uint64_t>(height < 0 ? -height : height),
                    problem);
}

// WebP (RIFF "WEBP"): the first chunk, as libwebp's WebPGetFeatures reads it: VP8X (extended: the canvas,
// 24-bit sides minus one), VP8L (lossless: 14-bit sides minus one after the 0x2F signature) or "VP8 "
// (lossy: 14-bit sides after the 3-byte frame tag and the 9D 01 2A start code).
bool read_webp(const Bytes& b, ImageHeader* header, std::string* problem) {
    if (!b.has(12, 8)) return fail(problem, "WebP header: cut short");
    const Bytes chunk{b.data + 12, 4};
    if (chunk.starts_with("VP8X", 4)) {
        if (!b.has(20, 10)) return fail(problem, "WebP header: the VP8X chunk is cut short");
        return set_size(header, ImageFormat::WebP, b.le24(24) + 1ull, b.le24(27) + 1ull, problem);
    }
    if (chunk.starts_with("VP8L", 4)) {
        if (!b.has(20, 5) || b.data[20] != 0x2F) return fail(problem, "WebP header: the VP8L chunk has no signature");
        const uint32_t bits = b.le32(21);
        return set_size(header, ImageFormat::WebP, (bits & 0x3FFF) + 1ull, ((bits >> 14) & 0x3FFF) + 1ull, problem);
    }
    if (chunk.starts_with("VP8 ", 4)) {
        if (!b.has(20, 10) || b.data[23] != 0x9D || b.data[24] != 0x01 || b.data[25] != 0x2A)
            return fail(problem, "WebP header: the VP8 chunk has no start code");
        return set_size(header, ImageFormat::WebP, b.le16(26) & 0x3FFF, b.le16(28) & 0x3FFF, problem);
    }
    return fail(problem, "WebP header: the first chunk is not VP8X, VP8L or VP8");
}

// PNM (P1-P6): width and height as ASCII decimals after the magic, blanks and '#' comments between them,
// as OpenCV's PxM reader reads them.
bool read_pnm(const Bytes& b, ImageHeader* header, std::string* problem) {
    size_t at = 2;
    uint64_t sides[2] = {0, 0};
    for (uint64_t& side : sides) {
        for (;;) {
            while (at < b.size && std::isspace(b.data[at])) ++at;
            if (at < b.size && b.data[at] == '#') {
                while (at < b.size && b.data[at] != '\n' && b.data[at] != '\r') ++at;
                continue;
            }
            break;
        }
        if (at >= b.size || !std::isdigit(b.data[at])) return fail(problem, "PNM header: width and height are not numbers");
        while (at < b.size && std::isdigit(b.data[at])) {
            side = side * 10 + static_cast<uint64_t>(b.data[at++] - '0');
            if (side > 0x7fffffffu) return fail(problem, "PNM header: a side above 2^31 - 1");
        }
        if (at >= b.size) return fail(problem, "PNM header: cut short");  // a number ends at a delimiter
    }
    return set_size(header, ImageFormat::Pnm, sides[0], sides[1], problem);
}

}  // namespace

const char* image_format_name(ImageFormat format) {
    switch (format) {
        case ImageFormat::Png: return "PNG";
        case ImageFormat::Jpeg: return "JPEG";
        case ImageFormat::Bmp: return "BMP";
        case ImageFormat::WebP: return "WebP";
        case ImageFormat::Pnm: return "PNM";
    }
    return "?";
}

bool check_png_chunks(const uint8_t* bytes, size_t size, std::string* problem) {
    const Bytes b{bytes, size};
    size_t at = 8;  // past the signature
    for (int index = 1;; ++index) {
        if (!b.has(at, 8))
            return fail(problem, "PNG: the file ends after " + std::to_string(at) + " bytes, before its IEND chunk: truncated?");
        const uint32_t length = b.be32(at);
        char type[5] = {0, 0, 0, 0, 0};
        for (int k = 0; k < 4; ++k) {
            const uint8_t c = bytes[at + 4 + k];
            type[k] = std::isalpha(c) ? static_cast<char>(c) : '?';
        }
        const std::string name = "chunk " + std::to_string(index) + " (" + type + ") at byte " + std::to_string(at);
        if (length > 0x7fffffffu) return fail(problem, "PNG: " + name + " declares " + std::to_string(length) + " bytes (at most 2^31 - 1)");
        if (!b.has(at + 8, static_cast<size_t>(length) + 4))
            return fail(problem, "PNG: the file ends inside " + name + ", which needs " + std::to_string(length + 12u) +
                                     " bytes of the " + std::to_string(size - at) + " left: truncated?");
        // A critical chunk's (upper-case first letter) CRC, as libpng checks it; a damaged ancillary one
        // libpng skips, and so the check does.
        const bool critical = std::isupper(static_cast<unsigned char>(type[0])) != 0;
        if (critical && seam_crc32(0, bytes + at + 4, static_cast<size_t>(length) + 4) != b.be32(at + 8 + length))
            return fail(problem, "PNG: " + name + " fails its CRC check: the file is damaged");
        if (std::string(type) == "IEND") return true;
        at += 12 + static_cast<size_t>(length);
    }
}

// An SVG file: "<svg" in its first kilobyte, after at most an XML declaration, comments or a doctype.
bool looks_like_svg(Bytes b) {
    const size_t n = std::min<size_t>(b.size, 1024);
    const std::string head(reinterpret_cast<const char*>(b.data), n);
    const size_t start = head.find_first_not_of(" \t\r\n\xEF\xBB\xBF");  // whitespace, a UTF-8 BOM
    return start != std::string::npos && head[start] == '<' && head.find("<svg") != std::string::npos;
}

// OpenCV's imdecode picks its decoder by the bytes, not by the format read here: it asks each decoder in
// turn, and DICOM's (GDCM, which asserts or allocates hundreds of MB on a crafted file) claims any file with
// "DICM" at byte 128. WebP's own decoder comes first but claims only what libwebp's stricter check of the
// first 32 bytes accepts, so such a file can be read here as a WebP and decoded as DICOM. Refused in every
// format: no image the baker reads carries that signature on purpose.
static bool carries_dicom_signature(const Bytes& b) { return b.has(128, 4) && Bytes{b.data + 128, 4}.starts_with("DICM", 4); }

bool read_image_header(const uint8_t* bytes, size_t size, ImageHeader* header, std::string* problem) {
    const Bytes b{bytes, size};
    if (carries_dicom_signature(b))
        return fail(problem, "the file carries a DICOM signature (\"DICM\" at byte 128), so the decoder could read it as "
                             "a DICOM file and not as the image it starts as: re-save it as a PNG");
    if (b.starts_with("\x89PNG\r\n\x1a\n", 8)) return read_png(b, header, problem);
    if (b.starts_with("\xFF\xD8\xFF", 3)) return read_jpeg(b, header, problem);
    if (b.starts_with("BM", 2)) return read_bmp(b, header, problem);
    if (b.starts_with("RIFF", 4) && b.has(8, 4) && Bytes{b.data + 8, 4}.starts_with("WEBP", 4))
        return read_webp(b, header, problem);
    if (b.has(0, 3) && b.data[0] == 'P' && b.data[1] >= '1' && b.data[1] <= '6' && std::isspace(b.data[2]))
        return read_pnm(b, header, problem);
    if (b.starts_with("II*\0", 4) || b.starts_with("MM\0*", 4))
        return fail(problem, "TIFF is not accepted (its decoded size depends on tiles, strips and sample formats, "
                             "not just its header): convert it to PNG");
    if (b.starts_with("GIF87a", 6) || b.starts_with("GIF89a", 6))
        return fail(problem, "GIF is not read: convert it to PNG, which keeps its palette and transparency");
    if (looks_like_svg(b))
        return fail(problem, "this is an SVG, a vector drawing: render it to a PNG first (for example rsvg-convert -w 1024 "
                             "IN.svg -o OUT.png), at the size the transition will be shown");
    return fail(problem, "not an image the baker reads: PNG, JPEG, BMP, WebP or PNM (PBM/PGM/PPM), the formats "
                         "whose size it checks before decoding");
}

}  // namespace seamless::bake
