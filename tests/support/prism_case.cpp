// prism_case.cpp: see prism_case.h.
#include "prism_case.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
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

PrismCase write_prism_case(const std::vector<Point2>& outline, int size, double height, const std::string& directory,
                           const std::string& name, bool transparent) {
    PrismCase result;
    result.image_path = directory + "/" + name + ".png";
    result.mesh_path = directory + "/" + name + ".obj";

    // The image: a dark shape on a light background, anti-aliased edges.
    const int shift = 8;  // fixed-point sub-pixel vertex positions for fillPoly
    std::vector<cv::Point> points;
    for (const Point2& q : outline)
        points.emplace_back(static_cast<int>(std::lround(q.x * (1 << shift))), static_cast<int>(std::lround(q.y * (1 << shift))));
    if (transparent) {
        cv::Mat image(size, size, CV_8UC4, cv::Scalar(0, 0, 0, 0));
        cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(40, 90, 200, 255), cv::LINE_AA, shift);
        cv::imwrite(result.image_path, image);
    } else {
        cv::Mat image(size, size, CV_8UC3, cv::Scalar(245, 245, 245));
        cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(40, 90, 200), cv::LINE_AA, shift);
        cv::imwrite(result.image_path, image);
    }

    // The mesh: pixels -> units (y up), counter-clockwise in that frame.
    std::vector<Point2> p;
    for (const Point2& q : outline) p.push_back({(q.x - size / 2.0) / 64.0, (size / 2.0 - q.y) / 64.0});
    double area = 0;
    for (size_t i = 0; i < p.size(); ++i) area += cross2({0, 0}, p[i], p[(i + 1) % p.size()]);
    if (area < 0) std::reverse(p.begin(), p.end());
    const std::vector<int> cap = ear_clip(p);
    const int k = static_cast<int>(p.size());
    std::ofstream obj(result.mesh_path);
    obj << "# " << name << ": a prism of " << k << " outline corners at two heights\n";
    for (const Point2& q : p) obj << "v " << q.x << " " << q.y << " 0\n";
    for (const Point2& q : p) obj << "v " << q.x << " " << q.y << " " << height << "\n";
    for (size_t t = 0; t < cap.size(); t += 3)  // top cap, counter-clockwise seen from +z
        obj << "f " << cap[t] + k + 1 << " " << cap[t + 1] + k + 1 << " " << cap[t + 2] + k + 1 << "\n";
    for (size_t t = 0; t < cap.size(); t += 3)  // bottom cap, reversed
        obj << "f " << cap[t] + 1 << " " << cap[t + 2] + 1 << " " << cap[t + 1] + 1 << "\n";
    for (int i = 0; i < k; ++i) {  // side quads, outward
        const int j = (i + 1) % k;
        obj << "f " << i + 1 << " " << j + 1 << " " << j + k + 1 << " " << i + k + 1 << "\n";
    }
    result.vertex_count = 2 * k;
    return result;
}

std::vector<Point2> cross_outline(int size) {
    const double s = size;
    const double a = s * 0.125, b = s * 0.375, c = s * 0.625, d = s * 0.875;
    return {{b, a}, {c, a}, {c, b}, {d, b}, {d, c}, {c, c}, {c, d}, {b, d}, {b, c}, {a, c}, {a, b}, {b, b}};
}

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
