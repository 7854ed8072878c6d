// fuzz_scratch.h: the scratch file a fuzz target writes its input to for a loader that reads files; one
// per process, made on first use, removed at exit.
#pragma once

#include <cstdlib>
#include <unistd.h>

inline const char* fuzz_scratch_path() {
    static char path[] = "/tmp/seamless_fuzz_XXXXXX";
    static const bool made = [] {
        const int fd = mkstemp(path);
        if (fd < 0) std::abort();
        close(fd);
        std::atexit([] { unlink(path); });
        return true;
    }();
    (void)made;
    return path;
}
