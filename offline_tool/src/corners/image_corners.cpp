// image_corners.cpp: image loading and corner detection with OpenCV; corner files with nlohmann-json.
#include "corners/image_corners.h"

#include "corners/contour_corners.h"
#include "io/image_header.h"
#include "io/mesh_input.h"
#include "io/input_error.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <iterator>
#include <optional>

namespace seamless::bake {

namespace {

// Runs `decode` with the process's stderr (descriptor 2) going to an in-memory file, and returns what was
// written there: libpng and libjpeg print their warnings and errors to stderr themselves (OpenCV 4.6's
// decoders install no handler for them), and imdecode prints its own lines there too, so that a bake would
// otherwise show decoder chatter before its one-line message. Without a memory file (no memfd_create) the
// chatter goes to /dev/null. Only for a single-threaded moment: another thread's stderr goes too.
template <typename Decode>
std::string with_stderr_captured(Decode&& decode) {
    // Puts stderr back and closes the sink however `decode` ends.
    struct Redirect {
        int saved = -1, sink = -1;
        bool active = false;
        ~Redirect() {
            if (active) {
                std::fflush(stderr);
                std::cerr.flush();
                dup2(saved, STDERR_FILENO);
            }
            if (saved >= 0) close(saved);
            if (sink >= 0) close(sink);
        }
    } redirect;
    std::fflush(stderr);
    redirect.saved = dup(STDERR_FILENO);
    redirect.sink = memfd_create("seamless-decoder-messages", MFD_CLOEXEC);
    const bool captured = redirect.sink >= 0;
    if (!captured) redirect.sink = open("/dev/null", O_WRONLY | O_CLOEXEC);
    redirect.active = redirect.saved >= 0 && redirect.sink >= 0 && dup2(redirect.sink, STDERR_FILENO) >= 0;
    decode();  // without `active` (nowhere to put the messages): as they come
    if (!redirect.active || !captured) return {};
    // The last 4 KiB hold the last line.
    std::string text;
    char buffer[4096];
    const off_t end = lseek(redirect.sink, 0, SEEK_END);
    lseek(redirect.sink, end > static_cast<off_t>(sizeof buffer) ? end - static_cast<off_t>(sizeof buffer) : 0, SEEK_SET);
    for (ssize_t n; (n = read(redirect.sink, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<size_t>(n));
    return text;
}

// The last line of a decoder's messages that is not blank or one of the "> ..." lines continuing an
// OpenCV error, printable ASCII only and at most 200 characters.
std::string last_line(const std::string& text) {
    std::string line, last;
    for (const char c : text + "\n") {
        if (c == '\n' || c == '\r') {
            while (!line.empty() && line.back() == ' ') line.pop_back();
            if (!line.empty() && line[0] != '>') last = line;
            line.clear();
        } else if (line.size() < 200) {
            line += c >= 0x20 && c < 0x7f ? c : '?';
        }
    }
    return last;
}

// The file's bytes, bounded by the limits before they are read; its header checked against the limits
// before any decoder allocates for the pixels.
std::vector<uint8_t> read_image_file(const std::string& path, const MemoryLimits& limits, ImageHeader* header) {
    refuse_directory(path, "an image file");
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    if (!file) throw InputError(path, "cannot open the image file");
    const std::streamoff length = file.tellg();
    if (length < 0) throw InputError(path, "cannot read the image file");
    if (length == 0) throw InputError(path, "the image file is empty");
    const uint64_t max_file = max_image_file_bytes(limits);
    if (static_cast<uint64_t>(length) > max_file)
        throw InputError(path, "the image file has " + std::to_string(length) + " bytes, above the " +
                                   std::to_string(max_file) + " read for --max-image-pixels " +
                                   std::to_string(limits.max_image_pixels) +
                                   " (8 bytes a pixel plus 16 MiB; --max-image-pixels raises it)");
    std::vector<uint8_t> bytes(static_cast<size_t>(length));
    file.seekg(0);
    if (!file.read(reinterpret_cast<char*>(bytes.data()), length)) throw InputError(path, "cannot read the image file");
    std::string problem;
    if (!read_image_header(bytes.data(), bytes.size(), header, &problem)) {
        if (is_mesh_path(path)) problem += " (this looks like a mesh: the image comes first, seamless-bake IMAGE MESH -o OUT.seam)";
        throw InputError(path, problem);
    }
    if (header->pixels() > limits.max_image_pixels)
        throw InputError(path, "the image is " + std::to_string(header->width) + "x" + std::to_string(header->height) +
                                   " = " + std::to_string(header->pixels()) + " pixels, above the limit of " +
                                   std::to_string(limits.max_image_pixels) + " (--max-image-pixels raises it)");
    if (header->format == ImageFormat::Png && !check_png_chunks(bytes.data(), bytes.size(), &problem))
        throw InputError(path, problem);
    return bytes;
}

// The pixels at 8 bits a channel, of the size the header gives; the decoder's chatter kept out of stderr
// and its last line named in the error.
cv::Mat decode_image(const std::string& path, const std::vector<uint8_t>& bytes, const ImageHeader& header) {
    cv::Mat decoded;
    const std::string said = with_stderr_captured([&] {
        try {
            decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
        } catch (const cv::Exception&) {
            decoded.release();
        }
    });
    if (decoded.empty() || decoded.cols < 1 || decoded.rows < 1) {
        const std::string last = last_line(said);
        throw InputError(path, std::string("not an image OpenCV can decode (the header says ") +
                                   image_format_name(header.format) + ", " + std::to_string(header.width) + "x" +
                                   std::to_string(header.height) + (last.empty() ? "" : "; the decoder said: " + last) + ")");
    }
    if (static_cast<uint64_t>(decoded.cols) != header.width || static_cast<uint64_t>(decoded.rows) != header.height)
        throw InputError(path, "the header says " + std::to_string(header.width) + "x" + std::to_string(header.height) +
                                   " but the image decodes to " + std::to_string(decoded.cols) + "x" +
                                   std::to_string(decoded.rows));
    if (decoded.depth() != CV_8U) {
        cv::Mat scaled;
        decoded.convertTo(scaled, CV_8U, decoded.depth() == CV_16U ? 1.0 / 257.0 : 255.0);
        decoded = scaled;
    }
    return decoded;
}

// A transparent background counts as background: the BGRA pixels composited over black or white, whichever
// contrasts with the opaque pixels, into image->gray and image->colour, so that only the shape's outline
// makes corners. Strip by strip of rows, so that the float temporaries stay small whatever the image's
// size; each pixel's arithmetic is its own, so the strips change no value.
void composite_over_contrasting_background(const cv::Mat& decoded, LoadedImage* image) {
    const int strip_rows = std::max(1, kImageStripPixels / decoded.cols);
    std::vector<cv::Mat> planes;
    cv::Mat colour, luminance;  // a strip's, and its float temporaries below: reused from strip to strip
    cv::Mat alpha_f, luminance_f, grey_f, colour_f, alpha3_f, composited_f;
    const auto for_strips = [&](const auto& each) {
        for (int top = 0; top < decoded.rows; top += strip_rows) {
            const cv::Range rows(top, std::min(decoded.rows, top + strip_rows));
            cv::split(decoded.rowRange(rows), planes);
            cv::merge(std::vector<cv::Mat>{planes[0], planes[1], planes[2]}, colour);
            cv::cvtColor(colour, luminance, cv::COLOR_BGR2GRAY);
            each(rows, planes[3]);
        }
    };
    // The opaque pixels' mean luminance, from exact integer sums.
    uint64_t opaque = 0, opaque_luminance = 0;
    for_strips([&](cv::Range, const cv::Mat& alpha) {
        for (int y = 0; y < luminance.rows; ++y) {
            const uint8_t *lum = luminance.ptr<uint8_t>(y), *alp = alpha.ptr<uint8_t>(y);
            for (int x = 0; x < luminance.cols; ++x)
                if (alp[x] != 0) ++opaque, opaque_luminance += lum[x];
        }
    });
    const double background = opaque > 0 && 2 * opaque_luminance > 255 * opaque ? 0.0 : 255.0;  // mean > 127.5
    image->gray.create(decoded.rows, decoded.cols, CV_8U);
    image->colour.create(decoded.rows, decoded.cols, CV_8UC3);
    for_strips([&](cv::Range rows, const cv::Mat& alpha) {
        cv::Mat grey_rows = image->gray.rowRange(rows), colour_rows = image->colour.rowRange(rows);
        alpha.convertTo(alpha_f, CV_32F, 1.0 / 255.0);
        luminance.convertTo(luminance_f, CV_32F);
        grey_f = luminance_f.mul(alpha_f) + (1.0 - alpha_f) * background;
        grey_f.convertTo(grey_rows, CV_8U);
        colour.convertTo(colour_f, CV_32FC3);
        cv::merge(std::vector<cv::Mat>{alpha_f, alpha_f, alpha_f}, alpha3_f);
        composited_f = colour_f.mul(alpha3_f) + (cv::Scalar::all(1.0) - alpha3_f) * background;
        composited_f.convertTo(colour_rows, CV_8UC3);
    });
}

}  // namespace

LoadedImage load_image(const std::string& path, const MemoryLimits& limits) {
    LoadedImage image;
    image.path = path;
    ImageHeader header;
    image.file_bytes = read_image_file(path, limits, &header);  // read whole: --embed-image stores it
    image.format = header.format;
    const cv::Mat decoded = decode_image(path, image.file_bytes, header);
    image.width = decoded.cols;
    image.height = decoded.rows;
    image.pixels = decoded;
    if (decoded.channels() == 4) {
        composite_over_contrasting_background(decoded, &image);
    } else if (decoded.channels() == 3) {
        cv::cvtColor(decoded, image.gray, cv::COLOR_BGR2GRAY);
        image.colour = decoded;
    } else if (decoded.channels() == 1) {
        image.gray = decoded;
        image.colour = decoded;
    } else {
        throw InputError(path, "unsupported number of channels (" + std::to_string(decoded.channels()) + ")");
    }
    return image;
}

cv::Mat bgr_rows(const cv::Mat& pixels, int first, int last, cv::Mat& bgr) {
    const cv::Mat rows = pixels.rowRange(first, last);
    if (pixels.channels() == 3) return rows;
    cv::cvtColor(rows, bgr, pixels.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
    return bgr;
}

cv::Vec3b border_colour(const cv::Mat& pixels) {
    std::map<uint32_t, int> votes;
    const auto vote = [&](const cv::Mat& line) {  // BGR pixels, one row or one column
        for (int y = 0; y < line.rows; ++y)
            for (int x = 0; x < line.cols; ++x) {
                const cv::Vec3b c = line.at<cv::Vec3b>(y, x);
                ++votes[(uint32_t(c[0]) << 16) | (uint32_t(c[1]) << 8) | c[2]];
            }
    };
    // The top and bottom rows, then the left and right columns between them (a one-pixel side counted twice).
    cv::Mat scratch;
    vote(bgr_rows(pixels, 0, 1, scratch));
    vote(bgr_rows(pixels, pixels.rows - 1, pixels.rows, scratch));
    if (pixels.rows > 2) {
        const cv::Mat inner = bgr_rows(pixels, 1, pixels.rows - 1, scratch);
        vote(inner.col(0).clone());
        vote(inner.col(pixels.cols - 1).clone());
    }
    uint32_t best = 0;
    int most = -1;
    for (const auto& [packed, count] : votes)
        if (count > most) best = packed, most = count;
    return cv::Vec3b(uchar(best >> 16), uchar(best >> 8), uchar(best));
}

const char* detector_name(Detector detector) {
    for (const DetectorName& entry : kDetectorNames)
        if (entry.detector == detector) return entry.name;
    return "?";
}

const char* detection_limit_name(DetectionLimit limit) {
    switch (limit) {
        case DetectionLimit::Outlines: return "outlines";
        case DetectionLimit::MaxCorners: return "max_corners";
        case DetectionLimit::Quality: return "quality";
        case DetectionLimit::MinDistance: return "min_distance";
    }
    return "?";
}

namespace {

void detect_contour(const cv::Mat& colour, const ColourRegions& regions, int background, const CornerOptions& options,
                    CornerDetection* out) {
    std::vector<ContourCorner> found = contour_corners(colour, regions, background);
    out->candidates = static_cast<int>(found.size());
    if (options.max_corners > 0 && found.size() > static_cast<size_t>(options.max_corners)) {
        std::stable_sort(found.begin(), found.end(),
                         [](const ContourCorner& a, const ContourCorner& b) { return a.turn > b.turn; });
        found.resize(static_cast<size_t>(options.max_corners));
        out->bound_by = DetectionLimit::MaxCorners;
    }
    for (const ContourCorner& c : found) {
        out->corners.push_back(c.x);
        out->corners.push_back(c.y);
    }
}

void detect_features(const cv::Mat& gray, const CornerOptions& options, CornerDetection* out) {
    const bool harris = out->method == Detector::Harris;
    std::vector<cv::Point2f> found;
    // Pad so that corners on the image border are still seen as corners.
    const int pad = 4;
    cv::Mat padded;
    cv::copyMakeBorder(gray, padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);
    cv::goodFeaturesToTrack(padded, found, options.max_corners, options.quality, options.min_distance, cv::noArray(), 3,
                            harris, 0.04);
    // Which limit stopped it: the cap, or else the candidates above the quality level (every local
    // maximum over it, min distance 0) against those kept.
    std::vector<cv::Point2f> candidates;
    cv::goodFeaturesToTrack(padded, candidates, 0, options.quality, 0, cv::noArray(), 3, harris, 0.04);
    out->candidates = static_cast<int>(candidates.size());
    if (options.max_corners > 0 && found.size() >= static_cast<size_t>(options.max_corners))
        out->bound_by = DetectionLimit::MaxCorners;
    else if (candidates.size() > found.size())
        out->bound_by = DetectionLimit::MinDistance;
    else
        out->bound_by = DetectionLimit::Quality;
    // cornerSubPix needs a side of at least 2 window + 5 pixels: a smaller window on tiny images, none below.
    const int window = std::min(5, (std::min(padded.cols, padded.rows) - 5) / 2);
    if (!found.empty() && window >= 1) {
        const cv::TermCriteria criteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001);
        cv::cornerSubPix(padded, found, cv::Size(window, window), cv::Size(-1, -1), criteria);
    }
    for (const cv::Point2f& p : found) {
        out->corners.push_back(static_cast<double>(p.x) - pad);
        out->corners.push_back(static_cast<double>(p.y) - pad);
    }
}

// A JPEG rings at every edge: its flat regions' borders fray into specks, which the outlines turn into
// spurious vertices (a 10-point star at quality 90 gave 87). Mean-shift filtering flattens the ringing and
// keeps the edges; with these radii (px, and RGB distance) the Cross saved at quality 90 or 30 gives its 12
// vertices within 0.5 px of the PNG's (BakeTest.AJpegsOutlinesGiveItsVertices); maps: docs/BENCHMARKS.md,
// "Corner detection" (seamless-corner-bench --jpeg). The outline detector and auto's flat share read the
// filtered pixels (unfiltered, a JPEG map's share falls below auto's threshold); the feature detectors read
// the file's.
constexpr double kJpegSpatialRadius = 6, kJpegColourRadius = 48;
cv::Mat without_ringing(const cv::Mat& colour) {
    cv::Mat bgr, filtered;
    if (colour.channels() == 1) cv::cvtColor(colour, bgr, cv::COLOR_GRAY2BGR);
    else bgr = colour;
    cv::pyrMeanShiftFiltering(bgr, filtered, kJpegSpatialRadius, kJpegColourRadius);
    if (colour.channels() == 1) cv::cvtColor(filtered, filtered, cv::COLOR_BGR2GRAY);
    return filtered;
}

}  // namespace

int background_label(const ColourRegions& regions, const cv::Mat& image) {
    const cv::Mat& labels = regions.labels;
    const cv::Vec3b dominant = border_colour(image);
    const int channels = image.channels();
    std::vector<int> border(regions.areas.size(), 0);
    const auto count = [&](int x, int y) {
        const uint8_t* p = image.ptr<uint8_t>(y) + x * channels;
        const cv::Vec3b bgr = channels == 1 ? cv::Vec3b(p[0], p[0], p[0]) : cv::Vec3b(p[0], p[1], p[2]);
        if (bgr == dominant) ++border[labels.at<int>(y, x)];
    };
    for (int x = 0; x < labels.cols; ++x) count(x, 0), count(x, labels.rows - 1);
    for (int y = 1; y + 1 < labels.rows; ++y) count(0, y), count(labels.cols - 1, y);
    int best = -1;
    for (size_t r = 0; r < border.size(); ++r)
        if (regions.flat[r] && border[r] > 0 && (best < 0 || border[r] > border[best])) best = static_cast<int>(r);
    return best;
}

CornerDetection detect_corners(const LoadedImage& image, const CornerOptions& options) {
    CornerDetection detection;
    std::optional<ColourRegions> regions;
    int background = -1;  // the regions' background, if they have one
    const cv::Mat& pixels = image.colour.empty() ? image.gray : image.colour;
    cv::Mat colour;
    if (options.detector == Detector::Auto || options.detector == Detector::Contour) {
        colour = image.format == ImageFormat::Jpeg ? without_ringing(pixels) : pixels;
        regions = segment_colour_regions(colour);
        detection.flat_share = regions->flat_share;
        detection.colour_regions = regions->areas.size();
        background = background_label(*regions, colour);
        if (background >= 0) detection.background_region = regions->labels == background;
    }
    detection.method = options.detector;
    if (options.detector == Detector::Auto)
        detection.method = regions->flat_share >= kFlatShareForContour ? Detector::Contour : Detector::ShiTomasi;
    if (detection.method == Detector::Contour) detect_contour(colour, *regions, background, options, &detection);
    // Auto falls back when the outlines give no polygon (a flat logo saved as JPEG: ringing at every edge).
    if (options.detector == Detector::Auto && detection.method == Detector::Contour &&
        detection.corners.size() / 2 < kFewestContourCorners) {
        detection.contour_vertices = static_cast<int>(detection.corners.size() / 2);
        detection.corners.clear();
        detection.method = Detector::ShiTomasi;
    }
    if (detection.method != Detector::Contour) {
        // The regions (4 B a pixel) and a JPEG's filtered copy are done with: freed before the feature
        // detector's own full-size temporaries (docs/errors.md, "Memory").
        regions.reset();
        colour.release();
        detect_features(image.gray, options, &detection);
    }
    for (size_t i = 0; i < detection.corners.size(); i += 2) {
        detection.corners[i] = std::clamp(detection.corners[i], 0.0, static_cast<double>(image.width - 1));
        detection.corners[i + 1] = std::clamp(detection.corners[i + 1], 0.0, static_cast<double>(image.height - 1));
    }
    return detection;
}

std::vector<double> load_corners_json(const std::string& path, int image_width, int image_height) {
    refuse_directory(path, "a corners file");
    std::ifstream file(path);
    if (!file) throw InputError(path, "cannot open the corners file");
    nlohmann::json json;
    try {
        file >> json;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, std::string("not valid JSON: ") + e.what());
    }
    if (!json.is_object() || !json.contains("corners") || !json["corners"].is_array())
        throw InputError(path, "expected {\"corners\": [[x, y], ...]}");
    std::vector<double> corners;
    size_t index = 0;
    for (const nlohmann::json& entry : json["corners"]) {
        if (!entry.is_array() || entry.size() != 2 || !entry[0].is_number() || !entry[1].is_number())
            throw InputError(path, "corner " + std::to_string(index) + " is not a pair of numbers [x, y]");
        const double x = entry[0].get<double>(), y = entry[1].get<double>();
        // Pixel (i, j) is the unit square centred on (i, j) (docs/vap.md), so the image is [-1/2, W - 1/2]
        // x [-1/2, H - 1/2], where the texture coordinate (c + 1/2) / size spans [0, 1].
        const auto outside = [](double v, int size) { return !std::isfinite(v) || v < -0.5 || v > size - 0.5; };
        if (outside(x, image_width) || outside(y, image_height))
            throw InputError(path, "corner " + std::to_string(index) + " lies outside the " + std::to_string(image_width) +
                                       "x" + std::to_string(image_height) + " image ([-0.5, " + std::to_string(image_width) +
                                       " - 0.5] x [-0.5, " + std::to_string(image_height) + " - 0.5], pixel centres at integers)");
        corners.push_back(x);
        corners.push_back(y);
        ++index;
    }
    return corners;
}

}  // namespace seamless::bake
