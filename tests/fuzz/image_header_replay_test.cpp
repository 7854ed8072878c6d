// Replays tests/fuzz/image_corpus through the image path's fuzz target (image_header_fuzz.cpp) in every
// normal build: each seed must end as a loaded image or an InputError, never another exception or abort.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

TEST(ImageHeaderFuzz, EverySeedReplaysCleanly) {
    size_t seeds = 0;
    for (const auto& entry : std::filesystem::directory_iterator(IMAGE_FUZZ_CORPUS_DIR)) {
        std::ifstream in(entry.path(), std::ios::binary);
        const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
        EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()), 0) << entry.path();
        ++seeds;
    }
    EXPECT_GE(seeds, 10u);
}
