// atomic_file.h: outputs appear whole or not at all, and a process killed at any moment leaves no litter.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

// A file written in full beside `path` and moved over it by commit(). Destroyed without commit() (an error,
// an exception, an interrupt), or killed, it leaves `path` untouched.
//
// On Linux the bytes go to an unnamed file in path's folder (open with O_TMPFILE), which vanishes with the
// process whatever kills it; commit() links it in: linkat() straight to `path` when nothing is there, else
// to a named temporary `PATH.tmp-XXXXXX` that rename() then moves over the old file. Where O_TMPFILE or
// /proc/self/fd is unavailable, or the environment says SEAMLESS_TEMPORARY=named, the bytes go to that named
// temporary from the start. A named temporary can thus outlive a killed process (the fallback, or a kill
// between linkat and rename); every writer holds an flock on its temporary, and the next AtomicFile for the
// same path removes the temporaries of `path` nobody holds.
//
// A `path` that is a symbolic link names its target: the target is replaced, the link stays. A `path` that
// is neither a regular file nor a directory (a device such as /dev/null, a FIFO) is written through by
// commit(), not replaced: atomicity means nothing there, and replacing /dev/null would break the system.
//
// Fault injection for the kill tests (tests/bake): SEAMLESS_TEST_STOP_AT=created|writing|written|linked
// makes the first AtomicFile of the process stop itself (SIGSTOP) after creating its temporary, half-way
// through the write, after the fsync, or between linkat and rename (only when replacing a file).
class AtomicFile {
public:
    // Throws OutputError when the temporary cannot be created or written.
    AtomicFile(const std::string& path, const std::vector<uint8_t>& bytes);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    void commit();  // throws OutputError
    bool unnamed() const { return unnamed_; }  // the O_TMPFILE route was taken

private:
    void create_named_temporary();
    std::string path_, named_;  // named_: the named temporary, once one exists
    int fd_ = -1;
    bool unnamed_ = false, committed_ = false;
    bool special_ = false;        // path_ is a device or FIFO: commit() writes bytes_ through it
    std::vector<uint8_t> bytes_;
};

// Removes the named temporaries of `path` (PATH.tmp-*) whose writer has died; returns how many.
int remove_stale_temporaries(const std::string& path);

}  // namespace seamless::bake
