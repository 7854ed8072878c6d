// obj_mesh.cpp: OBJ loading with tinyobjloader, after a strict pass over the raw `v` and `f` records that
// refuses what tinyobjloader would read as a silently different mesh (or read out of bounds), naming the
// line: a vertex with fewer than three numbers or a non-finite one, a face with fewer than three vertices,
// a face index that is not an integer, is 0, does not fit in 32 bits, or lies outside the vertex list.
// A `#` on a `v` or `f` record starts a comment to the line's end, as on a line of its own. Faces of more
// than three vertices are triangulated here (triangulate_face), not by tinyobjloader, whose ear clipping
// takes minutes on one large face and drops parts of concave ones.
#include "io/obj_mesh.h"

#include "io/input_error.h"
#include "seamless/seam_format.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace seamless::bake {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Calls visit(line_number, record, offset) for every line, split as tinyobjloader splits them ("\n",
// "\r\n" or "\r"), the record starting after the leading blanks (at `offset` in `text`) and ending at the
// line's end or its first NUL (where tinyobjloader's C-string parsing stops).
template <typename Visit>
void for_each_line(const std::string& text, Visit visit) {
    size_t line_number = 0, at = 0;
    while (at < text.size()) {
        size_t end = at;
        while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
        ++line_number;
        std::string line = text.substr(at, end - at);
        const size_t nul = line.find('\0');
        if (nul != std::string::npos) line.resize(nul);
        size_t first = 0;
        while (first < line.size() && is_space(line[first])) ++first;
        visit(line_number, line.c_str() + first, at + first);
        at = end;
        if (at < text.size()) at += text[at] == '\r' && at + 1 < text.size() && text[at + 1] == '\n' ? 2 : 1;
    }
}

// The whitespace-separated words after a record's keyword.
std::vector<std::string> words_after_keyword(const char* record, size_t keyword_length) {
    std::vector<std::string> words;
    const char* p = record + keyword_length;
    while (*p) {
        while (is_space(*p)) ++p;
        const char* start = p;
        while (*p && !is_space(*p)) ++p;
        if (p > start) words.emplace_back(start, p);
    }
    return words;
}

// A decimal number as OBJ writes one: [+-] digits [. digits] [e [+-] digits], or [+-] . digits [...].
// (tinyobjloader would read "0x10" or "3abc" as something else; strtod alone would accept "inf" and hex.)
bool is_decimal_number(const std::string& word) {
    size_t k = 0;
    if (k < word.size() && (word[k] == '+' || word[k] == '-')) ++k;
    size_t digits = 0;
    while (k < word.size() && std::isdigit(static_cast<unsigned char>(word[k]))) ++k, ++digits;
    if (k < word.size() && word[k] == '.') {
        ++k;
        while (k < word.size() && std::isdigit(static_cast<unsigned char>(word[k]))) ++k, ++digits;
    }
    if (digits == 0) return false;
    if (k < word.size() && (word[k] == 'e' || word[k] == 'E')) {
        ++k;
        if (k < word.size() && (word[k] == '+' || word[k] == '-')) ++k;
        size_t exponent_digits = 0;
        while (k < word.size() && std::isdigit(static_cast<unsigned char>(word[k]))) ++k, ++exponent_digits;
        if (exponent_digits == 0) return false;
    }
    return k == word.size();
}

std::string at_line(size_t line_number) { return "line " + std::to_string(line_number) + ": "; }

// A `v` record: at least three decimal numbers, each finite and within kLargestCoordinate.
// Further numbers (w, or a vertex colour) are tinyobjloader's business.
void check_vertex_record(const char* record, size_t line_number, size_t vertex, const std::string& path) {
    const std::vector<std::string> words = words_after_keyword(record, 1);
    const std::string where = at_line(line_number) + "vertex " + std::to_string(vertex) + " ";
    if (words.size() < 3)
        throw InputError(path, where + "has " + std::to_string(words.size()) +
                                   " coordinate(s); a 'v' record needs three (x y z)");
    for (int axis = 0; axis < 3; ++axis) {
        const std::string& word = words[axis];
        const double value = std::strtod(word.c_str(), nullptr);
        if (!is_decimal_number(word)) {
            if (!std::isfinite(value))
                throw InputError(path, where + "has a non-finite coordinate ('" + word + "')");
            throw InputError(path, where + "has a coordinate that is not a decimal number ('" + word + "')");
        }
        if (!std::isfinite(value) || std::fabs(value) > kLargestCoordinate)
            throw InputError(path, where + "has a coordinate " + kLargestCoordinateText + " ('" + word + "'); scale the mesh down");
    }
}

// One vertex reference of an `f` record ("7", "-1", "7/2", "7//3", "7/2/3"): checks the vertex index as
// written and returns it resolved, 0-based. `defined` vertices precede the record; `total` are in the file.
uint32_t resolve_face_index(const std::string& word, size_t line_number, size_t defined, size_t total,
                            const std::string& path) {
    const std::string written = word.substr(0, word.find('/'));
    const std::string where = at_line(line_number) + "face index '" + written + "'";
    size_t k = written.empty() || (written[0] != '-' && written[0] != '+') ? 0 : 1;
    if (k == written.size()) throw InputError(path, where + " is not an integer");
    for (size_t i = k; i < written.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(written[i]))) throw InputError(path, where + " is not an integer");
    const bool relative = written[0] == '-';
    // More than ten digits, or a value above 2^32 - 1: not a 32-bit index (tinyobjloader would wrap it).
    const std::string digits = written.substr(k);
    const size_t significant = digits.find_first_not_of('0') == std::string::npos ? 0 : digits.size() - digits.find_first_not_of('0');
    const unsigned long long magnitude = significant <= 10 ? std::strtoull(digits.c_str(), nullptr, 10) : ~0ull;
    if (magnitude > UINT32_MAX)
        throw InputError(path, where + " does not fit in 32 bits");
    if (magnitude == 0)
        throw InputError(path, where + " is 0; OBJ indices start at 1 (negative ones count back from the last vertex)");
    if (relative) {
        const long long resolved = static_cast<long long>(defined) - static_cast<long long>(magnitude) + 1;  // 1-based
        if (resolved < 1)
            throw InputError(path, where + " is relative: it counts back from the " + std::to_string(defined) +
                                       " vertices defined before this line and resolves to vertex " +
                                       std::to_string(resolved) + ", outside the vertex list 1.." +
                                       std::to_string(defined));
        return static_cast<uint32_t>(resolved - 1);
    }
    if (magnitude > total)
        throw InputError(path, where + " refers to vertex " + std::to_string(magnitude) + "; the file has " +
                                   std::to_string(total) + " vertices (1.." + std::to_string(total) + ")");
    return static_cast<uint32_t>(magnitude - 1);
}

bool is_record(const char* record, char keyword) { return record[0] == keyword && is_space(record[1]); }

// Blanks what follows a `#` on every `v` and `f` record (tinyobjloader would read a face's comment as
// more vertex references), keeping every other byte where it was, so line numbers stay.
void blank_trailing_comments(std::string& text) {
    for_each_line(text, [&](size_t, const char* record, size_t offset) {
        if (!is_record(record, 'v') && !is_record(record, 'f')) return;
        if (const char* hash = std::strchr(record, '#'))  // within this line: the same bytes, so `text` may change
            std::fill_n(text.begin() + offset + (hash - record), std::strlen(hash), ' ');
    });
}

// Blanks every `f` record, keeping every other byte where it was: the faces are the strict pass's, so
// tinyobjloader reads only the vertices (it holds at most 255 vertices a face, and its triangulation is
// slow and drops parts of concave faces).
void blank_face_records(std::string& text) {
    for_each_line(text, [&](size_t, const char* record, size_t offset) {
        if (is_record(record, 'f')) std::fill_n(text.begin() + offset, std::strlen(record), ' ');
    });
}

struct ObjCensus {
    size_t vertices = 0;
    size_t triangles = 0;  // n - 2 for every face of n vertices: what triangulate_face gives
    // The faces in file order, their vertices resolved (0-based): face f is face_vertices[face_start[f],
    // face_start[f + 1]).
    std::vector<uint32_t> face_start{0}, face_vertices;
    std::vector<std::pair<size_t, size_t>> polygon_lines;  // (face, line) of each face of 4 or more vertices
    size_t faces() const { return face_start.size() - 1; }
    size_t line_of(size_t face) const {  // of a face of 4 or more vertices
        return std::lower_bound(polygon_lines.begin(), polygon_lines.end(), std::make_pair(face, size_t{0}))->second;
    }
};

// The strict pass over the whole text (see the top of the file), which also collects the faces. Refuses
// more vertices or triangles than a .seam file holds before anything is allocated for them.
ObjCensus check_obj_records(const std::string& text, const std::string& path) {
    ObjCensus census;
    size_t total = 0;
    for_each_line(text, [&](size_t, const char* record, size_t) {
        if (is_record(record, 'v')) ++total;
    });
    if (total > SEAM_MAX_VERTICES)
        throw InputError(path, "the mesh has " + std::to_string(total) + " vertices, at most " +
                                   std::to_string(SEAM_MAX_VERTICES) + " are supported");
    for_each_line(text, [&](size_t line_number, const char* record, size_t) {
        if (is_record(record, 'v')) {
            check_vertex_record(record, line_number, ++census.vertices, path);
        } else if (is_record(record, 'f')) {
            const std::vector<std::string> words = words_after_keyword(record, 1);
            if (words.size() < 3)
                throw InputError(path, at_line(line_number) + "face has " + std::to_string(words.size()) +
                                           " vertex reference(s); a face needs at least 3");
            census.triangles += words.size() - 2;
            if (census.triangles > SEAM_MAX_TRIANGLES)
                throw InputError(path, at_line(line_number) + "the faces so far make more than " +
                                           std::to_string(SEAM_MAX_TRIANGLES) + " triangles, the most a .seam file holds");
            if (words.size() > 3) census.polygon_lines.emplace_back(census.faces(), line_number);
            for (const std::string& word : words)
                census.face_vertices.push_back(resolve_face_index(word, line_number, census.vertices, total, path));
            census.face_start.push_back(static_cast<uint32_t>(census.face_vertices.size()));
        }
    });
    return census;
}


// Triangulating a face: the work ear clipping may do, in steps (one vertex visited), per vertex of the
// face. Simple faces take a few steps a vertex (a convex one of 200,000 vertices: 2; an icon's outline:
// tens); one that crosses itself over and over, or is built to defeat the ear tests, is refused instead
// of taking time that grows with the square of its size.
constexpr uint64_t kTriangulationStepsPerVertex = 256;

// A face's vertices projected onto the plane that its normal (Newell's) is most nearly perpendicular to,
// turning counter-clockwise.
struct ProjectedFace {
    std::vector<double> x, y;
    bool degenerate = false;  // no area: its vertices on one line (or its parts cancel out)
};

// Into *face, whose vectors are reused from face to face.
void project_face(const uint32_t* ring, size_t n, const std::vector<double>& positions, ProjectedFace* face) {
    const auto at = [&](size_t k, int axis) { return positions[3 * static_cast<size_t>(ring[k]) + axis]; };
    double normal[3] = {0, 0, 0}, low[3], high[3];
    for (int a = 0; a < 3; ++a) low[a] = high[a] = at(0, a);
    for (size_t k = 0; k < n; ++k) {
        const size_t l = k + 1 == n ? 0 : k + 1;
        for (int a = 0; a < 3; ++a) {
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            normal[a] += (at(k, b) - at(l, b)) * (at(k, c) + at(l, c));
            low[a] = std::min(low[a], at(k, a));
            high[a] = std::max(high[a], at(k, a));
        }
    }
    int drop = 0;
    for (int a = 1; a < 3; ++a)
        if (std::fabs(normal[a]) > std::fabs(normal[drop])) drop = a;
    const double extent = std::max({high[0] - low[0], high[1] - low[1], high[2] - low[2]});
    face->degenerate = !(std::fabs(normal[drop]) > 1e-12 * extent * extent);  // twice the area, against the size
    const int u = (drop + 1) % 3, v = (drop + 2) % 3;  // (u, v, drop) right-handed: counter-clockwise if normal > 0
    const double flip = normal[drop] < 0 ? -1.0 : 1.0;
    face->x.resize(n);
    face->y.resize(n);
    for (size_t k = 0; k < n; ++k) face->x[k] = at(k, u), face->y[k] = flip * at(k, v);
}

// A vertex this close to the line through its neighbours, in parts of the face's size, counts as on it:
// about eight times float's resolution, at which OBJ coordinates are read, so that a finely sampled curve
// is not taken for one that zigzags.
constexpr double kFlatTolerance = 1e-6;

// Twice the signed area of triangle (a, b, c): > 0 counter-clockwise.
double orientation(const ProjectedFace& f, uint32_t a, uint32_t b, uint32_t c) {
    return (f.x[b] - f.x[a]) * (f.y[c] - f.y[a]) - (f.y[b] - f.y[a]) * (f.x[c] - f.x[a]);
}

// Ear clipping of a projected face, the ring a doubly linked list (earcut's scheme). First every vertex on
// a line with its neighbours (is_flat) is cut: its triangle has no area (earcut drops such vertices; here
// each vertex stays in a triangle). Then a convex vertex whose triangle holds no reflex or flat vertex of
// the face is an ear, cut off, and its two neighbours are tested again; when no vertex is left to test,
// every vertex once more (an ear may appear where a reflex vertex turned convex); when even that finds none
// (a face that crosses itself, or rounding), the vertex of the last cut is cut. The reflex and flat
// vertices are found through a k-d tree (kdbush's layout), so that an ear test looks at those near its
// triangle only. Every triangle keeps the face's winding; every step counts against the budget.
class EarClipper {
public:
    EarClipper(const ProjectedFace& face, uint64_t step_budget)
        : f_(face), n_(static_cast<uint32_t>(face.x.size())), budget_(step_budget), prev_(n_), next_(n_), reflex_(n_),
          removed_(n_, 0), in_tree_(n_, 0), edge_moved_(n_, 0.0), tree_position_(n_, 0) {
        for (uint32_t k = 0; k < n_; ++k) prev_[k] = k == 0 ? n_ - 1 : k - 1, next_[k] = k + 1 == n_ ? 0 : k + 1;
        for (uint32_t k = 0; k < n_; ++k) reflex_[k] = orientation(f_, prev_[k], k, next_[k]) <= 0;
        double low = f_.x[0], high = f_.x[0];
        for (uint32_t k = 0; k < n_; ++k) {
            low = std::min({low, f_.x[k], f_.y[k]});
            high = std::max({high, f_.x[k], f_.y[k]});
        }
        flat_distance_ = kFlatTolerance * (high - low);
    }
    // The triangles as positions in the ring, or false when the steps ran out.
    bool run(std::vector<uint32_t>* triangles) {
        std::deque<uint32_t> flat, pending;  // to test, in turn: flat vertices first
        std::vector<char> queued(n_, 0);
        const auto queue = [&](uint32_t k) {
            if (queued[k]) return;
            queued[k] = 1;
            (is_flat(k) ? flat : pending).push_back(k);
        };
        for (uint32_t k = 0; k < n_; ++k) queue(k);
        uint32_t remaining = n_, last = 0;
        // The flat vertices go first, before the tree is built: a finely sampled curve is mostly flat ones.
        while (remaining > 3 && !flat.empty()) {
            ++steps_;
            const uint32_t k = flat.front();
            flat.pop_front();
            queued[k] = 0;
            if (removed_[k]) continue;
            if (!is_flat(k)) {
                queue(k);
                continue;
            }
            last = cut(k, true, triangles);
            --remaining;
            queue(last), queue(prev_[last]);
        }
        build_tree();
        bool cut_since_retest = false;
        while (remaining > 3) {
            if (++steps_ > budget_) return false;
            if (flat.empty() && pending.empty()) {
                if (cut_since_retest) {  // every vertex once more
                    cut_since_retest = false;
                    for (uint32_t k = next_[last], count = 0; count < remaining; k = next_[k], ++count) queue(k);
                    steps_ += remaining;
                } else {  // no ear anywhere
                    last = cut(last, false, triangles);
                    --remaining;
                    queue(last), queue(prev_[last]);
                }
                continue;
            }
            std::deque<uint32_t>& from = flat.empty() ? pending : flat;
            const uint32_t k = from.front();
            from.pop_front();
            queued[k] = 0;
            if (removed_[k]) continue;
            const bool flat_now = is_flat(k);
            if (!flat_now && (reflex_[k] || !is_ear(k))) continue;
            last = cut(k, flat_now, triangles);
            --remaining;
            cut_since_retest = true;
            queue(last), queue(prev_[last]);  // the two whose triangles changed
        }
        triangles->insert(triangles->end(), {prev_[last], last, next_[last]});
        return steps_ <= budget_;
    }

private:
    static constexpr uint32_t kLeaf = 8;  // tree nodes of at most this many vertices are scanned

    // How far the outline would move if vertex k were cut as flat: its distance from the line through its
    // neighbours, plus the most its two edges have moved already (so that a run of such cuts never strays
    // further from the face's vertices than the tolerance; 0 where the neighbours coincide: a spike).
    double flat_deviation(uint32_t k) const {
        const uint32_t a = prev_[k], c = next_[k];
        const double base = std::hypot(f_.x[c] - f_.x[a], f_.y[c] - f_.y[a]);
        return (base > 0 ? std::fabs(orientation(f_, a, k, c)) / base : 0.0) + std::max(edge_moved_[a], edge_moved_[k]);
    }
    // Vertex k lies on the line through its neighbours within kFlatTolerance of the face's size, below what
    // float coordinates resolve: cutting it changes the outline by no more.
    bool is_flat(uint32_t k) const { return flat_deviation(k) <= flat_distance_; }
    // Cuts off vertex k's triangle (as flat, or as an ear); returns its next vertex.
    uint32_t cut(uint32_t k, bool flat, std::vector<uint32_t>* triangles) {
        const uint32_t a = prev_[k], c = next_[k];
        triangles->insert(triangles->end(), {a, k, c});
        edge_moved_[a] = flat ? flat_deviation(k) : 0.0;  // an ear's new edge is the outline of what is left
        removed_[k] = 1;
        forget(k);
        next_[a] = c, prev_[c] = a;
        for (const uint32_t changed : {a, c}) {
            reflex_[changed] = orientation(f_, prev_[changed], changed, next_[changed]) <= 0;
            if (!reflex_[changed]) forget(changed);
        }
        return c;
    }
    // No reflex or flat vertex (other than its corners, or one where a neighbour is) inside or on the
    // triangle of convex vertex k.
    bool is_ear(uint32_t k) {
        const uint32_t a = prev_[k], c = next_[k];
        const double x0 = std::min({f_.x[a], f_.x[k], f_.x[c]}), x1 = std::max({f_.x[a], f_.x[k], f_.x[c]});
        const double y0 = std::min({f_.y[a], f_.y[k], f_.y[c]}), y1 = std::max({f_.y[a], f_.y[k], f_.y[c]});
        const auto blocks = [&](uint32_t p) {
            ++steps_;
            if (!in_tree_[p] || p == a || p == k || p == c) return false;
            const double x = f_.x[p], y = f_.y[p];
            if (x < x0 || x > x1 || y < y0 || y > y1) return false;
            if ((x == f_.x[a] && y == f_.y[a]) || (x == f_.x[c] && y == f_.y[c])) return false;
            return orientation(f_, a, k, p) >= 0 && orientation(f_, k, c, p) >= 0 && orientation(f_, c, a, p) >= 0;
        };
        struct Node {
            uint32_t lo, hi;
            bool by_x;
        };
        Node stack[64];  // the tree is at most 33 levels deep
        int depth = 0;
        stack[depth++] = {0, static_cast<uint32_t>(items_.size()), true};
        while (depth > 0) {
            const Node node = stack[--depth];
            if (node.hi - node.lo <= kLeaf) {
                for (uint32_t e = node.lo; e < node.hi; ++e)
                    if (blocks(items_[e])) return false;
                continue;
            }
            const uint32_t mid = (node.lo + node.hi) / 2;
            if (live_[mid] == 0 || misses(box_[mid], a, k, c)) continue;  // nothing there that could block
            const uint32_t p = items_[mid];
            if (blocks(p)) return false;
            const double split = node.by_x ? f_.x[p] : f_.y[p];
            if ((node.by_x ? x0 : y0) <= split) stack[depth++] = {node.lo, mid, !node.by_x};
            if ((node.by_x ? x1 : y1) >= split) stack[depth++] = {mid + 1, node.hi, !node.by_x};
        }
        return steps_ <= budget_;
    }
    struct Box {
        double x0, x1, y0, y1;
    };
    // Whether the box lies wholly outside the counter-clockwise triangle (a, b, c): apart from its box, or
    // beyond the line of one of its edges (so that a thin triangle across a crowd of vertices near it, as at
    // the points of a finely drawn star, looks at few of them).
    bool misses(const Box& box, uint32_t a, uint32_t b, uint32_t c) const {
        ++steps_;
        if (box.x0 > std::max({f_.x[a], f_.x[b], f_.x[c]}) || box.x1 < std::min({f_.x[a], f_.x[b], f_.x[c]}) ||
            box.y0 > std::max({f_.y[a], f_.y[b], f_.y[c]}) || box.y1 < std::min({f_.y[a], f_.y[b], f_.y[c]}))
            return true;
        const uint32_t corners[3] = {a, b, c};
        for (int e = 0; e < 3; ++e) {
            const uint32_t u = corners[e], v = corners[e == 2 ? 0 : e + 1];
            const double dx = f_.x[v] - f_.x[u], dy = f_.y[v] - f_.y[u];
            const auto outside = [&](double x, double y) { return dx * (y - f_.y[u]) - dy * (x - f_.x[u]) < 0; };
            if (outside(box.x0, box.y0) && outside(box.x1, box.y0) && outside(box.x0, box.y1) && outside(box.x1, box.y1))
                return true;
        }
        return false;
    }
    // The vertices reflex or flat once the flat ones are cut, as a k-d tree in one array: a node's range
    // [lo, hi) has its split vertex in the middle, the lower half (in x, then y, alternately) before it, and
    // its box in box_. A convex vertex stays convex while ears are cut from a face that does not cross
    // itself, so the tree only loses vertices (forget), counted per node in live_.
    void build_tree() {
        for (uint32_t k = 0; k < n_; ++k)
            if (!removed_[k] && reflex_[k]) items_.push_back(k), in_tree_[k] = 1;
        live_.assign(items_.size(), 0);
        box_.resize(items_.size());
        struct Node {
            uint32_t lo, hi;
            bool by_x;
        };
        std::vector<Node> todo = {{0, static_cast<uint32_t>(items_.size()), true}};
        while (!todo.empty()) {
            const Node node = todo.back();
            todo.pop_back();
            if (node.hi - node.lo <= kLeaf) continue;
            const uint32_t mid = (node.lo + node.hi) / 2;
            const std::vector<double>& along = node.by_x ? f_.x : f_.y;
            std::nth_element(items_.begin() + node.lo, items_.begin() + mid, items_.begin() + node.hi,
                             [&](uint32_t a, uint32_t b) { return along[a] < along[b]; });
            live_[mid] = node.hi - node.lo;
            Box& box = box_[mid];
            box = {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
            for (uint32_t e = node.lo; e < node.hi; ++e) {
                const uint32_t p = items_[e];
                box = {std::min(box.x0, f_.x[p]), std::max(box.x1, f_.x[p]), std::min(box.y0, f_.y[p]), std::max(box.y1, f_.y[p])};
            }
            todo.push_back({node.lo, mid, !node.by_x});
            todo.push_back({mid + 1, node.hi, !node.by_x});
        }
        for (uint32_t e = 0; e < items_.size(); ++e) tree_position_[items_[e]] = e;
    }
    void forget(uint32_t k) {
        if (!in_tree_[k]) return;
        in_tree_[k] = 0;
        const uint32_t at = tree_position_[k];
        uint32_t lo = 0, hi = static_cast<uint32_t>(items_.size());
        while (hi - lo > kLeaf) {
            const uint32_t mid = (lo + hi) / 2;
            --live_[mid];
            if (at == mid) return;
            (at < mid ? hi : lo) = at < mid ? mid : mid + 1;
        }
    }

    const ProjectedFace& f_;
    const uint32_t n_;
    const uint64_t budget_;
    mutable uint64_t steps_ = 0;
    double flat_distance_ = 0;
    std::vector<uint32_t> prev_, next_;
    std::vector<char> reflex_, removed_, in_tree_;
    std::vector<double> edge_moved_;  // of the edge from each vertex to its next: how far flat cuts moved it
    std::vector<uint32_t> tree_position_, items_, live_;  // items_: the tree; live_[mid]: the node's live vertices
    std::vector<Box> box_;                                // box_[mid]: the node's vertices' box
};

// Appends face `ring`'s n - 2 triangles (n >= 3 vertex indices in the file's order) to `out`, each of the
// face's own vertices in its winding. A triangle stays as it is; a quad that is convex or flat in its plane
// is split along its shorter diagonal (tinyobjloader's rule, which earlier versions used, in float as it
// computes it), any other quad and every larger face cut by ear clipping, or as a zig-zag strip when it is
// convex or has no area (0 1 n-1, 1 2 n-1, n-1 2 n-2, ...: no vertex in more than four of its triangles; a
// fan from one vertex put 199,998 triangles on it, and each move of that vertex in a search priced them
// all: a straight face of 20,000 vertices baked for minutes).
// False when ear clipping ran out of steps (kTriangulationStepsPerVertex). `face` is scratch.
bool triangulate_face(const uint32_t* ring, size_t n, const std::vector<double>& positions, ProjectedFace& face,
                      std::vector<uint32_t>* out) {
    if (n == 3) {
        out->insert(out->end(), ring, ring + 3);
        return true;
    }
    project_face(ring, n, positions, &face);
    // Convex: no vertex lies on the outer side of the line through its neighbours by more than
    // kFlatTolerance of the face's size (a straight face's rounding, e.g. 20,000 collinear points in a
    // tilted plane, does not make it concave).
    const auto [x_low, x_high] = std::minmax_element(face.x.begin(), face.x.end());
    const auto [y_low, y_high] = std::minmax_element(face.y.begin(), face.y.end());
    const double size = std::max(*x_high - *x_low, *y_high - *y_low);
    bool convex = true;
    for (uint32_t k = 0; k < n && convex; ++k) {
        const uint32_t a = k == 0 ? static_cast<uint32_t>(n - 1) : k - 1, c = k + 1 == n ? 0 : k + 1;
        const double chord = std::hypot(face.x[c] - face.x[a], face.y[c] - face.y[a]);
        convex = orientation(face, a, k, c) >= -kFlatTolerance * size * chord;
    }
    if (n == 4 && (convex || face.degenerate)) {
        const auto squared = [&](uint32_t a, uint32_t b) {
            float sum = 0;
            for (int axis = 0; axis < 3; ++axis) {
                const float d = static_cast<float>(positions[3 * static_cast<size_t>(b) + axis]) -
                                static_cast<float>(positions[3 * static_cast<size_t>(a) + axis]);
                sum += d * d;
            }
            return sum;
        };
        if (squared(ring[0], ring[2]) < squared(ring[1], ring[3]))
            out->insert(out->end(), {ring[0], ring[1], ring[2], ring[0], ring[2], ring[3]});
        else
            out->insert(out->end(), {ring[0], ring[1], ring[3], ring[1], ring[2], ring[3]});
        return true;
    }
    if (face.degenerate || convex) {  // no area to keep, or every vertex an ear: a strip
        // The strip's vertices s: 0, 1, n-1, 2, n-2, ...; triangle i is s[i], s[i+1], s[i+2], every other
        // one turned back into the face's winding.
        size_t low = 1, high = n - 1;
        uint32_t a = ring[0], b = ring[low];
        for (size_t i = 0; i + 2 < n; ++i) {
            const uint32_t c = i % 2 == 0 ? ring[high--] : ring[++low];
            if (i % 2 == 0) out->insert(out->end(), {a, b, c});
            else out->insert(out->end(), {b, a, c});
            a = b, b = c;
        }
        return true;
    }
    std::vector<uint32_t> cut;
    cut.reserve(3 * (n - 2));
    if (!EarClipper(face, kTriangulationStepsPerVertex * n).run(&cut)) return false;
    for (uint32_t k : cut) out->push_back(ring[k]);
    return true;
}

}  // namespace

Mesh load_obj_mesh(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path, "cannot open the mesh file");
    std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    if (file.bad()) throw InputError(path, "cannot read the mesh file");
    file.close();
    blank_trailing_comments(text);
    const ObjCensus census = check_obj_records(text, path);
    if (census.vertices == 0) throw InputError(path, "the mesh has no vertices ('v' records)");
    blank_face_records(text);

    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    config.mtl_search_path = "";  // materials are not used; do not read .mtl files
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, "", config)) {
        std::string error = reader.Error();
        while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) error.pop_back();
        throw InputError(path, "not a readable OBJ file: " + (error.empty() ? std::string("parse error") : error));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const size_t count = attrib.vertices.size() / 3;
    // The strict pass and tinyobjloader read the same records; a disagreement is a bug here, not bad input.
    if (count != census.vertices)
        throw std::logic_error("OBJ reading: tinyobjloader found " + std::to_string(count) + " vertices in " + path +
                               ", the strict pass " + std::to_string(census.vertices));
    Mesh mesh;
    mesh.positions.assign(attrib.vertices.begin(), attrib.vertices.end());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!std::isfinite(mesh.positions[i])) {
            std::ostringstream what;
            what << "vertex " << (i / 3 + 1) << " has a non-finite coordinate (" << mesh.positions[i] << ")";
            throw InputError(path, what.str());
        }
    }
    std::vector<uint32_t> triangles;
    ProjectedFace projected;
    for (size_t face = 0; face < census.faces(); ++face) {
        const uint32_t* ring = &census.face_vertices[census.face_start[face]];
        const size_t corners = census.face_start[face + 1] - census.face_start[face];
        triangles.clear();
        if (!triangulate_face(ring, corners, mesh.positions, projected, &triangles))
            throw InputError(path, at_line(census.line_of(face)) + "face of " + std::to_string(corners) +
                                       " vertices: ear clipping found no triangulation within " +
                                       std::to_string(kTriangulationStepsPerVertex) +
                                       " steps a vertex (the face crosses itself, or winds round and round); "
                                       "triangulate it in the modelling tool, or split it");
        for (size_t t = 0; t < triangles.size(); t += 3) {
            const uint32_t* triangle = &triangles[t];
            // A triangle that repeats a vertex has no area in any state: dropped, as the glTF reader drops
            // a triangle welded into a line.
            if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2]) continue;
            mesh.indices.insert(mesh.indices.end(), triangle, triangle + 3);
        }
    }
    // Dropped polygons and triangles (zero area) can leave nothing to draw.
    if (mesh.triangle_count() == 0)
        throw InputError(path, census.triangles == 0
                                   ? "the mesh has no triangles (no 'f' record with 3 or more vertices)"
                                   : "the mesh has no triangles (every face is degenerate)");
    return mesh;
}

}  // namespace seamless::bake
