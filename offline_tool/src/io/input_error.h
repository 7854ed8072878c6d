// input_error.h: the offline tool's one exception for bad input. The CLI turns it into a message on
// stderr that names the file and exit code 1 (docs/errors.md, "Exit codes").
#pragma once

#include <stdexcept>
#include <string>

namespace seamless::bake {

class InputError : public std::runtime_error {
public:
    InputError(const std::string& file, const std::string& problem)
        : std::runtime_error(file.empty() ? problem : file + ": " + problem) {}
};

// Throws InputError when `path` names a directory (which opens as a stream on Linux, then fails to read):
// "is a directory, not <a file of this kind>".
void refuse_directory(const std::string& path, const std::string& kind);

// Writing an output failed (exit code 3); nothing at the output path was changed.
class OutputError : public std::runtime_error {
public:
    OutputError(const std::string& file, const std::string& problem) : std::runtime_error(file + ": " + problem) {}
};

}  // namespace seamless::bake
