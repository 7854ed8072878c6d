// input_error.cpp: see input_error.h.
#include "io/input_error.h"

#include <filesystem>
#include <system_error>

namespace seamless::bake {

void refuse_directory(const std::string& path, const std::string& kind) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw InputError(path, "is a directory, not " + kind);
}

}  // namespace seamless::bake
