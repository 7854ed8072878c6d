// fuzz_scratch.h: the scratch file a fuzz target writes its input to for a loader that reads files; one
// per process, made on first use, removed at exit. In /dev/shm (memory) when there is one: rewriting a file
// on a journalled disk for every input costs more than the loaders themselves.
#pragma once

#include <cstdlib>
#include <unistd.h>

inline const char* fuzz_scratch_path() {
    static char shm_path[] = "/dev/shm/seamless_fuzz_XXXXXX", tmp_path[] = "/tmp/seamless_fuzz_XXXXXX";
    static char* path = shm_path;
    static const bool made = [] {
        int fd = mkstemp(shm_path);
        if (fd < 0) fd = mkstemp(path = tmp_path);
        if (fd < 0) std::abort();
        close(fd);
        std::atexit([] { unlink(path); });
        return true;
    }();
    (void)made;
    return path;
}
