// bake_process.h: runs seamless-bake as a child process (fork + execv, no shell) for the CLI tests: its exit
// code, its stderr and its peak resident memory, optionally stopped and signalled at a chosen moment.
#pragma once

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define SEAMLESS_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SEAMLESS_UNDER_ASAN 1
#endif
#endif

namespace seamless::testing {

#ifdef SEAMLESS_UNDER_ASAN
constexpr bool kUnderAddressSanitizer = true;  // memory measurements mean nothing there (shadow memory)
#else
constexpr bool kUnderAddressSanitizer = false;
#endif

struct ChildRun {
    int exit_code = -1;     // -1 when ended by a signal
    int signal = 0;         // the signal that ended it, or 0
    std::string err;        // everything it wrote to stderr
    long peak_rss_kib = 0;  // ru_maxrss
};

struct ChildOptions {
    std::vector<std::pair<std::string, std::string>> env;  // set in the child only
    rlim_t address_space_limit = 0;                        // RLIMIT_AS in bytes; 0: unchanged
};

// Starts `exe args...` with stderr into `err_path` (stdout to /dev/null). Returns the pid.
inline pid_t start_child(const std::string& exe, const std::vector<std::string>& args, const std::string& err_path,
                         const ChildOptions& options = {}) {
    const pid_t pid = fork();
    if (pid != 0) return pid;
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = open("/dev/null", O_WRONLY);
    if (err < 0 || null < 0) _exit(126);
    dup2(err, 2);
    dup2(null, 1);
    for (const auto& [name, value] : options.env) setenv(name.c_str(), value.c_str(), 1);
    if (options.address_space_limit) {
        const rlimit limit{options.address_space_limit, options.address_space_limit};
        setrlimit(RLIMIT_AS, &limit);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
}

// Waits for the child to end and collects its result.
inline ChildRun finish_child(pid_t pid, const std::string& err_path) {
    ChildRun run;
    int status = 0;
    rusage usage{};
    while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
    run.peak_rss_kib = usage.ru_maxrss;
    std::ifstream in(err_path);
    run.err.assign(std::istreambuf_iterator<char>(in), {});
    return run;
}

inline ChildRun run_child(const std::string& exe, const std::vector<std::string>& args, const std::string& err_path,
                          const ChildOptions& options = {}) {
    return finish_child(start_child(exe, args, err_path, options), err_path);
}

// Waits until the child catches `sig` (its handler is installed: /proc/PID/status, SigCgt), up to 60 s.
inline bool wait_until_catching(pid_t pid, int sig) {
    for (int attempt = 0; attempt < 6000; ++attempt) {
        std::ifstream status("/proc/" + std::to_string(pid) + "/status");
        std::string line;
        while (std::getline(status, line))
            if (line.rfind("SigCgt:", 0) == 0 && (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1) & 1)) return true;
        usleep(10000);
    }
    return false;
}

// Waits until the child has stopped itself (SIGSTOP); false if it ended instead.
inline bool wait_until_stopped(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, WUNTRACED) < 0)
        if (errno != EINTR) return false;
    return WIFSTOPPED(status);
}

}  // namespace seamless::testing
