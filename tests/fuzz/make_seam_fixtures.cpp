// make_seam_fixtures.cpp: writes the fuzz seed corpus and the bad-file fixtures (seam_fixtures.h) under a
// directory, normally the source tree's tests/fuzz:
//   seam_fuzz_make_fixtures tests/fuzz
// writes corpus/*.seam, bad/*.seam and bad/MANIFEST.txt. Files found by the fuzzer (found_by_fuzzing())
// are not touched; they are committed as found.
#include "seam_fixtures.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s TESTS_FUZZ_DIR\n", argv[0]);
        return 2;
    }
    namespace fs = std::filesystem;
    const fs::path root = argv[1];
    const std::vector<seamless::fuzz::Fixture> fixtures = seamless::fuzz::make_seam_fixtures();
    fs::create_directories(root / "corpus");
    fs::create_directories(root / "bad");
    for (const seamless::fuzz::Fixture& f : fixtures) {
        std::ofstream out(root / f.path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(f.bytes.data()), static_cast<std::streamsize>(f.bytes.size()));
        if (!out) {
            std::fprintf(stderr, "cannot write %s\n", (root / f.path).c_str());
            return 1;
        }
    }
    std::ofstream manifest(root / "bad" / "MANIFEST.txt", std::ios::binary | std::ios::trunc);
    manifest << seamless::fuzz::manifest_text(fixtures);
    if (!manifest) {
        std::fprintf(stderr, "cannot write %s\n", (root / "bad" / "MANIFEST.txt").c_str());
        return 1;
    }
    std::printf("wrote %zu fixtures and bad/MANIFEST.txt under %s\n", fixtures.size(), root.c_str());
    return 0;
}
