// obj_mesh.cpp: OBJ loading with tinyobjloader, after a strict pass over the raw `v` and `f` records that
// refuses what tinyobjloader would read as a silently different mesh (or read out of bounds), naming the
// line: a vertex with fewer than three numbers or a non-finite one, a face with fewer than three vertices,
// a face index that is not an integer, is 0, does not fit in 32 bits, or lies outside the vertex list.
// A `#` on a `v` or `f` record starts a comment to the line's end, as on a line of its own.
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
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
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

struct ObjCensus {
    size_t vertices = 0, triangles = 0;  // triangles: what triangulating every face as a fan gives
};

// The strict pass over the whole text (see the top of the file). Refuses more vertices or triangles than a
// .seam file holds before anything is allocated for them.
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
            for (const std::string& word : words) resolve_face_index(word, line_number, census.vertices, total, path);
            census.triangles += words.size() - 2;
            if (census.triangles > SEAM_MAX_TRIANGLES)
                throw InputError(path, at_line(line_number) + "the faces so far make more than " +
                                           std::to_string(SEAM_MAX_TRIANGLES) + " triangles, the most a .seam file holds");
        }
    });
    return census;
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

    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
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
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
        size_t at = 0;
        for (size_t face = 0; face < shape.mesh.num_face_vertices.size(); ++face) {
            const unsigned corners = shape.mesh.num_face_vertices[face];
            if (corners != 3)
                throw std::logic_error("OBJ reading: tinyobjloader returned a face of " + std::to_string(corners) +
                                       " vertices from " + path + " after triangulation");
            uint32_t triangle[3];
            for (unsigned k = 0; k < 3; ++k) {
                const int index = indices[at + k].vertex_index;
                if (index < 0 || static_cast<size_t>(index) >= count)
                    throw std::logic_error("OBJ reading: tinyobjloader returned vertex index " + std::to_string(index) +
                                           " from " + path + ", which the strict pass did not see");
                triangle[k] = static_cast<uint32_t>(index);
            }
            at += 3;
            // A triangle that repeats a vertex has no area in any state: dropped, as tinyobjloader drops a
            // polygon of zero area and the glTF reader a triangle welded into a line.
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
