// seam_compact_replay_test.cpp: replays compact_corpus/ (the seeds of seam_compact_fuzz) through the fuzz
// target compiled in: every seed is a valid compact file there (SEAM_OK) and passes the target's checks,
// cross builds included (the aarch64 decoder on streams the host's encoder wrote). Where the compact
// encoder is built (SEAM_COMPACT_SEEDS), the committed seeds are byte-for-byte what make_compact_seeds
// writes.
#include "compact_fuzz_input.h"
#ifdef SEAM_COMPACT_SEEDS
#include "compact_seeds.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = fs::path(SEAM_FUZZ_DIR) / "compact_corpus";

std::vector<uint8_t> read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

TEST(SeamCompactReplay, EverySeedIsAValidCompactFileAndPassesTheTarget) {
    size_t count = 0;
    for (const auto& entry : fs::directory_iterator(kCorpus)) {
        const std::vector<uint8_t> bytes = read_bytes(entry.path());
        seamless::fuzz::CompactInput in;
        ASSERT_TRUE(seamless::fuzz::read_compact_input(bytes.data(), bytes.size(), &in)) << entry.path();
        const std::vector<uint8_t> file = seamless::fuzz::build_compact_file(in);
        seam_asset* asset = nullptr;
        seam_diagnostic d;
        EXPECT_EQ(seam_asset_load_memory(file.data(), file.size(), nullptr, &asset, &d), SEAM_OK) << entry.path() << ": " << d.message;
        seam_asset_free(asset);
        EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()), 0);
        ++count;
    }
    EXPECT_GE(count, 10u);
}

TEST(SeamCompactReplay, EveryTruncationOfASeedIsAResult) {
    const std::vector<uint8_t> seed = read_bytes(kCorpus / "grid8.bin");
    ASSERT_FALSE(seed.empty());
    for (size_t size = 0; size <= seed.size(); ++size) EXPECT_EQ(LLVMFuzzerTestOneInput(seed.data(), size), 0);
}

#ifdef SEAM_COMPACT_SEEDS
TEST(SeamCompactReplay, TheCommittedSeedsAreWhatTheGeneratorWrites) {
    for (const auto& [name, bytes] : seamless::fuzz::compact_seeds())
        EXPECT_EQ(read_bytes(kCorpus / name), bytes) << name << ": run make_compact_seeds tests/fuzz/compact_corpus";
}
#endif

}  // namespace
