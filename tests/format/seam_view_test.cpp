// The view of docs/format.md (format 1.1, section VIEW): the writer (offline_tool/src/io/seam_writer.cpp)
// writes a legacy view in exactly the bytes of 1.0 and any other rotation as 1.1 with VIEW and META's bits
// naming the nearest axis; the reader (runtime/src/seam_reader.cpp) exposes R in seam_info and refuses a
// VIEW that is not a rotation.
#include "io/seam_writer.h"
#include "seam_samples.h"
#include "seamless/seam_format.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using seamless::bake::encode_seam;
using seamless::bake::legacy_axis_of;
using seamless::bake::legacy_view;
using seamless::bake::SeamContents;
using seamless::bake::SeamView;
using seamless::testing::rotation_view;
using Bytes = std::vector<uint8_t>;

uint16_t get_u16(const Bytes& b, size_t at) {
    uint16_t v;
    std::memcpy(&v, b.data() + at, 2);
    return v;
}
uint32_t get_u32(const Bytes& b, size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}
void put_u32(Bytes& b, size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); }

// A file as its header and its sections, to be edited and put back together with file_size,
// section_count and checksum made right.
struct Parts {
    Bytes header;
    std::vector<std::pair<uint32_t, Bytes>> sections;

    explicit Parts(const Bytes& b) : header(b.begin(), b.begin() + SEAM_HEADER_SIZE) {
        for (size_t at = SEAM_HEADER_SIZE; at < b.size();) {
            const uint32_t tag = get_u32(b, at), size = get_u32(b, at + 4);
            sections.emplace_back(tag, Bytes(b.begin() + static_cast<long>(at + 8), b.begin() + static_cast<long>(at + 8 + size)));
            at += 8 + ((size + 3u) & ~3u);
        }
    }
    const Bytes* find(uint32_t tag) const {
        for (const auto& s : sections)
            if (s.first == tag) return &s.second;
        return nullptr;
    }
    Bytes& payload(uint32_t tag) {
        for (auto& s : sections)
            if (s.first == tag) return s.second;
        throw std::logic_error("no such section");
    }
    Bytes join() const {
        Bytes b = header;
        for (const auto& s : sections) {
            b.resize(b.size() + 8);
            put_u32(b, b.size() - 8, s.first);
            put_u32(b, b.size() - 4, static_cast<uint32_t>(s.second.size()));
            b.insert(b.end(), s.second.begin(), s.second.end());
            while (b.size() % 4) b.push_back(0);
        }
        put_u32(b, SEAM_OFFSET_FILE_SIZE, static_cast<uint32_t>(b.size()));
        put_u32(b, SEAM_OFFSET_SECTION_COUNT, static_cast<uint32_t>(sections.size()));
        uint32_t crc = seam_crc32(0, b.data(), SEAM_OFFSET_CHECKSUM);
        crc = seam_crc32(crc, b.data() + SEAM_HEADER_SIZE, b.size() - SEAM_HEADER_SIZE);
        put_u32(b, SEAM_OFFSET_CHECKSUM, crc);
        return b;
    }
};

uint32_t meta_options(const Bytes& file) { return get_u32(*Parts(file).find(SEAM_TAG_META), 56); }

// Loads `bytes`; on SEAM_OK fills *info, else *message.
seam_result load(const Bytes& bytes, seam_info* info, std::string* message = nullptr) {
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    d.message[0] = '\0';
    const seam_result r = seam_asset_load_memory(bytes.data(), bytes.size(), nullptr, &asset, &d);
    EXPECT_EQ(r == SEAM_OK, asset != nullptr);
    if (asset) seam_asset_get_info(asset, info);
    if (message) *message = d.message;
    seam_asset_free(asset);
    return r;
}

SeamContents with_view(const SeamView& view) {
    SeamContents c = seamless::testing::quad_contents();
    c.view = view;
    return c;
}

// An oblique view: R's row 2 (towards the viewer) is (0.479, 0.687, 0.546), nearest to +Y.
const SeamView kOblique = rotation_view(0.9, -0.5, 0.35);

// The bytes the writer made before the view was a rotation (SeamContents::up_axis), for the quad with each
// view axis, as it is and quantised with STAG, IMAG and flip_y off: size and CRC-32 of the whole file.
TEST(SeamView, LegacyViewsWriteTheBytesOfVersionOneZero) {
    struct Golden {
        int axis;
        bool variant;
        size_t size;
        uint32_t crc;
    };
    const Golden golden[] = {{0, false, 384, 0x2dfff20bu}, {0, true, 392, 0x407e669bu}, {1, false, 384, 0x50de783bu},
                             {1, true, 392, 0x1f1fabf5u},  {2, false, 384, 0xcd11fc14u}, {2, true, 392, 0x9cefed10u}};
    for (const Golden& g : golden) {
        SeamContents c = with_view(legacy_view(g.axis));
        if (g.variant) {
            c.quantize = true;
            c.stagger = {0, 0.5f, 1, 0.25f};
            c.image = {0x89, 'P', 'N', 'G', 1, 2, 3};
            c.flip_y = false;
        }
        const Bytes b = encode_seam(c);
        EXPECT_EQ(b.size(), g.size) << "axis " << g.axis << " variant " << g.variant;
        EXPECT_EQ(seam_crc32(0, b.data(), b.size()), g.crc) << "axis " << g.axis << " variant " << g.variant;
        EXPECT_EQ(get_u16(b, SEAM_OFFSET_VERSION_MINOR), 0);
        EXPECT_EQ(Parts(b).find(SEAM_TAG_VIEW), nullptr);
    }
    EXPECT_EQ(encode_seam(seamless::testing::quad_contents()), encode_seam(with_view(legacy_view(2))))
        << "the default view is the identity, Z";
}

TEST(SeamView, LegacyAxisOfNamesExactlyTheThreeLegacyRotations) {
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_EQ(legacy_axis_of(legacy_view(axis)), axis);
        for (int k = 0; k < 9; ++k)
            EXPECT_DOUBLE_EQ(legacy_view(axis)[static_cast<size_t>(k)], seam_legacy_views[axis][k / 3][k % 3]);
        SeamView near = legacy_view(axis);
        near[0] = std::nextafter(near[0], 2.0);  // one ulp off: not exactly legacy
        EXPECT_EQ(legacy_axis_of(near), -1);
    }
    // The legacy rotations as the task states them: Y: view = (x, -z, y); X: view = (y, z, x).
    EXPECT_EQ(legacy_view(1), (SeamView{1, 0, 0, 0, 0, -1, 0, 1, 0}));
    EXPECT_EQ(legacy_view(0), (SeamView{0, 1, 0, 0, 0, 1, 1, 0, 0}));
    EXPECT_EQ(legacy_axis_of(kOblique), -1);
    EXPECT_EQ(legacy_axis_of(rotation_view(0, 0, 1.5707963267948966)), -1) << "a quarter turn of roll is not a legacy view";
}

TEST(SeamView, AnObliqueViewIsVersionOneOneWithView) {
    const Bytes b = encode_seam(with_view(kOblique));
    EXPECT_EQ(get_u16(b, SEAM_OFFSET_VERSION_MAJOR), 1);
    EXPECT_EQ(get_u16(b, SEAM_OFFSET_VERSION_MINOR), 1);
    const Parts parts(b);
    const Bytes* view = parts.find(SEAM_TAG_VIEW);
    ASSERT_NE(view, nullptr);
    ASSERT_EQ(view->size(), static_cast<size_t>(SEAM_VIEW_SIZE));
    double stored[9];
    std::memcpy(stored, view->data(), sizeof stored);
    for (int k = 0; k < 9; ++k) EXPECT_EQ(stored[k], kOblique[static_cast<size_t>(k)]) << "f64 row-major, entry " << k;
    EXPECT_EQ(meta_options(b), SEAM_META_FLIP_Y | SEAM_META_UP_Y) << "row 2 is nearest to +Y";
    EXPECT_EQ(b.size(), encode_seam(seamless::testing::quad_contents()).size() + 8 + SEAM_VIEW_SIZE);

    seam_info info{};
    std::string message;
    ASSERT_EQ(load(b, &info, &message), SEAM_OK) << message;
    EXPECT_EQ(info.version_minor, 1);
    EXPECT_EQ(info.has_view, 1);
    EXPECT_EQ(info.up_axis, 1);
    EXPECT_EQ(info.up_y, 1);
    for (int k = 0; k < 9; ++k) EXPECT_EQ(info.view[k / 3][k % 3], kOblique[static_cast<size_t>(k)]) << k;
}

// META's bits name the mesh axis with the largest |R[2][a]|: only +X, +Y, +Z are expressible, so a view from
// -X names X.
TEST(SeamView, MetaNamesTheAxisNearestToTheViewDirection) {
    struct Case {
        SeamView view;
        int axis;
    };
    const Case cases[] = {
        {rotation_view(0.5, 0.3, 0.2), 2},   // row 2 (-0.296, 0.458, 0.838)
        {rotation_view(1.2, 0.3, 0.4), 1},   // (-0.296, 0.890, 0.346)
        {rotation_view(-2.0, 0.4, 0.3), 1},  // (-0.389, -0.838, -0.383): from -Y
        {rotation_view(0.4, -1.3, 0.2), 0},  // (0.964, 0.104, 0.246)
        {rotation_view(0.3, 1.2, 0.1), 0},   // (-0.932, 0.107, 0.346): from -X
    };
    for (const Case& k : cases) {
        SeamContents c = with_view(k.view);
        c.flip_y = false;
        const Bytes b = encode_seam(c);
        const uint32_t bits = k.axis == 0 ? SEAM_META_UP_X : k.axis == 1 ? SEAM_META_UP_Y : 0u;
        EXPECT_EQ(meta_options(b), bits) << "axis " << k.axis;
        EXPECT_EQ(seam_nearest_axis(&k.view[6]), k.axis);
        seam_info info{};
        ASSERT_EQ(load(b, &info), SEAM_OK);
        EXPECT_EQ(info.up_axis, k.axis);
        EXPECT_EQ(info.has_view, 1);
    }
    const double tie[3] = {0.6, 0.6, 0.6}, xy[3] = {-0.7, 0.7, 0.1};
    EXPECT_EQ(seam_nearest_axis(tie), 2) << "ties go to z";
    EXPECT_EQ(seam_nearest_axis(xy), 1) << "then y";
}

// A 1.0 reader skips VIEW, an unknown tag to it: the file then plays along META's nearest axis. The same
// bytes with VIEW's tag renamed are what such a reader sees.
TEST(SeamView, WithoutItsViewSectionAFileIsSeenAlongTheNearestAxis) {
    Parts p(encode_seam(with_view(kOblique)));
    for (auto& s : p.sections)
        if (s.first == SEAM_TAG_VIEW) s.first = SEAM_FOURCC('X', 'V', 'E', 'W');
    seam_info info{};
    std::string message;
    ASSERT_EQ(load(p.join(), &info, &message), SEAM_OK) << message;
    EXPECT_EQ(info.has_view, 0);
    EXPECT_EQ(info.up_axis, 1);
    EXPECT_EQ(std::memcmp(info.view, seam_legacy_views[1], sizeof info.view), 0);
}

TEST(SeamView, AFileWithoutViewHasTheLegacyRotationOfItsAxis) {
    for (int axis = 0; axis < 3; ++axis) {
        seam_info info{};
        ASSERT_EQ(load(encode_seam(with_view(legacy_view(axis))), &info), SEAM_OK);
        EXPECT_EQ(info.version_minor, 0);
        EXPECT_EQ(info.has_view, 0);
        EXPECT_EQ(info.up_axis, axis);
        for (int k = 0; k < 9; ++k) EXPECT_EQ(info.view[k / 3][k % 3], legacy_view(axis)[static_cast<size_t>(k)]) << axis << " " << k;
    }
}

// docs/format.md, "Validation" step 7 and step 5: VIEW must be a rotation, at least 72 bytes, at most once.
TEST(SeamView, TheReaderRefusesAViewThatIsNotARotation) {
    const Bytes good = encode_seam(with_view(kOblique));
    const auto view_edited = [&](auto edit) {
        Parts p(good);
        edit(p.payload(SEAM_TAG_VIEW));
        return p.join();
    };
    const auto set = [](Bytes& v, int k, double value) { std::memcpy(v.data() + 8 * k, &value, 8); };
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    struct Case {
        const char* name;
        Bytes file;
        const char* message;
    };
    const Case cases[] = {
        {"a NaN entry", view_edited([&](Bytes& v) { set(v, 4, nan); }), "VIEW section: entry 4 is nan, not finite"},
        {"an infinite entry", view_edited([&](Bytes& v) { set(v, 8, -inf); }), "VIEW section: entry 8 is -inf, not finite"},
        {"a row scaled by 1.001", view_edited([&](Bytes& v) {
             for (int k = 3; k < 6; ++k) set(v, k, kOblique[static_cast<size_t>(k)] * 1.001);
         }),
         "VIEW section: not a rotation, (R R^T - I)[1][1] is 0.002"},
        {"rows 3e-6 from orthogonal", view_edited([&](Bytes& v) { set(v, 0, kOblique[0] + 3e-6); }), "VIEW section: not a rotation"},
        {"all zero", view_edited([&](Bytes& v) { std::fill(v.begin(), v.end(), 0); }), "VIEW section: not a rotation"},
        {"a mirror (rows 0 and 1 swapped)", view_edited([&](Bytes& v) { std::swap_ranges(v.begin(), v.begin() + 24, v.begin() + 24); }),
         "VIEW section: determinant -1, not a rotation (a mirror)"},
        {"a mirror (row 2 negated)", view_edited([&](Bytes& v) {
             for (int k = 6; k < 9; ++k) set(v, k, -kOblique[static_cast<size_t>(k)]);
         }),
         "VIEW section: determinant -1"},
        {"64 bytes", view_edited([](Bytes& v) { v.resize(64); }), "VIEW section: 64 bytes, at least 72 needed"},
        {"empty", view_edited([](Bytes& v) { v.clear(); }), "VIEW section: 0 bytes, at least 72 needed"},
        {"twice", [&] {
             Parts p(good);
             p.sections.push_back({SEAM_TAG_VIEW, p.payload(SEAM_TAG_VIEW)});
             return p.join();
         }(),
         "VIEW section: appears twice"},
    };
    for (const Case& k : cases) {
        seam_info info{};
        std::string message;
        EXPECT_EQ(load(k.file, &info, &message), SEAM_ERROR_MALFORMED) << k.name;
        EXPECT_NE(message.find(k.message), std::string::npos) << k.name << ": " << message;
    }
}

// A reader needs 72 bytes and ignores the rest (a later minor may add to VIEW); R R^T within 1e-6 of I is
// a rotation.
TEST(SeamView, ALongerViewAndOneWithinTheToleranceAreRead) {
    Parts longer(encode_seam(with_view(kOblique)));
    longer.payload(SEAM_TAG_VIEW).resize(SEAM_VIEW_SIZE + 12, 0xEE);
    seam_info info{};
    std::string message;
    ASSERT_EQ(load(longer.join(), &info, &message), SEAM_OK) << message;
    for (int k = 0; k < 9; ++k) EXPECT_EQ(info.view[k / 3][k % 3], kOblique[static_cast<size_t>(k)]);

    Parts near(encode_seam(with_view(kOblique)));
    const double nudged = kOblique[0] + 4e-7;  // (R R^T - I)[0][0] about 6.6e-7
    std::memcpy(near.payload(SEAM_TAG_VIEW).data(), &nudged, 8);
    ASSERT_EQ(load(near.join(), &info, &message), SEAM_OK) << message;
    EXPECT_EQ(info.view[0][0], nudged);
}

TEST(SeamView, TheWriterRefusesAViewThatIsNotARotation) {
    SeamView scaled = kOblique;
    for (double& v : scaled) v *= 2;
    EXPECT_THROW(encode_seam(with_view(scaled)), std::invalid_argument);
    SeamView mirror = kOblique;
    for (int k = 6; k < 9; ++k) mirror[static_cast<size_t>(k)] = -mirror[static_cast<size_t>(k)];
    EXPECT_THROW(encode_seam(with_view(mirror)), std::invalid_argument);
    SeamView nan = kOblique;
    nan[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(encode_seam(with_view(nan)), std::invalid_argument);
}

}  // namespace
