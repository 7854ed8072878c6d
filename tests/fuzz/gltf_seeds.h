// gltf_seeds.h: the seed corpus of gltf_input_fuzz (tests/fuzz/gltf_corpus/), made here so that the
// committed files can be checked against their generator: small glTF files that load (every storage the
// fuzzer can reach from one file, index types, strips and fans, node transforms, sparse, quantised,
// meshopt and Draco data) and files that fail each check of the loader.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace seamless::testing {

// (file name, bytes), in a fixed order; the same bytes on every call.
std::vector<std::pair<std::string, std::vector<uint8_t>>> gltf_seeds();

}  // namespace seamless::testing
