// view_score.cpp: seamless-view-score, the end-frame score of issue 23 and a reference search for the view
// of a mesh that best matches an image. Used by scripts/measure-views (docs/BENCHMARKS.md); independent of
// the baker's own view search on purpose, so that it can judge it.
//
//   seamless-view-score --frame FRAME.png --image ICON.png [--overlay OUT.png]
//   seamless-view-score --mesh MESH --image ICON.png [--directions 2000] [--rolls 36] [--resolution 256]
//                       [--coarse 96] [--refine 8] [--overlay OUT.png]
//
// The score: the silhouette S (a rendered t = 1 frame's pixels that differ from its border's colour, or a
// mesh's orthographic silhouette) against the image's foreground F (alpha > 127 where the image has a
// varying alpha, else the pixels that differ from its border's colour by more than the baker's background
// tolerance): S is moved so that its centroid lies on F's and scaled about it, one factor for both axes,
// to F's area; the score is the IoU of the two on F's pixel grid. 1 is a perfect match.
//
// Views: a rotation R maps mesh coordinates to view coordinates; its rows are screen-right, screen-up and
// towards the viewer. glTF and OBJ are Y-up with +Z towards the front viewer, so the front view is the
// identity. A direction d (unit, mesh coordinates, towards the viewer) with roll 0 has the mesh's +Y,
// projected onto the screen, as screen-up (-Z for d = +Y, +Z for d = -Y: the drafting top and bottom
// views); roll turns the picture counter-clockwise on the screen. Directions are also given as azimuth
// (about +Y, from +Z towards +X) and elevation (towards +Y), in degrees: d = (sin az cos el, sin el,
// cos az cos el).
#include "bake/fidelity.h"
#include "corners/image_corners.h"
#include "io/input_error.h"
#include "io/mesh_input.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>
#include <vector>

namespace {

using seamless::bake::Mesh;

constexpr double kPi = 3.14159265358979323846;

// A rendered frame has no anti-aliasing (seamless-play draws into a plain renderbuffer), so its background
// is the clear colour exactly; this only absorbs rounding in the readback.
constexpr int kFrameBackgroundTolerance = 4;

struct Vec3 {
    double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 normalised(Vec3 a) { return (1.0 / std::sqrt(dot(a, a))) * a; }

// Rows: screen-right, screen-up, towards the viewer.
using Rotation = std::array<Vec3, 3>;

// The view along `towards` (unit) with roll 0 (the file's header: mesh +Y up on the screen).
Rotation upright_view(Vec3 towards) {
    const Vec3 reference = std::fabs(towards.y) > 0.999 ? Vec3{0, 0, towards.y > 0 ? -1.0 : 1.0} : Vec3{0, 1, 0};
    const Vec3 up = normalised(reference - dot(reference, towards) * towards);
    return {cross(up, towards), up, towards};
}

double azimuth_degrees(Vec3 d) { return std::atan2(d.x, d.z) * 180 / kPi; }
double elevation_degrees(Vec3 d) { return std::asin(std::clamp(d.y, -1.0, 1.0)) * 180 / kPi; }

// A binary shape on a pixel grid (255 inside), with its area and centroid in pixel-centre coordinates.
struct Shape {
    cv::Mat mask;  // 8-bit
    double area = 0;
    cv::Point2d centroid;
};
Shape make_shape(cv::Mat mask) {
    Shape shape;
    const cv::Moments m = cv::moments(mask, true);
    shape.mask = std::move(mask);
    shape.area = m.m00;
    if (m.m00 > 0) shape.centroid = {m.m10 / m.m00, m.m01 / m.m00};
    return shape;
}

// Pixels whose colour differs from the border's dominant colour by more than `tolerance` in some channel.
cv::Mat differs_from_border(const cv::Mat& pixels, int tolerance) {
    cv::Mat bgr;
    if (pixels.channels() == 4) cv::cvtColor(pixels, bgr, cv::COLOR_BGRA2BGR);
    else if (pixels.channels() == 1) cv::cvtColor(pixels, bgr, cv::COLOR_GRAY2BGR);
    else bgr = pixels;
    const cv::Vec3b background = seamless::bake::border_colour(bgr);
    cv::Mat difference;
    cv::absdiff(bgr, cv::Scalar(background[0], background[1], background[2]), difference);
    std::vector<cv::Mat> channels;
    cv::split(difference, channels);
    cv::Mat largest = cv::max(cv::max(channels[0], channels[1]), channels[2]);
    return largest > tolerance;
}

cv::Mat read_image(const std::string& path) {
    cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (image.empty()) throw seamless::bake::InputError(path, "cannot read the image");
    if (image.depth() != CV_8U) image.convertTo(image, CV_8U, image.depth() == CV_16U ? 1.0 / 257 : 1.0);
    return image;
}

// An image's shape: alpha > 127 where the image has an alpha channel of more than one value (one value
// everywhere is an opaque RGBA export, as for the baker), else the pixels that differ from the border's
// colour by more than `tolerance`.
cv::Mat image_shape(const cv::Mat& image, int tolerance) {
    if (image.channels() == 4) {
        cv::Mat alpha;
        cv::extractChannel(image, alpha, 3);
        double low, high;
        cv::minMaxLoc(alpha, &low, &high);
        if (low != high) return alpha > 127;
    }
    return differs_from_border(image, tolerance);
}
cv::Mat icon_foreground(const cv::Mat& image) { return image_shape(image, seamless::bake::kBackgroundTolerance); }
cv::Mat frame_silhouette(const cv::Mat& frame) { return image_shape(frame, kFrameBackgroundTolerance); }

// F resampled so that its longest side is at most `longest` pixels (area average, then >= 1/2).
Shape foreground_grid(const cv::Mat& foreground, int longest) {
    const double scale = std::min(1.0, static_cast<double>(longest) / std::max(foreground.cols, foreground.rows));
    if (scale >= 1) return make_shape(foreground.clone());
    cv::Mat resized;
    cv::resize(foreground, resized, cv::Size(std::max(1, static_cast<int>(std::lround(foreground.cols * scale))),
                                             std::max(1, static_cast<int>(std::lround(foreground.rows * scale)))),
               0, 0, cv::INTER_AREA);
    return make_shape(resized >= 128);
}

// The IoU of `silhouette`, turned counter-clockwise on the screen by `roll` radians, centred on and scaled
// to the area of `foreground`, with `foreground`, on foreground's grid. With `overlay`, also draws both
// (foreground blue, silhouette red, both purple) on that grid.
double aligned_iou(const Shape& silhouette, const Shape& foreground, double roll, cv::Mat* overlay = nullptr) {
    if (silhouette.area <= 0 || foreground.area <= 0) return 0;
    const double scale = std::sqrt(foreground.area / silhouette.area);
    const double c = std::cos(roll), s = std::sin(roll);
    // Grid pixel q of the foreground shows silhouette pixel p = cS + M(roll)^T (q - cF) / scale, where M
    // turns image coordinates (rows down) counter-clockwise on the screen.
    const double ax = c / scale, ay = -s / scale, bx = s / scale, by = c / scale;
    const cv::Point2d cs = silhouette.centroid, cf = foreground.centroid;
    // The union of both shapes' boxes on the foreground's grid: the silhouette's box corners mapped forwards.
    double x0 = 0, y0 = 0, x1 = foreground.mask.cols - 1, y1 = foreground.mask.rows - 1;
    const double sw = silhouette.mask.cols, sh = silhouette.mask.rows;
    for (const cv::Point2d corner : {cv::Point2d(-1, -1), cv::Point2d(sw, -1), cv::Point2d(-1, sh), cv::Point2d(sw, sh)}) {
        const cv::Point2d d = corner - cs;
        const double qx = cf.x + scale * (c * d.x + s * d.y), qy = cf.y + scale * (-s * d.x + c * d.y);
        x0 = std::min(x0, qx), x1 = std::max(x1, qx), y0 = std::min(y0, qy), y1 = std::max(y1, qy);
    }
    const int qx0 = static_cast<int>(std::floor(x0)), qx1 = static_cast<int>(std::ceil(x1));
    const int qy0 = static_cast<int>(std::floor(y0)), qy1 = static_cast<int>(std::ceil(y1));
    if (overlay) *overlay = cv::Mat(qy1 - qy0 + 1, qx1 - qx0 + 1, CV_8UC3, cv::Scalar(255, 255, 255));
    const int fw = foreground.mask.cols, fh = foreground.mask.rows, sw_i = silhouette.mask.cols, sh_i = silhouette.mask.rows;
    const uint8_t* sdata = silhouette.mask.data;
    const size_t sstep = silhouette.mask.step;
    long long both = 0, covered = 0;
    for (int qy = qy0; qy <= qy1; ++qy) {
        const uint8_t* frow = qy >= 0 && qy < fh ? foreground.mask.ptr<uint8_t>(qy) : nullptr;
        double px = cs.x + ax * (qx0 - cf.x) + ay * (qy - cf.y);
        double py = cs.y + bx * (qx0 - cf.x) + by * (qy - cf.y);
        for (int qx = qx0; qx <= qx1; ++qx, px += ax, py += bx) {
            // Nearest pixel, rounding halves up; anything left of or above -1/2 lands on a negative index.
            const int sx = static_cast<int>(px + 1.5) - 1, sy = static_cast<int>(py + 1.5) - 1;
            const bool in_s = sx >= 0 && sy >= 0 && sx < sw_i && sy < sh_i && sdata[sy * sstep + sx];
            const bool in_f = frow && qx >= 0 && qx < fw && frow[qx];
            covered += in_s;
            both += in_s && in_f;
            if (overlay && (in_s || in_f))
                overlay->at<cv::Vec3b>(qy - qy0, qx - qx0) = in_s && in_f ? cv::Vec3b(160, 40, 160)
                                                            : in_s ? cv::Vec3b(40, 40, 220) : cv::Vec3b(220, 120, 40);
        }
    }
    const double uni = static_cast<double>(covered) + foreground.area - static_cast<double>(both);
    return uni > 0 ? static_cast<double>(both) / uni : 0;
}

// The mesh's orthographic silhouette along `view` (every triangle, no culling), on a grid whose longest
// side is `longest` pixels; a pixel is inside when its centre is inside a triangle.
class SilhouetteRasteriser {
public:
    explicit SilhouetteRasteriser(const Mesh& mesh) : mesh_(mesh), projected_(2 * mesh.vertex_count()) {}

    Shape draw(const Rotation& view, int longest) {
        const std::vector<double>& p = mesh_.positions;
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (size_t i = 0; i < mesh_.vertex_count(); ++i) {
            const Vec3 v{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
            const double x = dot(view[0], v), y = dot(view[1], v);
            projected_[2 * i] = x, projected_[2 * i + 1] = y;
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
        const double extent = std::max({x1 - x0, y1 - y0, 1e-300});
        const double scale = (longest - 2) / extent;  // one pixel of room on each side
        const int width = std::max(3, static_cast<int>(std::ceil((x1 - x0) * scale)) + 2);
        const int height = std::max(3, static_cast<int>(std::ceil((y1 - y0) * scale)) + 2);
        for (size_t i = 0; i < mesh_.vertex_count(); ++i) {  // to pixel coordinates, rows down
            projected_[2 * i] = 1 + (projected_[2 * i] - x0) * scale;
            projected_[2 * i + 1] = 1 + (y1 - projected_[2 * i + 1]) * scale;
        }
        cv::Mat mask(height, width, CV_8U, cv::Scalar(0));
        for (size_t t = 0; t + 2 < mesh_.indices.size(); t += 3)
            fill_triangle(mask, &projected_[2 * mesh_.indices[t]], &projected_[2 * mesh_.indices[t + 1]],
                          &projected_[2 * mesh_.indices[t + 2]]);
        return make_shape(std::move(mask));
    }

private:
    static void fill_triangle(cv::Mat& mask, const double* a, const double* b, const double* c) {
        const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if (area == 0) return;
        const double sign = area > 0 ? 1 : -1;
        const int xs = std::max(0, static_cast<int>(std::ceil(std::min({a[0], b[0], c[0]}) - 0.5)));
        const int xe = std::min(mask.cols - 1, static_cast<int>(std::floor(std::max({a[0], b[0], c[0]}) - 0.5)));
        const int ys = std::max(0, static_cast<int>(std::ceil(std::min({a[1], b[1], c[1]}) - 0.5)));
        const int ye = std::min(mask.rows - 1, static_cast<int>(std::floor(std::max({a[1], b[1], c[1]}) - 0.5)));
        const auto edge = [sign](const double* u, const double* v, double x, double y) {
            return sign * ((v[0] - u[0]) * (y - u[1]) - (v[1] - u[1]) * (x - u[0]));
        };
        for (int y = ys; y <= ye; ++y) {
            uint8_t* row = mask.ptr<uint8_t>(y);
            const double cy = y + 0.5;
            for (int x = xs; x <= xe; ++x) {
                const double cx = x + 0.5;
                if (edge(a, b, cx, cy) >= 0 && edge(b, c, cx, cy) >= 0 && edge(c, a, cx, cy) >= 0) row[x] = 255;
            }
        }
    }

    const Mesh& mesh_;
    std::vector<double> projected_;
};

struct AxisView {
    std::string name;
    Rotation rotation;
};
const char* axis_name(Vec3 a) {
    static const char* names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    return names[a.x != 0 ? (a.x > 0 ? 0 : 1) : a.y != 0 ? (a.y > 0 ? 2 : 3) : (a.z > 0 ? 4 : 5)];
}
// The 24 axis-aligned views: every signed axis towards the viewer, every perpendicular signed axis up.
// The six upright ones of the drafting convention have their usual names.
std::vector<AxisView> axis_views() {
    const Vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const std::pair<std::string, std::string> named[] = {{"+z +y", "front"}, {"-z +y", "back"}, {"+x +y", "right"},
                                                         {"-x +y", "left"}, {"+y -z", "top"}, {"-y +z", "bottom"}};
    std::vector<AxisView> views;
    for (const Vec3& towards : axes)
        for (const Vec3& up : axes) {
            if (dot(towards, up) != 0) continue;
            std::string name = std::string("towards ") + axis_name(towards) + ", up " + axis_name(up);
            for (const auto& [axes_text, common] : named)
                if (axes_text == std::string(axis_name(towards)) + " " + axis_name(up)) name = common + " (" + name + ")";
            views.push_back({name, {cross(up, towards), up, towards}});
        }
    return views;
}

// N directions spread evenly over the sphere (a Fibonacci lattice).
std::vector<Vec3> sphere_directions(int count) {
    std::vector<Vec3> directions(count);
    const double golden_angle = kPi * (3 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double y = 1 - (2 * i + 1.0) / count, r = std::sqrt(std::max(0.0, 1 - y * y));
        directions[i] = {r * std::cos(golden_angle * i), y, r * std::sin(golden_angle * i)};
    }
    return directions;
}

nlohmann::json matrix_json(const Rotation& r) {
    nlohmann::json rows = nlohmann::json::array();
    for (const Vec3& row : r) rows.push_back({row.x, row.y, row.z});
    return rows;
}
// The roll-`roll` view along `towards` as the matrix Rz(roll) * upright_view(towards).
Rotation rolled(const Rotation& upright, double roll) {
    const double c = std::cos(roll), s = std::sin(roll);
    return {c * upright[0] - s * upright[1], s * upright[0] + c * upright[1], upright[2]};
}
double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
double rounded(double v, double unit) { return std::round(v / unit) * unit; }

struct Candidate {
    double score = -1;
    Vec3 towards;
    double roll = 0;
};

// Local refinement of a candidate on the fine grid: pattern search over the direction (turned about the
// screen's right and up axes) and the roll, the steps halved `levels` times from the sampling's spacing.
Candidate refine(Candidate best, SilhouetteRasteriser& raster, const Shape& foreground, int longest, double direction_step,
                 double roll_step, int levels) {
    const auto score = [&](Vec3 towards, double roll) {
        return aligned_iou(raster.draw(upright_view(towards), longest), foreground, roll);
    };
    best.score = score(best.towards, best.roll);
    for (int level = 0; level < levels; ++level, direction_step /= 2, roll_step /= 2) {
        for (bool improved = true; improved;) {
            improved = false;
            const Rotation view = rolled(upright_view(best.towards), best.roll);
            std::vector<Candidate> moves;
            for (const double sign : {-1.0, 1.0}) {
                for (const Vec3& axis : {view[0], view[1]}) {
                    const Vec3 t = normalised(best.towards - (sign * std::tan(direction_step)) * cross(axis, best.towards));
                    moves.push_back({-1, t, best.roll});
                }
                moves.push_back({-1, best.towards, best.roll + sign * roll_step});
            }
            for (Candidate& move : moves) {
                move.score = score(move.towards, move.roll);
                if (move.score > best.score + 1e-9) best = move, improved = true;
            }
        }
    }
    return best;
}

nlohmann::json view_json(const Rotation& r, Vec3 towards, double roll, double score) {
    return {{"score", rounded(score, 1e-4)},
            {"direction", {rounded(towards.x, 1e-4), rounded(towards.y, 1e-4), rounded(towards.z, 1e-4)}},
            {"azimuth_deg", rounded(azimuth_degrees(towards), 0.1)},
            {"elevation_deg", rounded(elevation_degrees(towards), 0.1)},
            {"roll_deg", rounded(std::remainder(roll * 180 / kPi, 360.0), 0.1)},
            {"matrix", matrix_json(r)}};
}

int score_frame(const std::string& frame_path, const std::string& image_path, const std::string& overlay_path) {
    const Shape silhouette = make_shape(frame_silhouette(read_image(frame_path)));
    const Shape foreground = make_shape(icon_foreground(read_image(image_path)));
    cv::Mat overlay;
    const double score = aligned_iou(silhouette, foreground, 0, overlay_path.empty() ? nullptr : &overlay);
    if (!overlay_path.empty()) cv::imwrite(overlay_path, overlay);
    nlohmann::json out = {{"score", rounded(score, 1e-4)},
                          {"silhouette_pixels", silhouette.area},
                          {"foreground_pixels", foreground.area}};
    std::cout << out.dump() << "\n";
    return 0;
}

int search_views(const std::string& mesh_path, const std::string& image_path, int direction_count, int roll_count,
                 int resolution, int coarse, int refine_count, int threads, const std::string& overlay_path) {
    const auto started = std::chrono::steady_clock::now();
    const Mesh mesh = seamless::bake::load_mesh(mesh_path);
    const cv::Mat icon = icon_foreground(read_image(image_path));
    const Shape fine = foreground_grid(icon, resolution), rough = foreground_grid(icon, coarse);
    // The silhouette's grid is twice as fine as the foreground's, so that sampling it loses nothing.
    const int fine_side = 2 * std::max(fine.mask.cols, fine.mask.rows), rough_side = 2 * std::max(rough.mask.cols, rough.mask.rows);
    const double load_seconds = seconds_since(started);

    auto phase = std::chrono::steady_clock::now();
    SilhouetteRasteriser raster(mesh);
    const std::vector<AxisView> axes = axis_views();
    size_t best_axis = 0;
    std::vector<double> axis_scores;
    for (size_t i = 0; i < axes.size(); ++i) {
        axis_scores.push_back(aligned_iou(raster.draw(axes[i].rotation, fine_side), fine, 0));
        if (axis_scores[i] > axis_scores[best_axis]) best_axis = i;
    }
    const double axis_seconds = seconds_since(phase);

    // The exhaustive pass on the coarse grids: each direction drawn once, its rolls by turning the pixels.
    phase = std::chrono::steady_clock::now();
    const std::vector<Vec3> directions = sphere_directions(direction_count);
    std::vector<Candidate> per_direction(directions.size());
    std::atomic<size_t> next{0};
    std::vector<std::thread> workers;
    for (int w = 0; w < threads; ++w)
        workers.emplace_back([&]() {
            SilhouetteRasteriser own(mesh);
            for (size_t i; (i = next++) < directions.size();) {
                const Shape s = own.draw(upright_view(directions[i]), rough_side);
                Candidate& best = per_direction[i];
                best.towards = directions[i];
                for (int k = 0; k < roll_count; ++k) {
                    const double roll = 2 * kPi * k / roll_count, score = aligned_iou(s, rough, roll);
                    if (score > best.score) best.score = score, best.roll = roll;
                }
            }
        });
    for (std::thread& t : workers) t.join();
    const double coarse_seconds = seconds_since(phase);

    // Refinement of the best few directions (and of the best axis-aligned view) on the fine grids.
    phase = std::chrono::steady_clock::now();
    std::vector<Candidate> seeds = per_direction;
    std::sort(seeds.begin(), seeds.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    const double grid_best = seeds.empty() ? 0 : seeds.front().score;
    seeds.resize(std::min<size_t>(seeds.size(), refine_count));
    {
        // The best axis view as a candidate: its direction with the roll that turns the upright view into it.
        const Rotation& r = axes[best_axis].rotation;
        const Rotation upright = upright_view(r[2]);
        seeds.push_back({-1, r[2], std::atan2(-dot(r[0], upright[1]), dot(r[0], upright[0]))});
    }
    const double direction_step = std::sqrt(4 * kPi / std::max(1, direction_count)) / 2, roll_step = kPi / std::max(1, roll_count);
    Candidate best;
    for (const Candidate& seed : seeds) {
        const Candidate refined = refine(seed, raster, fine, fine_side, direction_step, roll_step, 3);
        if (refined.score > best.score) best = refined;
    }
    const double refine_seconds = seconds_since(phase);
    const Rotation best_view = rolled(upright_view(best.towards), best.roll);

    if (!overlay_path.empty()) {
        cv::Mat overlay;
        aligned_iou(raster.draw(upright_view(best.towards), fine_side), fine, best.roll, &overlay);
        cv::imwrite(overlay_path, overlay);
    }
    nlohmann::json axis_list = nlohmann::json::array();
    for (size_t i = 0; i < axes.size(); ++i) axis_list.push_back({{"name", axes[i].name}, {"score", rounded(axis_scores[i], 1e-4)}});
    nlohmann::json out = {
        {"mesh", {{"vertices", mesh.vertex_count()}, {"triangles", mesh.triangle_count()}}},
        {"grid", {{"foreground", {fine.mask.cols, fine.mask.rows}}, {"coarse_foreground", {rough.mask.cols, rough.mask.rows}}}},
        {"best_of_24", {{"score", rounded(axis_scores[best_axis], 1e-4)}, {"name", axes[best_axis].name},
                        {"matrix", matrix_json(axes[best_axis].rotation)}}},
        {"exhaustive", view_json(best_view, best.towards, best.roll, best.score)},
        // The best view drawn with its matrix rather than by turning pixels: the two conventions agree when
        // this is close to the exhaustive score.
        {"exhaustive_redrawn", rounded(aligned_iou(raster.draw(best_view, fine_side), fine, 0), 1e-4)},
        {"search", {{"directions", direction_count}, {"rolls", roll_count}, {"coarse_best", rounded(grid_best, 1e-4)},
                    {"refined", seeds.size()}}},
        {"axis_views", axis_list},
        {"seconds", {{"load", rounded(load_seconds, 1e-3)}, {"axis_views", rounded(axis_seconds, 1e-3)},
                     {"coarse", rounded(coarse_seconds, 1e-3)}, {"refine", rounded(refine_seconds, 1e-3)},
                     {"total", rounded(seconds_since(started), 1e-3)}}}};
    std::cout << out.dump() << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string frame, mesh, image, overlay;
    int directions = 2000, rolls = 36, resolution = 256, coarse = 96, refine_count = 8;
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    CLI::App app{"seamless-view-score: the end-frame score of a t = 1 frame, or the best views of a mesh, against an image"};
    app.option_defaults()->always_capture_default();
    app.add_option("--image", image, "the image (icon) whose foreground is the target")->required();
    auto* frame_option = app.add_option("--frame", frame, "a rendered t = 1 frame (PNG) to score");
    auto* mesh_option = app.add_option("--mesh", mesh, "a mesh (OBJ, glTF) whose views to search");
    frame_option->excludes(mesh_option);
    app.add_option("--directions", directions, "directions on the sphere")->check(CLI::Range(1, 1000000));
    app.add_option("--rolls", rolls, "rolls per direction")->check(CLI::Range(1, 3600));
    app.add_option("--resolution", resolution, "the foreground grid's longest side (at most the image's) for the 24 views and the refinement")
        ->check(CLI::Range(16, 4096));
    app.add_option("--coarse", coarse, "the foreground grid's longest side for the exhaustive pass")->check(CLI::Range(16, 4096));
    app.add_option("--refine", refine_count, "best directions refined on the fine grid")->check(CLI::Range(0, 1000));
    app.add_option("--threads", threads, "worker threads for the exhaustive pass")->check(CLI::Range(1, 256));
    app.add_option("--overlay", overlay, "write the best match (foreground blue, silhouette red, both purple) to this PNG");
    CLI11_PARSE(app, argc, argv);
    try {
        if (!frame.empty()) return score_frame(frame, image, overlay);
        if (!mesh.empty()) return search_views(mesh, image, directions, rolls, resolution, coarse, refine_count, threads, overlay);
        std::cerr << "seamless-view-score: give --frame or --mesh\n";
        return 2;
    } catch (const seamless::bake::InputError& e) {
        std::cerr << "seamless-view-score: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "seamless-view-score: " << e.what() << "\n";
        return 1;
    }
}
