// make_compact_seeds DIR: writes the seeds of seam_compact_fuzz (compact_seeds.h) into DIR
// (tests/fuzz/compact_corpus; docs/fuzzing.md).
#include "compact_seeds.h"

#include <cstdio>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_compact_seeds DIR\n");
        return 2;
    }
    for (const auto& [name, bytes] : seamless::fuzz::compact_seeds()) {
        std::ofstream out(std::string(argv[1]) + "/" + name, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!out) return 1;
    }
    return 0;
}
