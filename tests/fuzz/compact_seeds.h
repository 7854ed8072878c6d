// compact_seeds.h: the seeds of seam_compact_fuzz (compact_fuzz_input.h), made from compact files of
// transitions the compact encoder writes (make_compact): grids of several sizes, with and without
// triangles, unused vertices, coarse and fine grids. make_compact_seeds writes them to compact_corpus/.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace seamless::fuzz {

std::vector<std::pair<std::string, std::vector<uint8_t>>> compact_seeds();

}  // namespace seamless::fuzz
