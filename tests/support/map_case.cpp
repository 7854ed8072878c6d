// map_case.cpp: see map_case.h. The rasteriser is written here rather than taken from cv::fillPoly
// because fillPoly paints every pixel its outline touches (the drawn shape grows by up to half a pixel
// per side, differently per edge direction), so its vertices would not be the true corners.
#include "map_case.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>

namespace seamless::testing {
namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double signed_area(const std::vector<Point2>& ring) {
    double area = 0;
    for (size_t i = 0; i < ring.size(); ++i) area += cross({0, 0}, ring[i], ring[(i + 1) % ring.size()]);
    return area / 2;
}

// Even-odd rule over every ring of the shape; half-open crossings, so a point on an edge is decided once.
bool inside(const DrawnShape& shape, double x, double y) {
    bool in = false;
    for (const std::vector<Point2>& ring : shape.rings) {
        for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
            const Point2 &a = ring[i], &b = ring[j];
            if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) in = !in;
        }
    }
    return in;
}

double distance_to_outline(const DrawnShape& shape, double x, double y) {
    double best = INFINITY;
    for (const std::vector<Point2>& ring : shape.rings) {
        for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
            const double dx = ring[i].x - ring[j].x, dy = ring[i].y - ring[j].y;
            const double length2 = dx * dx + dy * dy;
            double t = length2 > 0 ? ((x - ring[j].x) * dx + (y - ring[j].y) * dy) / length2 : 0;
            t = std::clamp(t, 0.0, 1.0);
            best = std::min(best, std::hypot(x - ring[j].x - t * dx, y - ring[j].y - t * dy));
        }
    }
    return best;
}

double coverage(const DrawnShape& shape, int i, int j, bool antialias) {
    const bool centre = inside(shape, i, j);
    if (!antialias || distance_to_outline(shape, i, j) > 0.7072) return centre ? 1.0 : 0.0;
    const int n = 16;
    int hits = 0;
    for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) hits += inside(shape, i - 0.5 + (sx + 0.5) / n, j - 0.5 + (sy + 0.5) / n);
    return hits / double(n * n);
}

// Deterministic on every platform (std::uniform_real_distribution is not specified bit for bit).
class Random {
public:
    explicit Random(uint32_t seed) : engine_(seed) {}
    double uniform(double lo, double hi) { return lo + (hi - lo) * ((engine_() >> 11) * 0x1.0p-53); }
    uint64_t below(uint64_t n) { return engine_() % n; }

private:
    std::mt19937_64 engine_;
};

std::vector<Point2> transformed(const std::vector<Point2>& local, double angle, Point2 centre) {
    std::vector<Point2> out;
    const double c = std::cos(angle), s = std::sin(angle);
    for (const Point2& p : local) out.push_back({centre.x + c * p.x - s * p.y, centre.y + s * p.x + c * p.y});
    return out;
}

double snap_half(double v) { return std::round(v - 0.5) + 0.5; }

const char* kind_name(Footprint::Kind kind) {
    switch (kind) {
        case Footprint::Kind::Rectangle: return "rectangle";
        case Footprint::Kind::Rotated: return "rotated";
        case Footprint::Kind::LShape: return "l-shape";
    }
    return "?";
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream file(path, std::ios::binary);
    file << text;
    file.close();
    if (!file) throw std::runtime_error(path + ": cannot write the file");
}

void write_png(const std::string& path, const cv::Mat& image) {
    bool ok = false;
    try {
        ok = cv::imwrite(path, image);
    } catch (const cv::Exception&) {
        ok = false;
    }
    if (!ok) throw std::runtime_error(path + ": cannot write the image");
}

void json_points(std::ostream& out, const std::vector<Point2>& points) {
    out << "[";
    for (size_t i = 0; i < points.size(); ++i) out << (i ? ", " : "") << "[" << points[i].x << ", " << points[i].y << "]";
    out << "]";
}

}  // namespace

cv::Mat render_drawing(const Drawing& drawing, bool antialias) {
    const Colour bg = drawing.background;
    cv::Mat image(drawing.height, drawing.width, CV_8UC3, cv::Scalar(bg.b, bg.g, bg.r));
    for (const DrawnShape& shape : drawing.shapes) {
        double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
        for (const auto& ring : shape.rings)
            for (const Point2& p : ring) {
                x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
            }
        const int i0 = std::max(0, int(std::floor(x0)) - 1), i1 = std::min(drawing.width - 1, int(std::ceil(x1)) + 1);
        const int j0 = std::max(0, int(std::floor(y0)) - 1), j1 = std::min(drawing.height - 1, int(std::ceil(y1)) + 1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                const double a = coverage(shape, i, j, antialias);
                if (a <= 0) continue;
                cv::Vec3b& px = image.at<cv::Vec3b>(j, i);
                const uint8_t c[3] = {shape.colour.b, shape.colour.g, shape.colour.r};
                for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<uint8_t>(px[k] * (1 - a) + c[k] * a);
            }
    }
    return image;
}

std::vector<Point2> drawing_vertices(const Drawing& drawing) {
    std::vector<Point2> out;
    for (const DrawnShape& shape : drawing.shapes)
        for (const auto& ring : shape.rings) out.insert(out.end(), ring.begin(), ring.end());
    return out;
}

std::vector<Point2> star_ring(Point2 centre, double radius, int points, double inner_ratio, double phase) {
    const bool star = inner_ratio > 0 && inner_ratio != 1;
    const int count = star ? 2 * points : points;
    std::vector<Point2> ring;
    for (int i = 0; i < count; ++i) {
        const double angle = phase + 2 * M_PI * i / count;
        const double r = (star && i % 2 == 1) ? radius * inner_ratio : radius;
        ring.push_back({centre.x + r * std::cos(angle), centre.y - r * std::sin(angle)});
    }
    return ring;
}

std::vector<Point2> rotated_rectangle(Point2 centre, double w, double h, double angle) {
    return transformed({{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}}, angle, centre);
}

std::vector<Point2> rounded_rectangle(Point2 centre, double w, double h, double r, int arc_segments) {
    std::vector<Point2> ring;
    const double hx = w / 2 - r, hy = h / 2 - r;
    const Point2 centres[4] = {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
    for (int q = 0; q < 4; ++q)
        for (int s = 0; s <= arc_segments; ++s) {
            const double angle = M_PI / 2 * (q + double(s) / arc_segments);
            ring.push_back({centre.x + centres[q].x + r * std::cos(angle), centre.y + centres[q].y + r * std::sin(angle)});
        }
    return ring;
}

MapCase make_map_case(const MapOptions& options) {
    MapCase map;
    map.options = options;
    map.drawing.width = map.drawing.height = options.size;
    map.drawing.background = {228, 232, 235};
    const int n = options.buildings;
    if (n < 1) throw std::invalid_argument("a map needs at least one building");
    const int k = int(std::ceil(std::sqrt(double(n))));
    const double gap = options.min_gap;
    const double cell = (options.size - gap) / k;
    const double avail = cell - gap;
    if (avail < 8)
        throw std::invalid_argument(std::to_string(n) + " buildings " + std::to_string(gap) + " px apart do not fit in " +
                                    std::to_string(options.size) + " px (cells under 8 px)");
    Random random(options.seed);
    std::vector<int> cells(size_t(k) * k);
    for (size_t c = 0; c < cells.size(); ++c) cells[c] = int(c);
    for (size_t c = cells.size() - 1; c > 0; --c) std::swap(cells[c], cells[random.below(c + 1)]);
    cells.resize(size_t(n));
    std::sort(cells.begin(), cells.end());  // reading order: row by row

    const double origin = -0.5 + gap / 2;
    for (int c : cells) {
        // The footprint's box: the cell less half the gap on each side (and 0.5 px for snapping).
        const double bx0 = origin + (c % k) * cell + gap / 2 + 0.5, by0 = origin + (c / k) * cell + gap / 2 + 0.5;
        const double room = avail - 1.0;
        Footprint fp;
        const bool l_shape = random.uniform(0, 1) < options.l_fraction;
        const bool rotated = random.uniform(0, 1) < options.rotated_fraction;
        fp.kind = l_shape ? Footprint::Kind::LShape : rotated ? Footprint::Kind::Rotated : Footprint::Kind::Rectangle;
        double w = random.uniform(0.5, 1.0) * room, h = random.uniform(0.5, 1.0) * room;
        std::vector<Point2> local;
        if (l_shape) {
            const double cw = random.uniform(0.35, 0.6) * w, ch = random.uniform(0.35, 0.6) * h;
            const int corner = int(random.below(4));
            // The w x h rectangle less a cw x ch notch at one corner (mirrored to corner `corner`).
            local = {{0, 0}, {w - cw, 0}, {w - cw, ch}, {w, ch}, {w, h}, {0, h}};
            for (Point2& p : local) {
                if (corner & 1) p.x = w - p.x;
                if (corner & 2) p.y = h - p.y;
                p.x -= w / 2, p.y -= h / 2;
            }
            if ((corner == 1) || (corner == 2)) std::reverse(local.begin(), local.end());
        } else {
            local = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
        }
        const double angle = rotated ? random.uniform(0, M_PI / 2) : 0.0;
        const double ca = std::abs(std::cos(angle)), sa = std::abs(std::sin(angle));
        const double scale = std::min({1.0, room / (w * ca + h * sa), room / (w * sa + h * ca)});
        for (Point2& p : local) p.x *= scale, p.y *= scale;
        const double ew = (w * ca + h * sa) * scale, eh = (w * sa + h * ca) * scale;
        const Point2 centre{bx0 + ew / 2 + random.uniform(0, room - ew), by0 + eh / 2 + random.uniform(0, room - eh)};
        fp.outline = transformed(local, angle, centre);
        fp.angle = angle;
        if (!rotated && !options.antialias)
            for (Point2& p : fp.outline) p.x = snap_half(p.x), p.y = snap_half(p.y);
        fp.height = random.uniform(options.min_height, options.max_height);

        DrawnShape shape;
        shape.rings = {fp.outline};
        // A flat colour clearly darker than the background (luminance <= 170 of 235).
        do {
            shape.colour = {uint8_t(random.uniform(20, 220)), uint8_t(random.uniform(20, 220)), uint8_t(random.uniform(20, 220))};
        } while (0.299 * shape.colour.r + 0.587 * shape.colour.g + 0.114 * shape.colour.b > 170);
        map.drawing.shapes.push_back(shape);
        map.footprints.push_back(fp);
    }
    return map;
}

std::string map_obj(const MapCase& map) {
    std::ostringstream obj;
    obj << std::setprecision(15);
    const MapOptions& o = map.options;
    obj << "# seamless-make-case map: " << map.footprints.size() << " footprints extruded, " << o.size << " px, seed "
        << o.seed << ", " << o.px_per_unit << " px per unit, seen from +Z (x right, y up)\n";
    int base = 1;
    std::ostringstream faces;
    for (const Footprint& fp : map.footprints) {
        std::vector<Point2> p;
        for (const Point2& q : fp.outline) p.push_back({(q.x - o.size / 2.0) / o.px_per_unit, (o.size / 2.0 - q.y) / o.px_per_unit});
        if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
        const int n = int(p.size());
        for (const Point2& q : p) obj << "v " << q.x << " " << q.y << " 0\n";
        for (const Point2& q : p) obj << "v " << q.x << " " << q.y << " " << fp.height << "\n";
        // Caps: a fan from the first vertex whose fan triangles all turn left (any vertex of a convex
        // outline, the reflex one of an L).
        int apex = -1;
        for (int a = 0; a < n && apex < 0; ++a) {
            bool ok = true;
            for (int t = 1; t + 1 < n && ok; ++t) ok = cross(p[a], p[(a + t) % n], p[(a + t + 1) % n]) > 1e-12;
            if (ok) apex = a;
        }
        if (apex < 0) throw std::logic_error("map_obj: a footprint is not fan-triangulable");
        for (int t = 1; t + 1 < n; ++t) {
            const int a = apex, b = (apex + t) % n, c = (apex + t + 1) % n;
            faces << "f " << base + n + a << " " << base + n + b << " " << base + n + c << "\n";  // top, up
            faces << "f " << base + a << " " << base + c << " " << base + b << "\n";              // bottom, down
        }
        for (int i = 0; i < n; ++i) {
            const int j = (i + 1) % n;
            faces << "f " << base + i << " " << base + j << " " << base + j + n << " " << base + i + n << "\n";
        }
        base += 2 * n;
    }
    obj << faces.str();
    return obj.str();
}

void write_map_case(const MapCase& map, const std::string& directory) {
    write_png(directory + "/map.png", render_drawing(map.drawing, map.options.antialias));
    write_text(directory + "/map.obj", map_obj(map));
    const MapOptions& o = map.options;
    std::ostringstream json;
    json << std::setprecision(15);
    json << "{\n  \"image\": \"map.png\", \"mesh\": \"map.obj\", \"width\": " << o.size << ", \"height\": " << o.size
         << ",\n  \"convention\": \"pixels; pixel (i, j) is the unit square centred on (i, j); mesh x = (px - size/2) / "
            "px_per_unit, y = (size/2 - py) / px_per_unit\",\n"
         << "  \"options\": {\"buildings\": " << o.buildings << ", \"size\": " << o.size << ", \"seed\": " << o.seed
         << ", \"antialias\": " << (o.antialias ? "true" : "false") << ", \"min_gap\": " << o.min_gap
         << ", \"rotated_fraction\": " << o.rotated_fraction << ", \"l_fraction\": " << o.l_fraction
         << ", \"px_per_unit\": " << o.px_per_unit << ", \"min_height\": " << o.min_height
         << ", \"max_height\": " << o.max_height << "},\n  \"corners\": ";
    std::vector<Point2> all;
    for (const Footprint& fp : map.footprints) all.insert(all.end(), fp.outline.begin(), fp.outline.end());
    json_points(json, all);
    json << ",\n  \"footprints\": [\n";
    for (size_t i = 0; i < map.footprints.size(); ++i) {
        const Footprint& fp = map.footprints[i];
        json << "    {\"kind\": \"" << kind_name(fp.kind) << "\", \"height\": " << fp.height << ", \"angle\": " << fp.angle
             << ", \"vertices\": ";
        json_points(json, fp.outline);
        json << "}" << (i + 1 < map.footprints.size() ? ",\n" : "\n");
    }
    json << "  ]\n}\n";
    write_text(directory + "/vertices.json", json.str());
}

void write_drawing(const Drawing& drawing, bool antialias, const std::string& directory, const std::string& name) {
    write_png(directory + "/" + name + ".png", render_drawing(drawing, antialias));
    std::ostringstream json;
    json << std::setprecision(12) << "{\"image\": \"" << name << ".png\", \"width\": " << drawing.width
         << ", \"height\": " << drawing.height << ", \"antialias\": " << (antialias ? "true" : "false")
         << ",\n \"corners\": ";
    json_points(json, drawing_vertices(drawing));
    json << "}\n";
    write_text(directory + "/" + name + ".json", json.str());
}

}  // namespace seamless::testing
