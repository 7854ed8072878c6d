// test_dir.h: a fresh folder per test and process under the system's temporary folder, so that suites run
// at the same time (ctest -j, or other checkouts of the project on the same machine) never share one.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace seamless::testing {

// TMP/seamless_NAME_PID, emptied and created. With remove_at_exit the process removes it when it ends
// (for folders no fixture's TearDown removes).
inline std::filesystem::path fresh_test_dir(const std::string& name, bool remove_at_exit = false) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("seamless_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    if (remove_at_exit) {
        static std::vector<std::filesystem::path> to_remove;
        if (to_remove.empty())
            std::atexit([] {
                std::error_code ignored;
                for (const auto& d : to_remove) std::filesystem::remove_all(d, ignored);
            });
        to_remove.push_back(dir);
    }
    return dir;
}

}  // namespace seamless::testing
