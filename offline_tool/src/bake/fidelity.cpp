// fidelity.cpp: the fidelity figures of a result (fidelity.h).
#include "bake/fidelity.h"

#include <algorithm>
#include <cmath>

namespace seamless::bake {

FidelityMetrics measure_fidelity(const vap::Instance& instance, const vap::CoverageModel& model, const Foreground& foreground,
                                 const std::vector<uint32_t>& triangles, const vap::Assignment& assignment) {
    FidelityMetrics metrics;
    const vap::Coverage coverage(model, assignment);
    metrics.iou = coverage.iou();

    // Where the flat state covers a pixel it shows the image's own texel there (its UVs are its corners'
    // positions), so the error comes from the foreground pixels it leaves uncovered.
    double squared_error = 0;
    int64_t samples = 0;
    const std::vector<uint32_t>& counts = coverage.counts();
    for (int y = 0; y < model.height(); ++y)
        for (int x = 0; x < model.width(); ++x) {
            const size_t p = static_cast<size_t>(y) * model.width() + x;
            if (!model.foreground(p)) continue;
            samples += 3;
            if (counts[p] > 0) continue;
            const uint8_t* c = &foreground.colour[3 * p];
            for (int k = 0; k < 3; ++k) {
                const double e = double(c[k]) - double(foreground.background[k]);
                squared_error += e * e;
            }
        }
    const double mse = samples > 0 ? squared_error / samples : 0.0;
    metrics.psnr = mse > 0 ? std::min(kPsnrCap, 10.0 * std::log10(255.0 * 255.0 / mse)) : kPsnrCap;

    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const vap::Vec3 a = instance.vertex_view(triangles[t]), b = instance.vertex_view(triangles[t + 1]),
                        c = instance.vertex_view(triangles[t + 2]);
        const vap::Vec3 fa = instance.flat_corner_view(assignment[triangles[t]]),
                        fb = instance.flat_corner_view(assignment[triangles[t + 1]]),
                        fc = instance.flat_corner_view(assignment[triangles[t + 2]]);
        const double projected = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        const double flat = (fb.x - fa.x) * (fc.y - fa.y) - (fc.x - fa.x) * (fb.y - fa.y);
        if (projected * flat < 0) ++metrics.flipped_triangles;
    }

    std::vector<int> load(instance.corner_count(), 0);
    for (int32_t c : assignment) metrics.largest_corner_load = std::max(metrics.largest_corner_load, ++load[c]);
    return metrics;
}

}  // namespace seamless::bake
