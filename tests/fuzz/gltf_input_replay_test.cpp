// Replays tests/fuzz/gltf_corpus through the glTF input fuzz target (gltf_input_fuzz.cpp) in every normal
// build, and checks that the committed seeds are what their generator (gltf_seeds.cpp) writes.
#include "gltf_seeds.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

std::vector<uint8_t> read(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(GltfInputFuzz, EverySeedReplaysCleanly) {
    size_t seeds = 0;
    for (const auto& entry : std::filesystem::directory_iterator(GLTF_FUZZ_CORPUS_DIR)) {
        const std::vector<uint8_t> bytes = read(entry.path());
        EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()), 0) << entry.path();
        EXPECT_LE(bytes.size(), 65536u) << entry.path() << ": seeds stay below the fuzzer's -max_len (scripts/fuzz)";
        ++seeds;
    }
    EXPECT_GE(seeds, 12u);
}

TEST(GltfInputFuzz, TheCommittedSeedsAreWhatTheGeneratorWrites) {
    std::set<std::string> generated;
    for (const auto& [name, bytes] : seamless::testing::gltf_seeds()) {
        generated.insert(name);
        EXPECT_EQ(read(std::filesystem::path(GLTF_FUZZ_CORPUS_DIR) / name), bytes)
            << name << " differs: regenerate with build/tests/fuzz/gltf_fuzz_make_corpus tests/fuzz/gltf_corpus";
    }
    for (const auto& entry : std::filesystem::directory_iterator(GLTF_FUZZ_CORPUS_DIR))
        EXPECT_EQ(generated.count(entry.path().filename().string()), 1u) << entry.path() << " has no generator";
}

}  // namespace
