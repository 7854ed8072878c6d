// image_corners.cpp: image loading and corner detection with OpenCV; corner files with nlohmann-json.
#include "io/image_corners.h"

#include "io/input_error.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

namespace seamless::bake {

LoadedImage load_image(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path, "cannot open the image file");
    LoadedImage image;
    image.path = path;
    image.file_bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    if (image.file_bytes.empty()) throw InputError(path, "the image file is empty");
    cv::Mat decoded;
    try {
        decoded = cv::imdecode(image.file_bytes, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
        decoded.release();
    }
    if (decoded.empty() || decoded.cols < 1 || decoded.rows < 1)
        throw InputError(path, "not an image OpenCV can decode (PNG, JPEG, BMP, ...)");
    if (decoded.depth() != CV_8U) {
        cv::Mat scaled;
        decoded.convertTo(scaled, CV_8U, decoded.depth() == CV_16U ? 1.0 / 257.0 : 255.0);
        decoded = scaled;
    }
    image.width = decoded.cols;
    image.height = decoded.rows;
    image.pixels = decoded;
    if (decoded.channels() == 4) {
        // A transparent background counts as background: composite over black or white, whichever
        // contrasts with the opaque pixels, so that only the shape's outline makes corners.
        std::vector<cv::Mat> planes;
        cv::split(decoded, planes);
        cv::Mat colour, luminance;
        cv::merge(std::vector<cv::Mat>{planes[0], planes[1], planes[2]}, colour);
        cv::cvtColor(colour, luminance, cv::COLOR_BGR2GRAY);
        const cv::Mat& alpha = planes[3];
        const double opaque = cv::countNonZero(alpha);
        const double mean = opaque > 0 ? cv::mean(luminance, alpha)[0] : 0.0;
        const double background = mean > 127.5 ? 0.0 : 255.0;
        cv::Mat a, l, out;
        alpha.convertTo(a, CV_32F, 1.0 / 255.0);
        luminance.convertTo(l, CV_32F);
        out = l.mul(a) + (1.0 - a) * background;
        out.convertTo(image.gray, CV_8U);
    } else if (decoded.channels() == 3) {
        cv::cvtColor(decoded, image.gray, cv::COLOR_BGR2GRAY);
    } else if (decoded.channels() == 1) {
        image.gray = decoded;
    } else {
        throw InputError(path, "unsupported number of channels (" + std::to_string(decoded.channels()) + ")");
    }
    return image;
}

std::vector<double> detect_corners(const LoadedImage& image, const CornerOptions& options) {
    std::vector<cv::Point2f> found;
    // Pad so that corners on the image border are still seen as corners.
    const int pad = 4;
    cv::Mat padded;
    cv::copyMakeBorder(image.gray, padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);
    cv::goodFeaturesToTrack(padded, found, options.max_corners, options.quality, options.min_distance, cv::noArray(),
                            3, options.harris, 0.04);
    if (!found.empty()) {
        const cv::TermCriteria criteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001);
        cv::cornerSubPix(padded, found, cv::Size(5, 5), cv::Size(-1, -1), criteria);
    }
    std::vector<double> corners;
    for (const cv::Point2f& p : found) {
        const double x = std::clamp(static_cast<double>(p.x) - pad, 0.0, static_cast<double>(image.width - 1));
        const double y = std::clamp(static_cast<double>(p.y) - pad, 0.0, static_cast<double>(image.height - 1));
        corners.push_back(x);
        corners.push_back(y);
    }
    return corners;
}

std::vector<double> load_corners_json(const std::string& path, int image_width, int image_height) {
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
        if (!std::isfinite(x) || !std::isfinite(y) || x < 0 || y < 0 || x > image_width || y > image_height)
            throw InputError(path, "corner " + std::to_string(index) + " lies outside the " + std::to_string(image_width) +
                                       "x" + std::to_string(image_height) + " image");
        corners.push_back(x);
        corners.push_back(y);
        ++index;
    }
    return corners;
}

}  // namespace seamless::bake
