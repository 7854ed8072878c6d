// image_io.cpp: PNG writing (stb_image_write) and image reading (stb_image) for headless_gl.h. The stb
// implementations here are static to this file, so they never clash with the runtime's or a host's.
#include "seamless_platform/headless_gl.h"

#include <cctype>

#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

namespace seamless::platform {

bool write_png(const std::string& path, int width, int height, const uint8_t* rgba, std::string* error) {
    if (width < 1 || height < 1 || !rgba) {
        if (error) *error = path + ": nothing to write";
        return false;
    }
    if (!stbi_write_png(path.c_str(), width, height, 4, rgba, width * 4)) {
        if (error) *error = path + ": cannot write the PNG";
        return false;
    }
    return true;
}

bool names_another_image_format(const std::string& path) {
    const size_t dot = path.find_last_of("./");
    if (dot == std::string::npos || path[dot] != '.') return false;
    std::string extension = path.substr(dot + 1);
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* other : {"jpg", "jpeg", "bmp", "gif", "tga", "tif", "tiff", "webp"})
        if (extension == other) return true;
    return false;
}

bool encode_png(int width, int height, const uint8_t* rgba, std::vector<uint8_t>* png, std::string* error) {
    png->clear();
    if (width < 1 || height < 1 || !rgba) {
        if (error) *error = "PNG encoding: nothing to encode";
        return false;
    }
    const auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
    };
    if (!stbi_write_png_to_func(append, png, width, height, 4, rgba, width * 4)) {
        if (error) *error = "PNG encoding failed";
        return false;
    }
    return true;
}

bool read_image_rgba(const std::string& path, int* width, int* height, std::vector<uint8_t>* rgba, std::string* error) {
    int channels = 0;
    unsigned char* pixels = stbi_load(path.c_str(), width, height, &channels, 4);
    if (!pixels) {
        if (error) *error = path + ": cannot read the image: " + stbi_failure_reason();
        return false;
    }
    rgba->assign(pixels, pixels + static_cast<size_t>(*width) * static_cast<size_t>(*height) * 4);
    stbi_image_free(pixels);
    return true;
}

}  // namespace seamless::platform
