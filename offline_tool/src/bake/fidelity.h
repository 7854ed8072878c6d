// fidelity.h: what the user sees at t = 0, measured (docs/vap.md, "The fidelity term"): for a result, the
// IoU of the flat state's coverage with the image's foreground F (corners/foreground.h), the PSNR of the
// textured flat state over F, flipped triangles and the largest corner load.
#pragma once

#include "corners/foreground.h"
#include "vap/instance.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace seamless::bake {

struct FidelityMetrics {
    double iou = 1;                // |F ∩ C| / |F ∪ C| on the working grid
    double psnr = 0;               // dB over F's pixels, the flat state textured, uncovered pixels the background
    int flipped_triangles = 0;     // flat triangles turned over against the mesh's projection
    int largest_corner_load = 0;   // the most vertices on one corner
};
// PSNR of identical images: reported as this cap rather than infinity.
constexpr double kPsnrCap = 100.0;

FidelityMetrics measure_fidelity(const vap::Instance& instance, const vap::CoverageModel& model, const Foreground& foreground,
                                 const std::vector<uint32_t>& triangles, const vap::Assignment& assignment);

}  // namespace seamless::bake
