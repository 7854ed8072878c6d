// prism_case.cpp: see prism_case.h.
#include "prism_case.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace seamless::testing {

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

    // The mesh, as prism_mesh() makes it.
    const PrismFaces faces = prism_faces(outline, size);
    const std::vector<Point2>& p = faces.outline_units;
    const std::vector<int>& cap = faces.cap;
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
    result.mesh = prism_mesh(outline, size, height);
    return result;
}

}  // namespace seamless::testing
