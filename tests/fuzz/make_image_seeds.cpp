// make_image_seeds.cpp: writes the seeds of image_header_fuzz into DIR (tests/fuzz/image_corpus): a small
// image in every format the baker accepts, encoded by OpenCV, and hand-made headers at the edges (a JPEG
// frame header after fill bytes, a PNM with comments, an OS/2 BMP header, a PNG claiming 2^31 - 1 pixels a
// side). Run: build/tests/fuzz/image_fuzz_make_seeds tests/fuzz/image_corpus
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

void write(const std::string& dir, const std::string& name, const std::vector<uint8_t>& bytes) {
    std::ofstream(dir + "/" + name, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                            static_cast<std::streamsize>(bytes.size()));
}

std::vector<uint8_t> text(const std::string& s) { return {s.begin(), s.end()}; }

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: image_fuzz_make_seeds DIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    cv::Mat colour(6, 9, CV_8UC3), alpha(5, 4, CV_8UC4), grey16(3, 7, CV_16UC1), grey(4, 4, CV_8UC1);
    cv::randu(colour, 0, 255);
    cv::randu(alpha, 0, 255);
    cv::randu(grey16, 0, 65535);
    cv::randu(grey, 0, 255);
    struct Seed {
        const char* name;
        const char* extension;
        const cv::Mat* image;
        std::vector<int> params;
    };
    const Seed seeds[] = {
        {"rgb.png", ".png", &colour, {}},      {"rgba.png", ".png", &alpha, {}},     {"grey16.png", ".png", &grey16, {}},
        {"rgb.jpg", ".jpg", &colour, {}},      {"grey.jpg", ".jpg", &grey, {}},      {"rgb.bmp", ".bmp", &colour, {}},
        {"grey.bmp", ".bmp", &grey, {}},       {"lossy.webp", ".webp", &colour, {}},
        {"lossless.webp", ".webp", &alpha, {cv::IMWRITE_WEBP_QUALITY, 101}},
        {"rgb.ppm", ".ppm", &colour, {}},      {"grey16.pgm", ".pgm", &grey16, {}},  {"bits.pbm", ".pbm", &grey, {}},
    };
    for (const Seed& s : seeds) {
        std::vector<uint8_t> bytes;
        if (!cv::imencode(s.extension, *s.image, bytes, s.params)) {
            std::fprintf(stderr, "cannot encode %s\n", s.name);
            return 1;
        }
        write(dir, s.name, bytes);
    }
    write(dir, "jpeg_fill_bytes_sof2.bin", {0xFF, 0xD8, 0xFF, 0xE0, 0, 4, 'x', 'y', 0xFF, 0xFF, 0xC2, 0, 11, 8, 0, 3, 0, 5, 1});
    write(dir, "pnm_comments.bin", text("P6\n# a comment\n 3 # width\n2\n255\n" + std::string(18, '\x7f')));
    write(dir, "bmp_os2_header.bin", {'B', 'M', 0, 0, 0, 0, 0, 0, 0, 0, 26, 0, 0, 0, 12, 0, 0, 0, 2, 0, 2, 0, 1, 0, 24, 0});
    write(dir, "png_huge_sides.bin", {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13, 'I', 'H', 'D', 'R', 0x7F, 0xFF,
                                      0xFF, 0xFF, 0x7F, 0xFF, 0xFF, 0xFF, 8, 6, 0, 0, 0, 0, 0, 0, 0});
    write(dir, "riff_not_webp.bin", text(std::string("RIFF\x10\0\0\0WAVEfmt ", 16)));
    return 0;
}
