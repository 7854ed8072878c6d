// Replays a fuzz target's kept corpus, tests/fuzz/kept/TARGET/ (the inputs scripts/fuzz merged in because
// they reached coverage the seeds do not; docs/fuzzing.md), through the target compiled into this test, in
// every normal build: each must return 0 without aborting (a broken contract aborts). One source for every
// target: KEPT_CORPUS_DIR names the folder, KEPT_CORPUS_SUITE the test suite.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

TEST(KEPT_CORPUS_SUITE, EveryKeptInputReplaysCleanly) {
    const std::filesystem::path dir = KEPT_CORPUS_DIR;
    if (!std::filesystem::is_directory(dir)) return;  // nothing kept yet
    size_t inputs = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
        static const uint8_t kNothing = 0;
        EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.empty() ? &kNothing : bytes.data(), bytes.size()), 0) << entry.path();
        ++inputs;
    }
    RecordProperty("inputs", static_cast<int>(inputs));
}
