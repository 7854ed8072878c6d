// seam_fuzz_replay_test.cpp: replays the committed fuzz inputs through the fuzz target and checks the
// fixtures (docs/fuzzing.md):
// - every file of corpus/ loads (SEAM_OK) and passes LLVMFuzzerTestOneInput (seam_reader_fuzz.cpp, compiled
//   into this test) without tripping a contract;
// - every file of bad/ is listed in bad/MANIFEST.txt and gives exactly its listed result with a message,
//   and passes the fuzz target too;
// - the committed files are byte-for-byte what seam_fuzz_make_fixtures writes.
#include "seam_result_names.h"
#include "seamless/seamless.h"
#include "seam_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = SEAM_FUZZ_DIR;
constexpr size_t kMaxFixtureBytes = 2048;

std::vector<uint8_t> read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> seam_files(const fs::path& dir) {
    std::vector<std::string> names;
    if (fs::is_directory(dir))
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_regular_file() && entry.path().extension() == ".seam") names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

struct ManifestEntry {
    std::string file;
    std::string result_name;
};
void PrintTo(const ManifestEntry& e, std::ostream* os) { *os << e.file << " " << e.result_name; }

// bad/MANIFEST.txt: "file RESULT_NAME  # comment" per line; blank lines and '#' lines skipped.
std::vector<ManifestEntry> read_manifest() {
    std::vector<ManifestEntry> entries;
    std::ifstream in(kFuzzDir / "bad" / "MANIFEST.txt");
    std::string line;
    while (std::getline(in, line)) {
        const size_t hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream fields(line);
        ManifestEntry e;
        if (fields >> e.file >> e.result_name) entries.push_back(e);
    }
    return entries;
}

std::string test_name(std::string s) {
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

seam_result load(const std::vector<uint8_t>& bytes, uint32_t flags, std::string* message) {
    seam_load_options options = {};
    options.flags = flags;
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    d.message[0] = '\0';
    // data must not be NULL, also for an empty file.
    static const uint8_t kNothing = 0;
    const seam_result r = seam_asset_load_memory(bytes.empty() ? &kNothing : bytes.data(), bytes.size(), &options, &asset, &d);
    EXPECT_EQ(r == SEAM_OK, asset != nullptr);
    seam_asset_free(asset);
    *message = d.message;
    return r;
}

TEST(SeamFuzzReplay, FixturesArePresent) {
    EXPECT_GE(seam_files(kFuzzDir / "corpus").size(), 4u);
    EXPECT_GE(read_manifest().size(), 10u);
}

TEST(SeamFuzzReplay, EveryBadFileIsInTheManifest) {
    std::vector<std::string> listed;
    for (const ManifestEntry& e : read_manifest()) listed.push_back(e.file);
    for (const std::string& file : seam_files(kFuzzDir / "bad"))
        EXPECT_NE(std::find(listed.begin(), listed.end(), file), listed.end()) << file << " is not in bad/MANIFEST.txt";
    std::vector<std::string> sorted = listed;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a file is listed twice";
}

class SeamFuzzCorpus : public testing::TestWithParam<std::string> {};

TEST_P(SeamFuzzCorpus, LoadsAndPassesTheFuzzTarget) {
    const fs::path path = kFuzzDir / "corpus" / GetParam();
    const std::vector<uint8_t> bytes = read_bytes(path);
    ASSERT_FALSE(bytes.empty()) << path;
    EXPECT_LT(bytes.size(), kMaxFixtureBytes);
    std::string message;
    EXPECT_EQ(load(bytes, 0, &message), SEAM_OK) << message;
    EXPECT_EQ(load(bytes, SEAM_LOAD_BORROW, &message), SEAM_OK) << message;
    seam_asset* asset = nullptr;
    EXPECT_EQ(seam_asset_load_file(path.c_str(), nullptr, &asset, nullptr), SEAM_OK);
    seam_asset_free(asset);
    EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()), 0);  // aborts on a broken contract
}

INSTANTIATE_TEST_SUITE_P(Corpus, SeamFuzzCorpus, testing::ValuesIn(seam_files(kFuzzDir / "corpus")),
                         [](const testing::TestParamInfo<std::string>& info) { return test_name(info.param); });

class SeamFuzzBad : public testing::TestWithParam<ManifestEntry> {};

TEST_P(SeamFuzzBad, GivesItsManifestResultWithAMessage) {
    const ManifestEntry& e = GetParam();
    const fs::path path = kFuzzDir / "bad" / e.file;
    ASSERT_TRUE(fs::is_regular_file(path)) << path << " is listed in the manifest but absent";
    seam_result expected;
    ASSERT_TRUE(seamless::fuzz::result_from_name(e.result_name.c_str(), &expected)) << e.result_name;
    ASSERT_NE(expected, SEAM_OK) << "a bad fixture must fail";
    const std::vector<uint8_t> bytes = read_bytes(path);
    EXPECT_LT(bytes.size(), kMaxFixtureBytes);
    for (uint32_t flags : {0u, static_cast<uint32_t>(SEAM_LOAD_BORROW)}) {
        std::string message;
        const seam_result r = load(bytes, flags, &message);
        EXPECT_EQ(r, expected) << e.file << ": got " << seamless::fuzz::result_name(r) << " (" << message << ")";
        EXPECT_FALSE(message.empty()) << e.file << ": no message";
    }
    static const uint8_t kNothing = 0;
    EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.empty() ? &kNothing : bytes.data(), bytes.size()), 0);
}

INSTANTIATE_TEST_SUITE_P(Bad, SeamFuzzBad, testing::ValuesIn(read_manifest()),
                         [](const testing::TestParamInfo<ManifestEntry>& info) { return test_name(info.param.file); });

// The committed files are what the generator writes: regenerate them (docs/fuzzing.md) after changing it.
TEST(SeamFuzzReplay, CommittedFixturesMatchTheGenerator) {
    const std::vector<seamless::fuzz::Fixture> fixtures = seamless::fuzz::make_seam_fixtures();
    for (const seamless::fuzz::Fixture& f : fixtures) {
        EXPECT_EQ(read_bytes(kFuzzDir / f.path), f.bytes) << f.path << " differs from the generator's";
        std::string message;
        EXPECT_EQ(load(f.bytes, 0, &message), f.expected) << f.path << ": " << message;
    }
    std::ifstream in(kFuzzDir / "bad" / "MANIFEST.txt", std::ios::binary);
    const std::string manifest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(manifest, seamless::fuzz::manifest_text(fixtures));
    // Every committed corpus file is a generated one (fuzzer finds go to bad/).
    for (const std::string& file : seam_files(kFuzzDir / "corpus")) {
        const bool generated = std::any_of(fixtures.begin(), fixtures.end(),
                                           [&](const seamless::fuzz::Fixture& f) { return f.path == "corpus/" + file; });
        EXPECT_TRUE(generated) << "corpus/" << file << " is not generated";
    }
}

TEST(SeamFuzzReplay, GeneratorIsDeterministic) {
    const std::vector<seamless::fuzz::Fixture> a = seamless::fuzz::make_seam_fixtures();
    const std::vector<seamless::fuzz::Fixture> b = seamless::fuzz::make_seam_fixtures();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].bytes, b[i].bytes) << a[i].path;
}

}  // namespace
