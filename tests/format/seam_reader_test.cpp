// Tests of the .seam format: the writer (offline_tool/src/io/seam_writer.cpp) and the reader
// (runtime/src/seam_reader.cpp) against docs/format.md, "Layout" and "Validation".
#include "io/seam_writer.h"
#include "seam_samples.h"
#include "seamless/seam_format.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using seamless::bake::encode_seam;
using seamless::bake::SeamContents;

namespace {

SeamContents sample_contents() { return seamless::testing::quad_contents(); }

uint32_t get_u32(const std::vector<uint8_t>& b, size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}
void put_u32(std::vector<uint8_t>& b, size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); }

// Recomputes the checksum after a test tampered with the bytes, so that the check under test is reached.
void reseal(std::vector<uint8_t>& b) {
    uint32_t crc = seam_crc32(0, b.data(), SEAM_OFFSET_CHECKSUM);
    crc = seam_crc32(crc, b.data() + SEAM_HEADER_SIZE, b.size() - SEAM_HEADER_SIZE);
    put_u32(b, SEAM_OFFSET_CHECKSUM, crc);
}

// Offset of the 8-byte header of the section with `tag`; the payload follows it. Aborts when absent (a
// broken test, not a failing one).
size_t section_header(const std::vector<uint8_t>& b, uint32_t tag) {
    size_t at = SEAM_HEADER_SIZE;
    while (at + 8 <= b.size()) {
        const uint32_t size = get_u32(b, at + 4);
        if (get_u32(b, at) == tag) return at;
        at += 8 + ((size + 3u) & ~3u);
    }
    std::abort();
}
size_t find_section(const std::vector<uint8_t>& b, uint32_t tag) { return section_header(b, tag) + 8; }

seam_result load(const std::vector<uint8_t>& bytes, std::string* message = nullptr) {
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    const seam_result r = seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d);
    if (r == SEAM_OK) {
        EXPECT_NE(asset, nullptr);
    } else {
        EXPECT_EQ(asset, nullptr);
        EXPECT_GT(std::strlen(d.message), 0u) << "every failure has a message";
    }
    if (message) *message = d.message;
    seam_asset_free(asset);
    return r;
}

TEST(SeamFormat, RoundTripKeepsEveryField) {
    const SeamContents c = sample_contents();
    const std::vector<uint8_t> bytes = encode_seam(c);
    ASSERT_EQ(bytes.size() % 4, 0u);
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
    seam_info info;
    seam_asset_get_info(asset, &info);
    EXPECT_EQ(info.vertex_count, 4u);
    EXPECT_EQ(info.triangle_count, 2u);
    EXPECT_EQ(info.corner_count, 3u);
    EXPECT_EQ(info.version_major, 1);
    EXPECT_EQ(info.image_width, 64u);
    EXPECT_DOUBLE_EQ(info.objective, 0.25);
    EXPECT_DOUBLE_EQ(info.f1, 1.5);
    EXPECT_DOUBLE_EQ(info.f2, 0.75);
    EXPECT_EQ(info.seed, 42u);
    EXPECT_STREQ(info.algorithm, "ls-best");
    EXPECT_STREQ(info.tool_version, "0.1.0");
    EXPECT_FALSE(info.quantized);
    EXPECT_FALSE(info.has_image);
    EXPECT_TRUE(info.flip_y);
    for (size_t i = 0; i < 12; ++i) {
        EXPECT_EQ(seam_asset_flat_positions(asset)[i], c.flat[i]);
        EXPECT_EQ(seam_asset_target_positions(asset)[i], c.target[i]);
    }
    for (size_t i = 0; i < 6; ++i) EXPECT_EQ(seam_asset_indices(asset)[i], c.indices[i]);
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(seam_asset_assignment(asset)[i], c.assignment[i]);
    for (size_t i = 0; i < 6; ++i) EXPECT_EQ(seam_asset_corners(asset)[i], c.corners[i]);
    EXPECT_EQ(seam_asset_stagger_keys(asset), nullptr);
    EXPECT_EQ(info.bounds_max[2], 0.5f);
    seam_asset_free(asset);
}

TEST(SeamFormat, QuantisedPositionsStayWithinHalfAStep) {
    SeamContents c = sample_contents();
    c.quantize = true;
    const std::vector<uint8_t> bytes = encode_seam(c);
    EXPECT_LT(bytes.size(), encode_seam(sample_contents()).size());
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
    seam_info info;
    seam_asset_get_info(asset, &info);
    EXPECT_TRUE(info.quantized);
    const float extent[3] = {1, 1, 0.5f};
    for (size_t i = 0; i < 12; ++i) {
        const float tolerance = extent[i % 3] / 65535.0f;
        EXPECT_NEAR(seam_asset_flat_positions(asset)[i], c.flat[i], tolerance);
        EXPECT_NEAR(seam_asset_target_positions(asset)[i], c.target[i], tolerance);
    }
    seam_asset_free(asset);
}

TEST(SeamFormat, ImageAndStaggerSectionsRoundTrip) {
    SeamContents c = sample_contents();
    c.image = {0x89, 'P', 'N', 'G', 1, 2, 3};
    c.stagger = {0, 0.5f, 1, 0.25f};
    const std::vector<uint8_t> bytes = encode_seam(c);
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, nullptr), SEAM_OK);
    size_t size = 0;
    const void* image = seam_asset_image(asset, &size);
    ASSERT_EQ(size, c.image.size());
    EXPECT_EQ(std::memcmp(image, c.image.data(), size), 0);
    ASSERT_NE(seam_asset_stagger_keys(asset), nullptr);
    EXPECT_EQ(seam_asset_stagger_keys(asset)[1], 0.5f);
    seam_asset_free(asset);
}

TEST(SeamFormat, BorrowPointsIntoTheCallersBuffer) {
    const std::vector<uint8_t> bytes = encode_seam(sample_contents());  // vector storage is 16-aligned
    seam_load_options options = {};
    options.flags = SEAM_LOAD_BORROW;
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), &options, &asset, nullptr), SEAM_OK);
    const uint8_t* flat = reinterpret_cast<const uint8_t*>(seam_asset_flat_positions(asset));
    EXPECT_GE(flat, bytes.data());
    EXPECT_LT(flat, bytes.data() + bytes.size());
    seam_info info;
    seam_asset_get_info(asset, &info);
    EXPECT_TRUE(info.borrowed);
    seam_asset_free(asset);
}

TEST(SeamFormat, CallerAllocatorIsUsedForEveryAllocation) {
    struct Counter {
        int live = 0, total = 0;
    } counter;
    seam_allocator allocator;
    allocator.user = &counter;
    allocator.alloc = [](void* user, size_t size) -> void* {
        auto* c = static_cast<Counter*>(user);
        ++c->live;
        ++c->total;
        return std::malloc(size);
    };
    allocator.free = [](void* user, void* p) {
        --static_cast<Counter*>(user)->live;
        std::free(p);
    };
    seam_load_options options = {};
    options.allocator = &allocator;
    SeamContents c = sample_contents();
    c.quantize = true;
    const std::vector<uint8_t> bytes = encode_seam(c);
    seam_asset* asset = nullptr;
    ASSERT_EQ(seam_asset_load_memory(bytes.data(), bytes.size(), &options, &asset, nullptr), SEAM_OK);
    EXPECT_GE(counter.total, 3);  // asset, file copy, dequantised positions
    seam_asset_free(asset);
    EXPECT_EQ(counter.live, 0);
}

// Every proper prefix of a valid file is refused, never read past (ASan builds check the "never").
TEST(SeamFormat, EveryTruncationIsRefused) {
    SeamContents c = sample_contents();
    c.image = {1, 2, 3, 4, 5};
    const std::vector<uint8_t> bytes = encode_seam(c);
    for (size_t length = 0; length < bytes.size(); ++length) {
        std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + static_cast<long>(length));
        prefix.shrink_to_fit();
        seam_asset* asset = nullptr;
        const seam_result r = seam_asset_load_memory(prefix.empty() ? bytes.data() : prefix.data(), length, nullptr, &asset, nullptr);
        EXPECT_NE(r, SEAM_OK) << "prefix of " << length << " bytes";
        EXPECT_EQ(asset, nullptr);
        if (length < SEAM_HEADER_SIZE) {
            EXPECT_EQ(r, SEAM_ERROR_TRUNCATED);
        }
    }
}

TEST(SeamFormat, TrailingBytesAreRefused) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    bytes.push_back(0);
    EXPECT_EQ(load(bytes), SEAM_ERROR_MALFORMED);
}

TEST(SeamFormat, EverySingleBitFlipIsDetected) {
    const std::vector<uint8_t> bytes = encode_seam(sample_contents());
    for (size_t at = 0; at < bytes.size(); ++at) {
        std::vector<uint8_t> damaged = bytes;
        damaged[at] ^= 0x10;
        EXPECT_NE(load(damaged), SEAM_OK) << "flip at byte " << at;
    }
}

TEST(SeamFormat, BadMagicAndVersion) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    std::vector<uint8_t> magic = bytes;
    magic[0] = 'X';
    EXPECT_EQ(load(magic), SEAM_ERROR_BAD_MAGIC);
    std::vector<uint8_t> version = bytes;
    version[SEAM_OFFSET_VERSION_MAJOR] = 2;
    reseal(version);
    std::string message;
    EXPECT_EQ(load(version, &message), SEAM_ERROR_UNSUPPORTED_VERSION);
    EXPECT_NE(message.find("2.0"), std::string::npos) << message;
    std::vector<uint8_t> minor = bytes;
    minor[SEAM_OFFSET_VERSION_MINOR] = 7;  // minors only add: still readable
    reseal(minor);
    EXPECT_EQ(load(minor), SEAM_OK);
}

TEST(SeamFormat, ChecksumMismatchIsNamed) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    bytes[bytes.size() - 1] ^= 1;
    std::string message;
    EXPECT_EQ(load(bytes, &message), SEAM_ERROR_CHECKSUM);
    EXPECT_NE(message.find("checksum"), std::string::npos);
}

TEST(SeamFormat, TriangleIndexOutOfRange) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    const size_t tris = find_section(bytes, SEAM_TAG_TRIS);
    put_u32(bytes, tris + 4 * 4, 4);  // vertex_count is 4
    reseal(bytes);
    std::string message;
    EXPECT_EQ(load(bytes, &message), SEAM_ERROR_INDEX_OUT_OF_RANGE);
    EXPECT_NE(message.find("TRIS"), std::string::npos) << message;
}

TEST(SeamFormat, AssignmentIndexOutOfRange) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    const size_t asgn = find_section(bytes, SEAM_TAG_ASGN);
    put_u32(bytes, asgn, 3);  // corner_count is 3
    reseal(bytes);
    EXPECT_EQ(load(bytes), SEAM_ERROR_INDEX_OUT_OF_RANGE);
}

TEST(SeamFormat, NonFinitePositionsAndUvsOutOfRange) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    const size_t flat = find_section(bytes, SEAM_TAG_FLAT);
    const float nan = std::nanf("");
    std::memcpy(bytes.data() + flat + 8, &nan, 4);
    reseal(bytes);
    EXPECT_EQ(load(bytes), SEAM_ERROR_MALFORMED);

    std::vector<uint8_t> uv = encode_seam(sample_contents());
    const size_t uvs = find_section(uv, SEAM_TAG_UV00);
    const float outside = 1.5f;
    std::memcpy(uv.data() + uvs, &outside, 4);
    reseal(uv);
    EXPECT_EQ(load(uv), SEAM_ERROR_MALFORMED);
}

TEST(SeamFormat, CountsBeyondCapsAndSizesThatDisagree) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    std::vector<uint8_t> huge = bytes;
    put_u32(huge, SEAM_OFFSET_VERTEX_COUNT, 0xFFFFFFFFu);
    reseal(huge);
    EXPECT_EQ(load(huge), SEAM_ERROR_LIMIT);
    std::vector<uint8_t> more = bytes;
    put_u32(more, SEAM_OFFSET_VERTEX_COUNT, 5);  // sections still hold 4
    reseal(more);
    EXPECT_EQ(load(more), SEAM_ERROR_MALFORMED);
    std::vector<uint8_t> sections = bytes;
    put_u32(sections, SEAM_OFFSET_SECTION_COUNT, 100);
    reseal(sections);
    EXPECT_EQ(load(sections), SEAM_ERROR_TRUNCATED);
    std::vector<uint8_t> flags = bytes;
    put_u32(flags, SEAM_OFFSET_FLAGS, 1u << 7);
    reseal(flags);
    EXPECT_EQ(load(flags), SEAM_ERROR_MALFORMED);
}

TEST(SeamFormat, MissingAndDuplicateSections) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    std::vector<uint8_t> renamed = bytes;
    put_u32(renamed, section_header(renamed, SEAM_TAG_META), SEAM_FOURCC('X', 'X', 'X', 'X'));  // unknown: skipped, so META is missing
    reseal(renamed);
    EXPECT_EQ(load(renamed), SEAM_ERROR_MISSING_SECTION);
    std::vector<uint8_t> twice = bytes;
    put_u32(twice, section_header(twice, SEAM_TAG_CORN), SEAM_TAG_ASGN);  // a second ASGN
    reseal(twice);
    EXPECT_EQ(load(twice), SEAM_ERROR_MALFORMED);
}

TEST(SeamFormat, UnknownSectionsAreSkipped) {
    std::vector<uint8_t> bytes = encode_seam(sample_contents());
    const uint8_t extra[] = {'Z', 'Z', 'Z', 'Z', 5, 0, 0, 0, 1, 2, 3, 4, 5, 0, 0, 0};
    bytes.insert(bytes.end(), extra, extra + sizeof extra);
    put_u32(bytes, SEAM_OFFSET_FILE_SIZE, static_cast<uint32_t>(bytes.size()));
    put_u32(bytes, SEAM_OFFSET_SECTION_COUNT, get_u32(bytes, SEAM_OFFSET_SECTION_COUNT) + 1);
    reseal(bytes);
    EXPECT_EQ(load(bytes), SEAM_OK);
}

TEST(SeamFormat, LoadFileNamesThePath) {
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_file("/nonexistent/x.seam", nullptr, &asset, &d), SEAM_ERROR_IO);
    EXPECT_NE(std::string(d.message).find("/nonexistent/x.seam"), std::string::npos);
    EXPECT_EQ(asset, nullptr);
    // A directory opens as a stream here but cannot be read: an i/o error naming it (it was "out of memory:
    // cannot allocate 9223372036854775807 bytes", its size read as LONG_MAX).
    const std::string dir = ::testing::TempDir() + "seamless_dir.seam";
    std::filesystem::create_directories(dir);
    EXPECT_EQ(seam_asset_load_file(dir.c_str(), nullptr, &asset, &d), SEAM_ERROR_IO);
    EXPECT_NE(std::string(d.message).find(dir + ": cannot read"), std::string::npos) << d.message;
    EXPECT_EQ(asset, nullptr);
    std::filesystem::remove(dir);
}

// Counts the bytes asked of the allocator hook: what a load reads into memory.
struct CountingAllocator {
    size_t largest = 0;
    static void* alloc(void* user, size_t size) {
        auto* self = static_cast<CountingAllocator*>(user);
        if (size > self->largest) self->largest = size;
        return std::malloc(size);
    }
    static void release(void*, void* p) { std::free(p); }
};

void write_file(const std::string& path, const std::vector<uint8_t>& bytes) {
    FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr) << path;
    ASSERT_EQ(std::fwrite(bytes.data(), 1, bytes.size(), f), bytes.size());
    std::fclose(f);
}

// A FIFO nobody writes to: refused at once as not a regular file (it blocked in fopen forever), as are
// devices; a directory is still "cannot read: Is a directory".
TEST(SeamFormat, LoadFileRefusesAFifoOrADeviceWithoutBlocking) {
    const std::string fifo = ::testing::TempDir() + "seamless_fifo_" + std::to_string(getpid()) + ".seam";
    std::filesystem::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    // If the loader blocked on the FIFO, this alarm would end the test as a failure instead of a hang.
    alarm(20);
    seam_asset* asset = reinterpret_cast<seam_asset*>(1);
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_file(fifo.c_str(), nullptr, &asset, &d), SEAM_ERROR_IO);
    EXPECT_EQ(asset, nullptr);
    EXPECT_EQ(std::string(d.message), fifo + ": not a regular file (a FIFO): seam_asset_load_file reads regular files "
                                             "only (read the bytes and call seam_asset_load_memory)");
    EXPECT_EQ(seam_asset_load_file("/dev/zero", nullptr, &asset, &d), SEAM_ERROR_IO);
    EXPECT_NE(std::string(d.message).find("/dev/zero: not a regular file (a character device)"), std::string::npos)
        << d.message;
    alarm(0);
    std::filesystem::remove(fifo);
}

// A 3 GB file (sparse: no disk) that is a valid .seam with bytes appended, and one of zeros: both refused from
// their first 40 bytes (they were read whole first: 3.1 GB, 12 s); one above 4 GiB from its size alone.
TEST(SeamFormat, LoadFileChecksTheSizeAndTheHeaderBeforeReadingTheRest) {
    const std::string dir = ::testing::TempDir() + "seamless_big_" + std::to_string(getpid());
    std::filesystem::create_directories(dir);
    const std::vector<uint8_t> bytes = encode_seam(sample_contents());
    const std::string appended = dir + "/appended.seam", zeros = dir + "/zeros.seam", huge = dir + "/huge.seam";
    write_file(appended, bytes);
    std::filesystem::resize_file(appended, 3000000000ull);
    write_file(zeros, {});
    std::filesystem::resize_file(zeros, 3000000000ull);
    write_file(huge, bytes);
    std::filesystem::resize_file(huge, 5000000000ull);
    CountingAllocator counter;
    const seam_allocator hooks = {&CountingAllocator::alloc, &CountingAllocator::release, &counter};
    const seam_load_options options = {&hooks, 0};
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_file(appended.c_str(), &options, &asset, &d), SEAM_ERROR_MALFORMED);
    EXPECT_EQ(std::string(d.message), appended + ": header: file_size is " + std::to_string(bytes.size()) +
                                          " bytes but 3000000000 are present (trailing bytes)");
    EXPECT_EQ(seam_asset_load_file(zeros.c_str(), &options, &asset, &d), SEAM_ERROR_BAD_MAGIC);
    EXPECT_EQ(std::string(d.message), zeros + ": header: magic is not \"SEAM\"");
    EXPECT_EQ(seam_asset_load_file(huge.c_str(), &options, &asset, &d), SEAM_ERROR_LIMIT);
    EXPECT_EQ(std::string(d.message), huge + ": 5000000000 bytes, more than the 4294967295 a .seam file can have "
                                             "(its file_size is 32 bits)");
    EXPECT_EQ(asset, nullptr);
    EXPECT_EQ(counter.largest, 0u) << "nothing allocated for the file's bytes";
    // The file as written still loads, through the same allocator.
    std::filesystem::resize_file(appended, bytes.size());
    ASSERT_EQ(seam_asset_load_file(appended.c_str(), &options, &asset, &d), SEAM_OK) << d.message;
    EXPECT_EQ(counter.largest, bytes.size());
    seam_asset_free(asset);
    std::filesystem::remove_all(dir);
}

TEST(SeamFormat, ResultStringsAreDistinct) {
    EXPECT_STREQ(seam_result_string(SEAM_OK), "ok");
    EXPECT_STRNE(seam_result_string(SEAM_ERROR_TRUNCATED), seam_result_string(SEAM_ERROR_MALFORMED));
}

}  // namespace
