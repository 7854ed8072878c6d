// image_tools.h: the image work the rest of the bake needs from OpenCV, so that OpenCV stays in corners/:
// telling a one-colour image, captioning a PNG, an image as glTF takes it, and what OpenCV's errors mean.
#pragma once

#include "corners/image_corners.h"

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

namespace seamless::bake {

// The one colour every pixel of the image has (its channels in the decoder's order, as "(90, 90, 90)"), or
// "" when two differ. Stops at the first pixel that differs from the first: an image with anything in it
// costs a few rows.
std::string one_flat_colour(const LoadedImage& image);

// `png` with a white strip of `strip` pixels under it holding `caption` in black. Empty when `png` cannot
// be decoded or the result encoded.
std::vector<uint8_t> captioned_png(const std::vector<uint8_t>& png, const std::string& caption, int strip = 18);

// The image file as glTF takes it: PNG and JPEG (by the format its header gave) as they are, anything else
// (BMP, WebP, PNM) re-encoded as PNG; *mime set to "image/png" or "image/jpeg". False when a file of
// another format cannot be decoded or encoded.
bool gltf_image_bytes(const LoadedImage& image, std::vector<uint8_t>* bytes, std::string* mime);

// Whether `error` is OpenCV's report of a failed allocation (cv::Exception with StsNoMem): out of memory,
// as std::bad_alloc is.
bool is_image_code_out_of_memory(const std::exception& error);

}  // namespace seamless::bake
