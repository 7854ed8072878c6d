// image_tools.cpp: see image_tools.h.
#include "corners/image_tools.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>

namespace seamless::bake {

std::string one_flat_colour(const LoadedImage& image) {
    const cv::Mat& pixels = image.pixels;
    if (pixels.empty() || pixels.depth() != CV_8U) return {};
    const size_t bytes = static_cast<size_t>(pixels.cols) * pixels.elemSize(), step = pixels.elemSize();
    const uint8_t* first = pixels.ptr<uint8_t>(0);
    for (int y = 0; y < pixels.rows; ++y) {
        const uint8_t* row = pixels.ptr<uint8_t>(y);
        for (size_t x = 0; x < bytes; x += step)
            if (std::memcmp(row + x, first, step) != 0) return {};
    }
    std::string colour = "(";
    for (size_t c = 0; c < step; ++c) colour += (c ? ", " : "") + std::to_string(first[c]);
    return colour + ")";
}

std::vector<uint8_t> captioned_png(const std::vector<uint8_t>& png, const std::string& caption, int strip) {
    const cv::Mat picture = cv::imdecode(png, cv::IMREAD_UNCHANGED);
    if (picture.empty()) return {};
    cv::Mat captioned(picture.rows + strip, picture.cols, picture.type(), cv::Scalar::all(255));
    picture.copyTo(captioned(cv::Rect(0, 0, picture.cols, picture.rows)));
    cv::putText(captioned, caption, cv::Point(4, picture.rows + strip - 5), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0, 255), 1, cv::LINE_AA);
    std::vector<uint8_t> out;
    if (!cv::imencode(".png", captioned, out)) return {};
    return out;
}

bool gltf_image_bytes(const LoadedImage& image, std::vector<uint8_t>* bytes, std::string* mime) {
    if (image.format == ImageFormat::Png || image.format == ImageFormat::Jpeg) {
        *bytes = image.file_bytes;
        *mime = image.format == ImageFormat::Png ? "image/png" : "image/jpeg";
        return true;
    }
    const cv::Mat decoded = cv::imdecode(image.file_bytes, cv::IMREAD_UNCHANGED);  // its own depth, not the 8 bits kept
    if (decoded.empty() || !cv::imencode(".png", decoded, *bytes)) return false;
    *mime = "image/png";
    return true;
}

bool is_image_code_out_of_memory(const std::exception& error) {
    const auto* opencv = dynamic_cast<const cv::Exception*>(&error);
    return opencv && opencv->code == cv::Error::StsNoMem;
}

}  // namespace seamless::bake
