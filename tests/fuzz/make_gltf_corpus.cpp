// make_gltf_corpus DIR: writes the glTF fuzz seeds (gltf_seeds.h) into DIR (tests/fuzz/gltf_corpus).
#include "gltf_seeds.h"

#include <cstdio>
#include <fstream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: gltf_fuzz_make_corpus DIR\n");
        return 2;
    }
    for (const auto& [name, bytes] : seamless::testing::gltf_seeds()) {
        std::ofstream out(std::string(argv[1]) + "/" + name, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!out) {
            std::fprintf(stderr, "gltf_fuzz_make_corpus: cannot write %s/%s\n", argv[1], name.c_str());
            return 1;
        }
    }
    return 0;
}
