// silhouette.cpp: seamless-silhouette, a test-case maker: draws a mesh's silhouette, seen along a view
// axis (as seamless-bake sees it), as a flat-coloured icon, the kind of image a UI would morph into that
// mesh. Used to measure the baker on real meshes (docs/BENCHMARKS.md) and by the tests.
//   seamless-silhouette MESH.obj -o ICON.png [--up z|y|x] [--size 512] [--margin 0.08] [--transparent]
#include "io/input_error.h"
#include "io/obj_mesh.h"
#include "vap/instance.h"

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <iostream>

int main(int argc, char** argv) {
    using namespace seamless;
    std::string mesh_path, output, up = "z";
    int size = 512, supersample = 4;
    double margin = 0.08;
    bool transparent = false;
    CLI::App app{"seamless-silhouette: draws a mesh's silhouette as a flat icon (a test image for seamless-bake)"};
    app.option_defaults()->always_capture_default();
    app.add_option("mesh", mesh_path, "the mesh (Wavefront OBJ)")->required();
    app.add_option("-o,--output", output, "the PNG to write")->required();
    app.add_option("--up", up, "view axis, as seamless-bake's --up")->check(CLI::IsMember({"z", "y", "x"}));
    app.add_option("--size", size, "longest side in pixels")->check(CLI::Range(16, 8192));
    app.add_option("--margin", margin, "border around the shape, as a fraction of the size")->check(CLI::Range(0.0, 0.4));
    app.add_flag("--transparent", transparent, "transparent background (alpha) instead of white");
    CLI11_PARSE(app, argc, argv);
    try {
        const bake::Mesh mesh = bake::load_obj_mesh(mesh_path);
        const vap::UpAxis axis = up == "y" ? vap::UpAxis::Y : up == "x" ? vap::UpAxis::X : vap::UpAxis::Z;
        std::vector<vap::Vec3> view(mesh.vertex_count());
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (size_t i = 0; i < view.size(); ++i) {
            view[i] = vap::view_coordinates(axis, mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
            x0 = std::min(x0, view[i].x), x1 = std::max(x1, view[i].x);
            y0 = std::min(y0, view[i].y), y1 = std::max(y1, view[i].y);
        }
        const double extent = std::max({x1 - x0, y1 - y0, 1e-12});
        const int width = std::max(16, static_cast<int>(size * (x1 - x0) / extent + 2 * margin * size));
        const int height = std::max(16, static_cast<int>(size * (y1 - y0) / extent + 2 * margin * size));
        const double scale = (size - 0.0) / extent * supersample;
        const double ox = (width * supersample - (x1 - x0) * scale) / 2, oy = (height * supersample - (y1 - y0) * scale) / 2;
        cv::Mat mask(height * supersample, width * supersample, CV_8U, cv::Scalar(0));
        for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            cv::Point points[3];
            for (int k = 0; k < 3; ++k) {
                const vap::Vec3& v = view[mesh.indices[t + k]];
                points[k] = cv::Point(static_cast<int>(ox + (v.x - x0) * scale), static_cast<int>(oy + (y1 - v.y) * scale));
            }
            cv::fillConvexPoly(mask, points, 3, cv::Scalar(255));
        }
        cv::Mat coverage;
        cv::resize(mask, coverage, cv::Size(width, height), 0, 0, cv::INTER_AREA);
        const cv::Vec3b ink(200, 90, 40);  // BGR: a blue icon colour
        cv::Mat image(height, width, transparent ? CV_8UC4 : CV_8UC3);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const double a = coverage.at<uint8_t>(y, x) / 255.0;
                if (transparent) {
                    image.at<cv::Vec4b>(y, x) = cv::Vec4b(ink[0], ink[1], ink[2], static_cast<uint8_t>(a * 255 + 0.5));
                } else {
                    cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
                    for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(255 * (1 - a) + ink[c] * a + 0.5);
                }
            }
        if (!cv::imwrite(output, image)) {
            std::cerr << "seamless-silhouette: " << output << ": cannot write the image\n";
            return 3;
        }
    } catch (const bake::InputError& e) {
        std::cerr << "seamless-silhouette: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
