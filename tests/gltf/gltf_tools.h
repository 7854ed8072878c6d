// gltf_tools.h: what the glTF tests share: a scratch folder per test, running a command with its output,
// and the external tools, each found or failed with the command that installs it (never skipped).
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace seamless::gltf_testing {

namespace fs = std::filesystem;

struct CommandRun {
    int exit_code;
    std::string output;  // stdout and stderr
};

inline CommandRun run_command(const std::string& command) {
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    CommandRun r{-1, ""};
    if (!pipe) return r;
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The path of a tool, or a test failure naming what installs it (scripts/setup installs them all).
inline std::string tool(const std::string& path_or_name) {
    std::string found = path_or_name;
    if (path_or_name.find('/') == std::string::npos) {
        const CommandRun which = run_command("command -v " + path_or_name);
        found = which.exit_code == 0 ? which.output.substr(0, which.output.find('\n')) : "";
    }
    if (found.empty() || !fs::exists(found)) {
        ADD_FAILURE() << path_or_name << " is missing: run scripts/setup (it installs the Debian packages and "
                      << "tests/gltf's node packages with npm ci)";
        return "";
    }
    return found;
}

inline std::string node_script(const std::string& name) { return std::string(SEAMLESS_GLTF_TEST_DIR) + "/" + name; }
inline std::string node_bin(const std::string& name) {
    return std::string(SEAMLESS_GLTF_TEST_DIR) + "/node_modules/.bin/" + name;
}
// True when tests/gltf/node_modules has package `name`; a test failure saying how to install it if not.
inline bool node_module(const std::string& name) {
    const bool there = fs::exists(std::string(SEAMLESS_GLTF_TEST_DIR) + "/node_modules/" + name + "/package.json");
    if (!there) ADD_FAILURE() << "the node package " << name << " is missing: run scripts/setup (npm ci in tests/gltf)";
    return there;
}

class ScratchTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("seamless_gltf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        // Kept for a look when the test failed, or when SEAMLESS_KEEP_TEST_FILES is set.
        if (!HasFailure() && !std::getenv("SEAMLESS_KEEP_TEST_FILES")) fs::remove_all(dir_);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    CommandRun bake(const std::string& args) const {
        return run_command(std::string(SEAMLESS_BAKE_EXE) + " " + args + " -q");
    }
    fs::path dir_;
};

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace seamless::gltf_testing
