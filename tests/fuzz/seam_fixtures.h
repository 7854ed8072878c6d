// seam_fixtures.h: the fuzz target's seed corpus (tests/fuzz/corpus/, files that load) and the bad-file
// fixtures (tests/fuzz/bad/, each named for its problem, expected result in bad/MANIFEST.txt). Made with
// the offline tool's writer (seamless::bake::encode_seam) and deterministic: the same bytes on every run
// and host (little-endian). make_seam_fixtures writes them; the replay test checks the committed copies.
#pragma once

#include "seamless/seamless.h"

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::fuzz {

struct Fixture {
    std::string path;            // relative to tests/fuzz: "corpus/plain.seam", "bad/bad_magic.seam"
    std::vector<uint8_t> bytes;
    seam_result expected;        // SEAM_OK for the corpus
    std::string why;             // one line for the manifest
};

// Every generated fixture, corpus first, in a fixed order.
std::vector<Fixture> make_seam_fixtures();

// Bad files that were not generated but found by the fuzzer (committed as found, under bad/).
struct FoundFixture {
    const char* file;  // under bad/
    seam_result expected;
    const char* why;
};
std::vector<FoundFixture> found_by_fuzzing();

// The text of bad/MANIFEST.txt: a comment header, then "file RESULT_NAME  # why" per bad file
// (generated and found).
std::string manifest_text(const std::vector<Fixture>& fixtures);

}  // namespace seamless::fuzz
