// prism_mesh.cpp: see prism_mesh.h.
#include "prism_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seamless::testing {
namespace {

double cross2(const Point2& o, const Point2& a, const Point2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Ear clipping of a simple polygon given counter-clockwise in a y-up frame; returns index triples.
std::vector<int> ear_clip(const std::vector<Point2>& p) {
    std::vector<int> remaining(p.size()), triangles;
    for (size_t i = 0; i < p.size(); ++i) remaining[i] = static_cast<int>(i);
    while (remaining.size() > 3) {
        bool clipped = false;
        for (size_t k = 0; k < remaining.size() && !clipped; ++k) {
            const int a = remaining[(k + remaining.size() - 1) % remaining.size()], b = remaining[k],
                      c = remaining[(k + 1) % remaining.size()];
            if (cross2(p[a], p[b], p[c]) <= 0) continue;  // reflex
            bool inside = false;
            for (int q : remaining) {
                if (q == a || q == b || q == c) continue;
                if (cross2(p[a], p[b], p[q]) >= 0 && cross2(p[b], p[c], p[q]) >= 0 && cross2(p[c], p[a], p[q]) >= 0) {
                    inside = true;
                    break;
                }
            }
            if (inside) continue;
            triangles.insert(triangles.end(), {a, b, c});
            remaining.erase(remaining.begin() + static_cast<long>(k));
            clipped = true;
        }
        if (!clipped) throw std::runtime_error("ear clipping failed: the outline is not a simple polygon");
    }
    triangles.insert(triangles.end(), remaining.begin(), remaining.end());
    return triangles;
}

}  // namespace

PrismFaces prism_faces(const std::vector<Point2>& outline, int size) {
    PrismFaces faces;
    std::vector<Point2>& p = faces.outline_units;
    for (const Point2& q : outline) p.push_back({(q.x - size / 2.0) / 64.0, (size / 2.0 - q.y) / 64.0});
    double area = 0;
    for (size_t i = 0; i < p.size(); ++i) area += cross2({0, 0}, p[i], p[(i + 1) % p.size()]);
    if (area < 0) std::reverse(p.begin(), p.end());
    faces.cap = ear_clip(p);
    return faces;
}

PrismMesh prism_mesh(const std::vector<Point2>& outline, int size, double height) {
    const PrismFaces faces = prism_faces(outline, size);
    const uint32_t k = static_cast<uint32_t>(faces.outline_units.size());
    PrismMesh mesh;
    for (double z : {0.0, height})
        for (const Point2& q : faces.outline_units) mesh.positions.insert(mesh.positions.end(), {q.x, q.y, z});
    const std::vector<int>& cap = faces.cap;
    for (size_t t = 0; t < cap.size(); t += 3)  // top cap, counter-clockwise seen from +z
        mesh.indices.insert(mesh.indices.end(), {cap[t] + k, cap[t + 1] + k, cap[t + 2] + k});
    for (size_t t = 0; t < cap.size(); t += 3)  // bottom cap, reversed
        mesh.indices.insert(mesh.indices.end(), {static_cast<uint32_t>(cap[t]), static_cast<uint32_t>(cap[t + 2]),
                                                 static_cast<uint32_t>(cap[t + 1])});
    for (uint32_t i = 0; i < k; ++i) {  // side quads (i, j, j + k, i + k), outward
        const uint32_t j = (i + 1) % k;
        // Both diagonals of a side rectangle are equally long, so the OBJ loader's rule (split along the
        // shorter one, on a tie (a, b, d) and (b, c, d)) gives these two.
        mesh.indices.insert(mesh.indices.end(), {i, j, i + k, j, j + k, i + k});
    }
    return mesh;
}

std::vector<Point2> cross_outline(int size) {
    const double s = size;
    const double a = s * 0.125, b = s * 0.375, c = s * 0.625, d = s * 0.875;
    return {{b, a}, {c, a}, {c, b}, {d, b}, {d, c}, {c, c}, {c, d}, {b, d}, {b, c}, {a, c}, {a, b}, {b, b}};
}

PrismMesh cross_prism_mesh() { return prism_mesh(cross_outline(256), 256, 0.5); }

std::vector<Point2> star_outline(int size, int points, double inner_ratio, double phase) {
    std::vector<Point2> outline;
    const double r = size * 0.4;
    for (int i = 0; i < 2 * points; ++i) {
        const double angle = phase + M_PI * i / points;
        const double radius = (i % 2 == 0) ? r : r * inner_ratio;
        outline.push_back({size / 2.0 + radius * std::cos(angle), size / 2.0 - radius * std::sin(angle)});
    }
    return outline;
}

}  // namespace seamless::testing
