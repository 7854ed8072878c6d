// The baker's limits on their own: the image header reader against what OpenCV decodes, the memory
// prediction against the measured peak of real bakes, and the exit code of every kind of failure.
#include "bake/memory_budget.h"
#include "bake_process.h"
#include "cli/exit_codes.h"
#include "gltf_builder.h"
#include "io/image_header.h"
#include "io/input_error.h"
#include "test_dir.h"
#include "vap/gain_table.h"
#include "vap/instance.h"
#include "vap/pair_bins.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace seamless::bake;

namespace {

const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";

class LimitsTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = seamless::testing::fresh_test_dir(std::string("limits_") +
                                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // The report's predicted peak (out.json) is at least the measured one and at most `slack` times it.
    void expect_prediction_bounds(const std::string& name, long peak_rss_kib, double slack) const {
        std::ifstream report(path("out.json"));
        const double predicted = nlohmann::json::parse(report)["memory"]["predicted_peak_bytes"].get<double>();
        const double measured = static_cast<double>(peak_rss_kib) * 1024;
        std::printf("%s: predicted %.1f MB, measured %.1f MB\n", name.c_str(), predicted / 1e6, measured / 1e6);
        EXPECT_GE(predicted, measured) << name << ": predicted " << predicted / 1e6 << " MB, measured " << measured / 1e6;
        EXPECT_LE(predicted, slack * measured) << name << ": predicted " << predicted / 1e6 << " MB, measured " << measured / 1e6;
    }
    fs::path dir_;
};

// Every accepted format, written by OpenCV at odd sizes and depths: the header gives the size OpenCV decodes.
TEST_F(LimitsTest, HeaderSizeIsTheDecodedSizeForEveryAcceptedFormat) {
    struct Format {
        std::string extension;
        ImageFormat format;
        int type;
    };
    const std::vector<Format> formats = {
        {".png", ImageFormat::Png, CV_8UC4},   {".png", ImageFormat::Png, CV_16UC1}, {".jpg", ImageFormat::Jpeg, CV_8UC3},
        {".bmp", ImageFormat::Bmp, CV_8UC3},   {".bmp", ImageFormat::Bmp, CV_8UC1},  {".webp", ImageFormat::WebP, CV_8UC3},
        {".webp", ImageFormat::WebP, CV_8UC4}, {".ppm", ImageFormat::Pnm, CV_8UC3},  {".pgm", ImageFormat::Pnm, CV_16UC1},
        {".pbm", ImageFormat::Pnm, CV_8UC1},
    };
    std::mt19937 random(5);
    for (const Format& f : formats) {
        for (const cv::Size size : {cv::Size(1, 1), cv::Size(37, 23), cv::Size(300, 7)}) {
            cv::Mat image(size, f.type);
            cv::randu(image, 0, f.type == CV_16UC1 ? 65535 : 255);
            std::vector<int> params;
            if (f.extension == ".webp" && f.type == CV_8UC4) params = {cv::IMWRITE_WEBP_QUALITY, 101};  // lossless: VP8L
            std::vector<uint8_t> bytes;
            ASSERT_TRUE(cv::imencode(f.extension, image, bytes, params)) << f.extension;
            ImageHeader header;
            std::string problem;
            ASSERT_TRUE(read_image_header(bytes.data(), bytes.size(), &header, &problem)) << f.extension << ": " << problem;
            EXPECT_EQ(header.format, f.format) << f.extension;
            const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
            EXPECT_EQ(header.width, static_cast<uint64_t>(decoded.cols)) << f.extension << " " << size;
            EXPECT_EQ(header.height, static_cast<uint64_t>(decoded.rows)) << f.extension << " " << size;
            EXPECT_EQ(header.width, static_cast<uint64_t>(size.width));
            // Every prefix shorter than the header is refused (no read past the end: the ASan build checks).
            for (size_t cut = 0; cut < std::min<size_t>(bytes.size(), 32); ++cut) {
                std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + cut);
                ImageHeader partial;
                if (read_image_header(prefix.data(), prefix.size(), &partial, &problem)) {
                    EXPECT_EQ(partial.width, header.width) << f.extension << " cut at " << cut;
                    EXPECT_EQ(partial.height, header.height) << f.extension << " cut at " << cut;
                }
            }
        }
    }
}

TEST_F(LimitsTest, BigEndianAndLargeSidesReadExactly) {
    // PNG IHDR of 70000 x 3: the full 32-bit big-endian fields.
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                0,    1,   0x11, 0x70, 0, 0, 0, 3, 8, 6, 0, 0, 0, 0, 0, 0, 0};
    ImageHeader header;
    std::string problem;
    ASSERT_TRUE(read_image_header(png.data(), png.size(), &header, &problem)) << problem;
    EXPECT_EQ(header.width, 70000u);
    EXPECT_EQ(header.height, 3u);
    EXPECT_EQ(header.pixels(), 210000u);
    // A JPEG whose frame header follows an APP0 segment and fill bytes.
    std::vector<uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xE0, 0, 4, 'x', 'y', 0xFF, 0xFF, 0xC2, 0, 11, 8, 0x01, 0x02, 0x03, 0x04, 1};
    ASSERT_TRUE(read_image_header(jpeg.data(), jpeg.size(), &header, &problem)) << problem;
    EXPECT_EQ(header.format, ImageFormat::Jpeg);
    EXPECT_EQ(header.height, 0x0102u);
    EXPECT_EQ(header.width, 0x0304u);
    // A PNM with comments between the numbers.
    const std::string pnm = "P6\n# made by hand\n 640 # width\n480\n255\n";
    ASSERT_TRUE(read_image_header(reinterpret_cast<const uint8_t*>(pnm.data()), pnm.size(), &header, &problem)) << problem;
    EXPECT_EQ(header.width, 640u);
    EXPECT_EQ(header.height, 480u);
}

// The prediction (the report's predicted_peak_bytes, the bake's own use of predict_bake_memory) is an upper
// bound of the measured peak, and not a loose one: within a factor 1.7, on cases where each part dominates in
// turn (the gain tables' cases come nearest it: the model counts a scan's gathered moves for every entry, as
// the bakes of 30k-vertex public meshes nearly reach, and these small cases gather few). The three large-image cases are issue 28's (8192² images went to 2.0 and 2.6 GB, predicted 1.6 GB):
// Shi-Tomasi on a photograph-like texture, a noise image of a colour region a pixel (auto's segmentation, then
// Shi-Tomasi), a flat drawing saved as JPEG (its mean-shift copy), here at 2048² to 3000².
TEST_F(LimitsTest, PredictedPeakBoundsTheMeasuredPeak) {
#ifdef SEAMLESS_UNDER_ASAN
    GTEST_SKIP() << "the prediction is for the release build; AddressSanitizer's shadow memory and quarantine add to it";
#endif
    enum class Image { Cross, DrawnCross, Texture, Noise, JpegCross };
    struct Case {
        std::string name;
        int vertices, corners;
        Image image;
        int image_side;
        std::string algorithm;
        std::vector<std::string> options;
    };
    const std::vector<Case> cases = {
        {"corner_table", 24, 2000, Image::Cross, 256, "greedy", {}},      // 32 MB corner-distance table, twice while --up auto tries
        {"gain_table", 8000, 200, Image::Cross, 256, "ls-best", {}},      // 53 MB of gain tables over the full neighbourhood
        {"candidate_lists", 12000, 3000, Image::Cross, 256, "ls-best", {}},  // candidate lists and their gain tables
        {"image", 24, 0, Image::DrawnCross, 3000, "greedy", {}},          // 9 megapixels decoded and searched for corners
#if SEAMLESS_HAVE_PREVIEW
        {"preview", 24, 0, Image::Cross, 256, "greedy", {"--preview-frames", "16", "--preview-size", "512"}},  // a GL context, 16 frames of 512^2
#endif
        {"shi_tomasi", 24, 0, Image::Texture, 3000, "greedy", {"--detector", "shi-tomasi", "--max-corners", "2000"}},
        {"colour_regions", 24, 0, Image::Noise, 2048, "greedy", {"--max-corners", "2000"}},
        {"jpeg", 24, 0, Image::JpegCross, 3000, "greedy", {}},
    };
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(0, 1);
    for (const Case& c : cases) {
        std::string image = kCrossPng;
        const int side = c.image_side;
        if (c.image == Image::DrawnCross || c.image == Image::JpegCross) {
            cv::Mat drawn(side, side, CV_8UC4, cv::Scalar(255, 255, 255, 0));
            drawn(cv::Rect(side / 3, side / 8, side / 3, side * 3 / 4)).setTo(cv::Scalar(20, 80, 200, 255));
            drawn(cv::Rect(side / 8, side / 3, side * 3 / 4, side / 3)).setTo(cv::Scalar(20, 80, 200, 255));
            if (c.image == Image::JpegCross) cv::cvtColor(drawn, drawn, cv::COLOR_BGRA2BGR);
            image = path(c.name + (c.image == Image::JpegCross ? ".jpg" : ".png"));
            ASSERT_TRUE(cv::imwrite(image, drawn));
        } else if (c.image == Image::Texture) {  // smooth, like a photograph: bicubic from 64 x 64 random colours
            cv::Mat coarse(side / 64, side / 64, CV_8UC3), texture;
            cv::randu(coarse, 0, 256);
            cv::resize(coarse, texture, cv::Size(side, side), 0, 0, cv::INTER_CUBIC);
            image = path(c.name + ".png");
            ASSERT_TRUE(cv::imwrite(image, texture));
        } else if (c.image == Image::Noise) {
            cv::Mat noise(side, side, CV_8UC3);
            cv::randu(noise, 0, 256);
            image = path(c.name + ".png");
            ASSERT_TRUE(cv::imwrite(image, noise));
        }
        std::ofstream obj(path(c.name + ".obj"));
        for (int i = 0; i < c.vertices; ++i) obj << "v " << unit(random) << " " << unit(random) << " " << 0.2 * unit(random) << "\n";
        obj << "f 1 2 3\n";
        obj.close();
        std::vector<std::string> args = {image, path(c.name + ".obj"), "-o", path("out.seam"), "--report", path("out.json"), "-q",
                                         "--algo", c.algorithm, "--max-iterations", "3"};
        args.insert(args.end(), c.options.begin(), c.options.end());
        if (c.name == "preview") args.insert(args.end(), {"--preview", path("sheet.png")});
        if (c.corners) {
            std::ofstream json(path(c.name + ".json"));
            json << "{\"corners\": [";
            for (int k = 0; k < c.corners; ++k) json << (k ? ", [" : "[") << unit(random) * 255 << ", " << unit(random) * 255 << "]";
            json << "]}";
            json.close();
            args.push_back("--corners");
            args.push_back(path(c.name + ".json"));
        }
        const auto run = seamless::testing::run_child(SEAMLESS_BAKE_EXE, args, path("stderr.txt"));
        ASSERT_EQ(run.exit_code, 0) << c.name << ": " << run.err;
        expect_prediction_bounds(c.name, run.peak_rss_kib, 1.7);
    }
}

// The glTF loader's part of the prediction (memory_budget.h, gltf_load_bytes) bounds its peak: files
// where each of its parts dominates in turn, the loader's peak far above the rest of the bake (before
// it was counted, 1,000,000 empty nodes peaked at 616 MiB with 91 MiB predicted, 200,000 named nodes at
// 332 MiB with 177 MiB).
TEST_F(LimitsTest, PredictedPeakBoundsTheGltfLoadersPeak) {
#ifdef SEAMLESS_UNDER_ASAN
    GTEST_SKIP() << "the prediction is for the release build; AddressSanitizer's shadow memory and quarantine add to it";
#endif
    using seamless::testing::GltfBuilder;
    const auto triangle = [] {
        GltfBuilder b;
        b.scene({b.node(b.mesh(b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0}), -1))});
        return b;
    };
    struct Case {
        std::string name, file;
    };
    std::vector<Case> cases;
    {  // tinygltf's structs: 1,000,000 empty nodes (3 MB)
        GltfBuilder b = triangle();
        for (int k = 0; k < 1000000; ++k) b.doc["nodes"].push_back(nlohmann::json::object());
        b.write(path("empty_nodes.glb"), seamless::testing::GltfStorage::Glb);
        cases.push_back({"empty_nodes", path("empty_nodes.glb")});
    }
    {  // JSON values and members: 200,000 nodes with a name and a matrix (17.6 MB)
        GltfBuilder b = triangle();
        for (int k = 0; k < 200000; ++k)
            b.doc["nodes"].push_back({{"name", "node_" + std::to_string(k)}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}});
        b.write(path("named_nodes.gltf"), seamless::testing::GltfStorage::DataUri);
        cases.push_back({"named_nodes", path("named_nodes.gltf")});
    }
    {  // object members in extras (dropped before tinygltf, held by the first parse): 1,000,000 of them
        GltfBuilder b = triangle();
        nlohmann::json extras = nlohmann::json::object();
        for (int k = 0; k < 1000000; ++k) extras["k" + std::to_string(k)] = k;
        b.doc["nodes"][0]["extras"] = extras;
        b.write(path("members.gltf"), seamless::testing::GltfStorage::DataUri);
        cases.push_back({"members", path("members.gltf")});
    }
    {  // positions read from an external buffer: 3,999,999 of them (48 MB), all but three welded
        std::vector<float> xyz(3 * 3999999, 0.0f);
        xyz[3] = 1, xyz[7] = 1;
        GltfBuilder b;
        b.scene({b.node(b.mesh(b.positions(xyz), -1))});
        b.write(path("positions.gltf"), seamless::testing::GltfStorage::ExternalBin);
        cases.push_back({"positions", path("positions.gltf")});
    }
    // A child's ru_maxrss starts from this process' resident size at the fork: what making the files
    // took goes back to the system first.
    malloc_trim(0);
    for (const Case& c : cases) {
        const auto run = seamless::testing::run_child(
            SEAMLESS_BAKE_EXE, {kCrossPng, c.file, "-o", path("out.seam"), "--report", path("out.json"), "-q", "--algo", "greedy", "--view", "front"},
            path("stderr.txt"));
        ASSERT_EQ(run.exit_code, 0) << c.name << ": " << run.err;
        expect_prediction_bounds(c.name, run.peak_rss_kib, 2.0);
    }
}

// Limits that admit more than the machine has: the allocation fails for real and the bake says so with
// its own exit code, writing nothing. Here a 36-megapixel image (under the 64 Mi pixel limit) in 1 GiB of
// address space: its image phase needs about 2.6 GB.
TEST_F(LimitsTest, RealOutOfMemoryIsExitCodeFive) {
#ifdef SEAMLESS_UNDER_ASAN
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space; RLIMIT_AS cannot be used under it";
#else
    const int side = 6000;
    cv::Mat drawn(side, side, CV_8UC3, cv::Scalar(255, 255, 255));
    drawn(cv::Rect(side / 3, side / 8, side / 3, side * 3 / 4)).setTo(cv::Scalar(20, 80, 200));
    ASSERT_TRUE(cv::imwrite(path("big.png"), drawn));
    std::ofstream obj(path("m.obj"));
    obj << "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n";
    obj.close();
    seamless::testing::ChildOptions options;
    options.address_space_limit = 640ull << 20;  // the bake of this image needs about 0.9 GiB of address space
    const auto run = seamless::testing::run_child(SEAMLESS_BAKE_EXE, {path("big.png"), path("m.obj"), "-o", path("o.seam"), "-q"},
                                                  path("stderr.txt"), options);
    EXPECT_EQ(run.exit_code, kExitOutOfMemory) << run.err;
    EXPECT_NE(run.err.find("seamless-bake: out of memory"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(path("o.seam")));
#endif
}

TEST(MemoryBudget, TablesAreExactAndSaturate) {
    BakeSize size;
    size.vertices = 1000;
    size.corners = 300;
    size.gain_table = true;
    const MemoryBudget budget = predict_bake_memory(size);  // the thesis' full neighbourhood, no fidelity
    EXPECT_EQ(budget.corner_pairs, 300u * 300u * 8u);
    EXPECT_EQ(budget.candidate_lists, 0u);
    EXPECT_EQ(budget.gain_table, 1000u * 300u * 16u + 1000u * 48u);
    EXPECT_EQ(budget.solver_tables(), 300u * 300u * 8u + 1000u * 300u * 16u + 1000u * 48u);
    // Candidate lists and the fidelity term: m k of everything, the corner table only up to 2,048 corners;
    // per thread the build's by-corner runs ((n + 1)(k + 1) doubles, at most 2^18) and 8 prepared fans.
    BakeSize lists = size;
    lists.corners = 5000;
    lists.candidates = 16;
    lists.fidelity = true;
    lists.grid_pixels = 512 * 384;
    lists.instances = 2;
    lists.threads = 2;
    const MemoryBudget listed = predict_bake_memory(lists);
    EXPECT_EQ(listed.corner_pairs, 0u);
    EXPECT_EQ(listed.candidate_lists, 1000u * 16u * 4u);
    EXPECT_EQ(listed.gain_table, 1000u * 16u * (16u + 73u) + 1000u * (48u + 120u) + 2u * 5001u * 17u * 8u);
    EXPECT_EQ(listed.coverage, 512u * 384u * (28u + 2u * 64u));
    EXPECT_EQ(listed.solver_tables(), 2 * listed.candidate_lists + listed.gain_table + listed.coverage);
    lists.corners = 60000;  // the runs stop at 2^18 doubles a thread
    EXPECT_EQ(predict_bake_memory(lists).gain_table, 1000u * 16u * (16u + 73u) + 1000u * (48u + 120u) + 2u * (1u << 18) * 8u);
    size.gain_table = false;
    EXPECT_EQ(predict_bake_memory(size).gain_table, 0u);
    size.image_pixels = ~0ull;  // a header's 2^32 x 2^32 does not wrap around
    EXPECT_EQ(predict_bake_memory(size).peak(), ~0ull);
    // Below 2,000 vertices no multilevel start; from there its coarser levels (a quarter each, down to the
    // first below 2,000): each level's corner table and candidate lists, and the largest level's gain table.
    EXPECT_EQ(budget.multilevel, 0u);
    BakeSize levels = lists;
    levels.vertices = 40000;  // levels of 10,000, 2,500 and 625 vertices
    levels.corners = 300;
    const MemoryBudget leveled = predict_bake_memory(levels);
    EXPECT_EQ(leveled.multilevel, 3u * 300u * 300u * 8u + (10000u + 2500u + 625u) * 16u * 4u +
                                      10000u * 16u * (16u + 73u) + 10000u * (48u + 120u) + 2u * 301u * 17u * 8u);
    EXPECT_EQ(leveled.solver_tables(), 2 * (leveled.corner_pairs + leveled.candidate_lists) + leveled.gain_table +
                                           leveled.multilevel + leveled.coverage);
    // The limit: 256 MiB of gain tables over the full neighbourhood, and its multilevel start (levels of
    // 16,384, 4,096 and 1,024 vertices), admit 65,536 vertices of 256 corners (16 B a pair, 48 B a row, and
    // at both sizes the build bins its pairs: one thread's bins and buffers), not one more.
    MemoryLimits limits;
    BakeSize big;
    big.vertices = 65536;
    big.corners = 256;
    big.gain_table = true;
    const uint64_t corner_table = 256u * 256u * 8u;
    ASSERT_TRUE(seamless::vap::PairBins::pays(256, 256, 16383));
    const uint64_t bins = seamless::vap::PairBins::bytes(256, 256) + seamless::vap::kGainTableBinnedBlock * 2 * 8 + (256 + 256) * 8;
    limits.max_table_bytes = 65536ull * (256u * 16u + 48u) + bins + corner_table + 3 * corner_table + 16384ull * (256u * 16u + 48u) + bins;
    EXPECT_NO_THROW(check_solver_tables(predict_bake_memory(big), big, limits, "c.json"));
    big.vertices = 65537;
    EXPECT_THROW(check_solver_tables(predict_bake_memory(big), big, limits, "c.json"), InputError);
}

TEST(ExitCodes, EveryKindOfFailureHasItsCode) {
    std::string message;
    EXPECT_EQ(exit_code_for_exception(std::make_exception_ptr(InputError("a.obj", "bad")), &message), kExitBadInput);
    EXPECT_EQ(message, "a.obj: bad");
    EXPECT_EQ(exit_code_for_exception(std::make_exception_ptr(OutputError("o.seam", "full")), &message), kExitOutputFailed);
    EXPECT_EQ(message, "o.seam: full");
    EXPECT_EQ(exit_code_for_exception(std::make_exception_ptr(std::bad_alloc()), &message), kExitOutOfMemory);
    EXPECT_NE(message.find("out of memory"), std::string::npos);
    for (const std::exception_ptr& bug : {std::make_exception_ptr(std::logic_error("two SOF")),
                                          std::make_exception_ptr(std::length_error("vector")),
                                          std::make_exception_ptr(std::invalid_argument("unknown algorithm"))}) {
        EXPECT_EQ(exit_code_for_exception(bug, &message), kExitInternalError);
        EXPECT_EQ(message.rfind("internal error: ", 0), 0u) << message;
        EXPECT_NE(message.find("please report it"), std::string::npos) << message;
    }
    EXPECT_EQ(exit_code_for_exception(std::make_exception_ptr(42), &message), kExitInternalError);
    EXPECT_NE(message.find("please report it"), std::string::npos);
}

// A machine that cannot give what the limits allow: a real std::bad_alloc (the address space capped at
// 1 GiB, a 3.2 GB table allowed), exit 5 and its message, no output.
// A real out-of-memory bake (exit 5) is no longer reachable from a corners file: above 2,048 corners the
// solver keeps no n x n table and its tables are m x k (docs/vap.md, "Candidate lists"). The mapping of
// std::bad_alloc to exit 5 is tested in ExitCodes.EveryKindOfFailureHasItsCode.

}  // namespace
