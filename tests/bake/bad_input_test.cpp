// Every bad input seamless-bake knows, one ctest case each (docs/errors.md names them): the exit code, a
// message naming the file (and line) and the problem, no output written and none clobbered, no temporary
// left behind, and, for the memory limits, a peak memory that shows nothing large was allocated.
#include "bake_process.h"
#include "prism_case.h"
#include "test_dir.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";
const std::string kCrossObj = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";

// Where a case writes its inputs.
struct Workspace {
    fs::path dir;
    std::string path(const std::string& name) const { return (dir / name).string(); }
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(path(name), std::ios::binary) << bytes;
        return path(name);
    }
};

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string be32(uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// A PNG signature and an IHDR chunk claiming width x height (8-bit RGBA), and no image data: enough for
// the header check, which must refuse it before any decoder runs.
std::string png_header_only(uint32_t width, uint32_t height) {
    const std::string ihdr = "IHDR" + be32(width) + be32(height) + std::string("\x08\x06\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(seam_crc32(0, ihdr.data(), ihdr.size()));
}

std::string corners_json(int count) {
    std::string json = "{\"corners\": [";
    for (int k = 0; k < count; ++k)
        json += (k ? ", [" : "[") + std::to_string((k * 37) % 256) + ", " + std::to_string((k * 91) % 256) + "]";
    return json + "]}";
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";

struct BadInput {
    std::string name;
    // Writes the case's files and returns the arguments before "-o OUT --report REPORT -q".
    std::function<std::vector<std::string>(const Workspace&)> arguments;
    int exit_code;
    std::string file;                   // must appear in the message ("" for usage errors)
    std::vector<std::string> messages;  // each must appear in the message
    long max_peak_rss_kib = 0;          // when > 0: the bake's peak memory stays below it (not under ASan)
    std::string output = "out.seam";    // the -o path inside the workspace
};

std::vector<std::string> obj_case(const Workspace& w, const std::string& text) {
    return {kCrossPng, w.write("mesh.obj", text)};
}

const std::vector<BadInput>& bad_inputs() {
    static const std::vector<BadInput> cases = {
        // --- the mesh (OBJ) ---
        {"obj_missing", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.path("missing.obj")}; }, 1,
         "missing.obj", {"cannot open the mesh file"}},
        {"obj_no_vertices", [](const Workspace& w) { return obj_case(w, "# nothing\n"); }, 1, "mesh.obj",
         {"no vertices"}},
        {"obj_no_triangles", [](const Workspace& w) { return obj_case(w, kTriangle); }, 1, "mesh.obj",
         {"no triangles", "no 'f' record with 3 or more vertices"}},
        {"obj_face_with_two_vertices", [](const Workspace& w) { return obj_case(w, kTriangle + "f 1 2\n"); }, 1,
         "mesh.obj", {"line 4: face has 2 vertex reference(s)", "at least 3"}},
        {"obj_face_with_one_vertex", [](const Workspace& w) { return obj_case(w, kTriangle + "f 3\nf 1 2 3\n"); }, 1,
         "mesh.obj", {"line 4: face has 1 vertex reference(s)"}},
        {"obj_vertex_with_one_coordinate", [](const Workspace& w) { return obj_case(w, "v 1\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"); },
         1, "mesh.obj", {"line 1: vertex 1 has 1 coordinate(s)", "three (x y z)"}},
        {"obj_vertex_with_two_coordinates",
         [](const Workspace& w) { return obj_case(w, "v 0 0 0\n\nv 1 2\nv 1 1 0\nf 1 2 3\n"); }, 1, "mesh.obj",
         {"line 3: vertex 2 has 2 coordinate(s)"}},
        {"obj_vertex_not_a_number", [](const Workspace& w) { return obj_case(w, "v 0 0 0\nv 1 0x10 0\nv 1 1 0\nf 1 2 3\n"); },
         1, "mesh.obj", {"line 2: vertex 2", "not a decimal number ('0x10')"}},
        // The arguments swapped, or a transition file given as the mesh: named for what they are.
        {"mesh_is_an_image", [](const Workspace&) { return std::vector<std::string>{kCrossObj, kCrossPng}; }, 1, "cross.png",
         {"this is a PNG image, not a mesh: the image comes first (seamless-bake IMAGE MESH -o OUT.seam)"}},
        {"image_is_a_mesh", [](const Workspace&) { return std::vector<std::string>{kCrossObj, kCrossObj}; }, 1, "cross.obj",
         {"not an image the baker reads", "(this looks like a mesh: the image comes first"}},
        {"mesh_is_a_seam_file",
         [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("t.seam", std::string("SEAM") + std::string(60, '\0'))}; },
         1, "t.seam", {"this is a .seam transition file, not a mesh"}},
        // Mesh formats the baker does not read: named, not taken for an OBJ with no vertices.
        {"mesh_is_ply", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.ply", "ply\nformat ascii 1.0\nelement vertex 3\n")}; },
         1, "m.ply", {"PLY meshes are not read", "Wavefront OBJ (.obj) and glTF 2.0 (.gltf, .glb)"}},
        {"mesh_is_ascii_stl_named_obj",
         [](const Workspace& w) { return obj_case(w, "solid part\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"); }, 1,
         "mesh.obj", {"STL meshes are not read"}},
        {"mesh_is_binary_stl", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.stl", std::string(84, '\0'))}; },
         1, "m.stl", {".stl meshes are not read"}},
        {"mesh_is_binary_ply_with_an_obj_line_in_its_data",
         [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.ply", "ply\nformat binary_little_endian 1.0\nv 1\n")}; },
         1, "m.ply", {"PLY meshes are not read"}},
        {"mesh_is_fbx", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.obj", std::string("Kaydara FBX Binary  ") + '\0')}; },
         1, "m.obj", {"FBX meshes are not read"}},
        {"mesh_is_glb_named_obj", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, w.write("m.obj", std::string("glTF\2\0\0\0", 8))}; },
         1, "m.obj", {"this is a binary glTF file; name it .glb"}},
        {"obj_vertex_nan", [](const Workspace& w) { return obj_case(w, "v 0 0 0\nv nan 1 0\nv 1 1 0\nf 1 2 3\n"); }, 1,
         "mesh.obj", {"line 2: vertex 2 has a non-finite coordinate ('nan')"}},
        {"obj_vertex_beyond_float", [](const Workspace& w) { return obj_case(w, "v 0 0 0\nv 1e39 1 0\nv 1 1 0\nf 1 2 3\n"); },
         1, "mesh.obj", {"line 2: vertex 2", "beyond +-1e36", "('1e39')"}},
        // Finite floats, but a 3e38 mesh cannot be drawn (the renderer's matrices would leave the normal floats).
        {"obj_vertex_beyond_drawable", [](const Workspace& w) { return obj_case(w, "v 0 0 0\nv -3e38 1 0\nv 1 1 0\nf 1 2 3\n"); },
         1, "mesh.obj", {"line 2: vertex 2", "beyond +-1e36, the largest coordinate the renderer can draw", "scale the mesh down"}},
        {"obj_index_past_the_end", [](const Workspace& w) { return obj_case(w, kTriangle + "f 1 2 7\n"); }, 1, "mesh.obj",
         {"line 4: face index '7' refers to vertex 7; the file has 3 vertices"}},
        {"obj_relative_index_before_the_first",
         [](const Workspace& w) { return obj_case(w, kTriangle + "v 0 1 0\nf -5 -3 -2\n"); }, 1, "mesh.obj",
         {"line 5: face index '-5' is relative", "4 vertices defined before this line", "resolves to vertex 0",
          "outside the vertex list 1..4"}},
        {"obj_index_above_32_bits", [](const Workspace& w) { return obj_case(w, kTriangle + "f 1 2 99999999999\n"); }, 1,
         "mesh.obj", {"line 4: face index '99999999999' does not fit in 32 bits"}},
        {"obj_index_zero", [](const Workspace& w) { return obj_case(w, kTriangle + "f 0 1 2\n"); }, 1, "mesh.obj",
         {"line 4: face index '0' is 0", "start at 1"}},
        {"obj_index_not_an_integer", [](const Workspace& w) { return obj_case(w, kTriangle + "f 1 2 3x\n"); }, 1,
         "mesh.obj", {"line 4: face index '3x' is not an integer"}},
        {"obj_all_vertices_coincide", [](const Workspace& w) { return obj_case(w, "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"); },
         1, "mesh.obj", {"degenerate problem", "all mesh vertices coincide"}},
        // --- the image ---
        {"image_is_a_directory", [](const Workspace& w) { fs::create_directory(w.path("dir.png")); return std::vector<std::string>{w.path("dir.png"), kCrossObj}; }, 1,
         "dir.png", {"is a directory, not an image file"}},
        {"mesh_is_a_directory", [](const Workspace& w) { fs::create_directory(w.path("dir.obj")); return std::vector<std::string>{kCrossPng, w.path("dir.obj")}; }, 1,
         "dir.obj", {"is a directory, not a mesh file"}},
        {"corners_is_a_directory", [](const Workspace& w) { fs::create_directory(w.path("dir.json")); return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.path("dir.json")}; }, 1,
         "dir.json", {"is a directory, not a corners file"}},
        // 2 x 2 pixels: too small for the sub-pixel window, refined with a smaller one (no OpenCV assertion)
        {"image_two_pixels_wide", [](const Workspace& w) {
             cv::Mat tiny(2, 2, CV_8UC1, cv::Scalar(0));
             tiny.at<uint8_t>(0, 0) = 255;
             cv::imwrite(w.path("tiny.png"), tiny);
             return std::vector<std::string>{w.path("tiny.png"), kCrossObj, "--detector", "shi-tomasi"};
         }, 1, "tiny.png", {"corner(s); at least 2 distinct corners are needed"}},
        {"image_missing", [](const Workspace& w) { return std::vector<std::string>{w.path("missing.png"), kCrossObj}; }, 1,
         "missing.png", {"cannot open the image file"}},
        {"image_empty", [](const Workspace& w) { return std::vector<std::string>{w.write("empty.png", ""), kCrossObj}; }, 1,
         "empty.png", {"the image file is empty"}},
        {"image_unknown_format",
         [](const Workspace& w) { return std::vector<std::string>{w.write("text.png", "this is text, not a PNG"), kCrossObj}; },
         1, "text.png", {"not an image the baker reads", "PNG, JPEG, BMP, WebP or PNM"}},
        {"image_tiff",
         [](const Workspace& w) { return std::vector<std::string>{w.write("scan.tif", std::string("II*\0\x08\0\0\0", 8)), kCrossObj}; },
         1, "scan.tif", {"TIFF is not accepted", "convert it to PNG"}},
        {"image_gif",
         [](const Workspace& w) { return std::vector<std::string>{w.write("icon.gif", std::string("GIF89a\x10\0\x10\0\0\0\0;", 14)), kCrossObj}; },
         1, "icon.gif", {"GIF is not read", "convert it to PNG"}},
        {"image_svg",
         [](const Workspace& w) {
             return std::vector<std::string>{
                 w.write("icon.svg", "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"8\" height=\"8\"/>\n"), kCrossObj};
         },
         1, "icon.svg", {"this is an SVG, a vector drawing: render it to a PNG first"}},
        {"image_png_without_ihdr",
         [](const Workspace& w) {
             return std::vector<std::string>{w.write("cut.png", std::string("\x89PNG\r\n\x1a\n", 8) + be32(4) + "gAMA"), kCrossObj};
         },
         1, "cut.png", {"PNG header: no IHDR chunk"}},
        {"image_png_zero_width",
         [](const Workspace& w) { return std::vector<std::string>{w.write("zero.png", png_header_only(0, 64)), kCrossObj}; }, 1,
         "zero.png", {"PNG header: the image is 0x64 pixels"}},
        {"image_jpeg_without_frame_header",
         [](const Workspace& w) { return std::vector<std::string>{w.write("nosof.jpg", "\xFF\xD8\xFF\xD9"), kCrossObj}; }, 1,
         "nosof.jpg", {"JPEG header: no frame header (SOF)"}},
        // 20,000 x 20,000 pixels in a few bytes: refused from the header, so the bake stays small.
        {"image_pixels_above_the_limit",
         [](const Workspace& w) { return std::vector<std::string>{w.write("huge.png", png_header_only(20000, 20000)), kCrossObj}; },
         1, "huge.png", {"20000x20000 = 400000000 pixels", "above the limit of 67108864", "--max-image-pixels"}, 150 * 1024},
        {"image_pixels_above_a_lowered_limit",
         [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--max-image-pixels", "65535"}; }, 1,
         "cross.png", {"256x256 = 65536 pixels", "above the limit of 65535"}},
        {"image_file_above_the_limit",
         [](const Workspace& w) {
             return std::vector<std::string>{w.write("big.png", png_header_only(1, 1) + std::string(17 << 20, '\0')), kCrossObj,
                                             "--max-image-pixels", "1"};
         },
         1, "big.png", {"above the 16777224 read for --max-image-pixels 1"}},
        {"image_data_missing",
         [](const Workspace& w) { return std::vector<std::string>{w.write("nodata.png", png_header_only(64, 64)), kCrossObj}; },
         1, "nodata.png", {"PNG: the file ends after 33 bytes, before its IEND chunk: truncated?"}},
        // A PNG cut short, or with a damaged critical chunk, is refused by the chunk walk before libpng prints
        // its own "libpng error: ..." line.
        {"image_png_truncated",
         [](const Workspace& w) {
             return std::vector<std::string>{w.write("cut.png", read_file(kCrossPng).substr(0, 1000)), kCrossObj};
         },
         1, "cut.png", {"PNG: the file ends inside chunk", "(IDAT)", "truncated?"}},
        {"image_png_damaged",
         [](const Workspace& w) {
             std::string png = read_file(kCrossPng);
             png[png.find("IDAT") + 40] ^= 0x5A;
             return std::vector<std::string>{w.write("damaged.png", png), kCrossObj};
         },
         1, "damaged.png", {"(IDAT)", "fails its CRC check: the file is damaged"}},
        {"image_embedded_not_png_or_jpeg",
         [](const Workspace& w) {
             const cv::Mat cross = cv::imread(kCrossPng, cv::IMREAD_COLOR);
             cv::imwrite(w.path("cross.bmp"), cross);
             return std::vector<std::string>{w.path("cross.bmp"), kCrossObj, "--embed-image"};
         },
         1, "cross.bmp", {"--embed-image stores PNG or JPEG images only", "this one is BMP"}},
        {"image_without_corners",
         [](const Workspace& w) {
             cv::imwrite(w.path("flat.png"), cv::Mat(64, 64, CV_8UC3, cv::Scalar(90, 90, 90)));
             return std::vector<std::string>{w.path("flat.png"), kCrossObj};
         },
         1, "flat.png", {"found 0 corner(s)", "at least 2 distinct corners"}},
        // --- the corners file ---
        {"corners_missing", [](const Workspace& w) { return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.path("none.json")}; },
         1, "none.json", {"cannot open the corners file"}},
        {"corners_not_json",
         [](const Workspace& w) { return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{[")}; }, 1,
         "c.json", {"not valid JSON"}},
        {"corners_no_list",
         [](const Workspace& w) { return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"points\": []}")}; },
         1, "c.json", {"expected {\"corners\": [[x, y], ...]}"}},
        {"corners_entry_not_a_pair",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"corners\": [[1, 2], [3]]}")};
         },
         1, "c.json", {"corner 1 is not a pair of numbers"}},
        {"corners_outside_the_image",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"corners\": [[1, 2], [300, 4]]}")};
         },
         1, "c.json", {"corner 1 lies outside the 256x256 image"}},
        {"corners_fewer_than_two",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"corners\": [[5, 5]]}")};
         },
         1, "c.json", {"found 1 corner(s); at least 2"}},
        {"corners_all_coincide",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", "{\"corners\": [[5, 5], [5, 5]]}")};
         },
         1, "c.json", {"degenerate problem", "fewer than 2 distinct corners"}},
        {"corners_more_than_the_format_holds",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", corners_json(65537))};
         },
         1, "c.json", {"65537 corners, more than the 65536 a .seam file holds"}},
        // 2,000 corners: a 31 MiB corner-distance table twice, above a 16 MiB limit: refused before it is made.
        // One thread, so that the fan buffers in the message (one set a thread) do not follow the machine.
        {"corners_tables_above_the_limit",
         [](const Workspace& w) {
             return std::vector<std::string>{kCrossPng, kCrossObj, "--corners", w.write("c.json", corners_json(2000)),
                                             "--max-table-memory", "16", "--threads", "1"};
         },
         1, "c.json",
         {"2000 corners for 24 vertices", "the 2000 x 2000 corner-distance table x2 (61.1 MiB)", "the gain tables (294.1 KiB)",
          "(x2: --up auto tries two view axes at a time)", "need 67.1 MiB", "above the limit of 16.0 MiB", "--max-table-memory",
          "fewer corners (--max-corners) lowers the largest part"},
         100 * 1024},
        // Small parts in KiB, not rounded up to a MiB each; the advice follows the largest part.
        {"coverage_grid_above_the_limit",
         [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--max-table-memory", "1", "--threads", "1"}; },
         1, "cross.png",
         {"the 12 x 12 corner-distance table x2 (2.3 KiB)", "the gain tables (22.3 KiB)", "the coverage grid (5.8 MiB)",
          "need 5.8 MiB", "above the limit of 1.0 MiB", "a smaller --coverage-size lowers the largest part"}},
        // --- the command line ---
        {"usage_max_image_pixels_zero", [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--max-image-pixels", "0"}; },
         2, "", {"--max-image-pixels"}},
        {"usage_max_table_memory_zero", [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--max-table-memory", "0"}; },
         2, "", {"--max-table-memory"}},
        {"usage_unknown_option", [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj, "--no-such-option"}; }, 2, "",
         {"no-such-option"}},
        {"usage_missing_mesh", [](const Workspace&) { return std::vector<std::string>{kCrossPng}; }, 2, "", {"mesh"}},
        // --- the outputs ---
        {"output_folder_missing", [](const Workspace&) { return std::vector<std::string>{kCrossPng, kCrossObj}; }, 3,
         "no/such/dir/out.seam", {"cannot create a file next to it"}, 0, "no/such/dir/out.seam"},
    };
    return cases;
}

// gtest prints the case by its name.
void PrintTo(const BadInput& c, std::ostream* out) { *out << c.name; }

class BakeBadInput : public ::testing::TestWithParam<BadInput> {
protected:
    void SetUp() override {
        work_.dir = seamless::testing::fresh_test_dir("bad_input_" + GetParam().name);
    }
    void TearDown() override { fs::remove_all(work_.dir); }
    Workspace work_;
};

TEST_P(BakeBadInput, ExitCodeMessageAndNoOutput) {
    const BadInput& c = GetParam();
    const std::vector<std::string> inputs = c.arguments(work_);
    const std::string out = work_.path(c.output), report = work_.path("out.json");
    const bool folder_exists = fs::is_directory(fs::path(out).parent_path());
    for (bool existing : {false, true}) {
        if (existing && !folder_exists) continue;
        fs::remove(out);
        if (existing) work_.write("out.seam", "keep me");
        std::vector<std::string> args = inputs;
        for (const char* a : {"-o", out.c_str(), "--report", report.c_str(), "-q"}) args.push_back(a);
        const auto run = seamless::testing::run_child(SEAMLESS_BAKE_EXE, args, work_.path("stderr.txt"));
        EXPECT_EQ(run.exit_code, c.exit_code) << run.err;
        EXPECT_EQ(run.err.rfind("seamless-bake: ", 0), 0u) << "the baker speaks first (no decoder's line): " << run.err;
        EXPECT_NE(run.err.find(c.file), std::string::npos) << "the message names the file: " << run.err;
        for (const std::string& m : c.messages) EXPECT_NE(run.err.find(m), std::string::npos) << m << "\n" << run.err;
        if (c.max_peak_rss_kib > 0 && !seamless::testing::kUnderAddressSanitizer) {
            EXPECT_LT(run.peak_rss_kib, c.max_peak_rss_kib) << "peak memory, KiB";
        }
        EXPECT_FALSE(fs::exists(report));
        if (existing) {
            std::ifstream in(out);
            EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me");
        } else {
            EXPECT_FALSE(fs::exists(out));
        }
        for (const auto& entry : fs::directory_iterator(work_.dir))
            EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
    }
}

INSTANTIATE_TEST_SUITE_P(Bake, BakeBadInput, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

}  // namespace
