// atomic_file.h: outputs appear whole or not at all, several outputs all or none, and a process killed at
// any moment leaves no litter that the next bake of the same output does not remove.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace seamless::bake {

// A file written in full beside `path` and moved over it by commit(), or with others by commit_together().
// Destroyed without a commit (an error, an exception, an interrupt), or killed, it leaves `path` untouched;
// a constructor that throws leaves nothing behind either (its temporary is owned by members, so it goes
// even then).
//
// On Linux the bytes go to an unnamed file in path's folder (open with O_TMPFILE), which vanishes with the
// process whatever kills it; a commit links it in: linkat() straight to `path` when nothing is there, else
// to a named temporary `PATH.tmp-XXXXXX` that rename() then moves over the old file. Where O_TMPFILE or
// /proc/self/fd is unavailable, or the environment says SEAMLESS_TEMPORARY=named, the bytes go to that named
// temporary from the start. A named temporary can thus outlive a killed process (the fallback, or a kill
// between linkat and rename); every writer holds an flock on its temporary, and the next AtomicFile for the
// same path removes the temporaries of `path` nobody holds.
//
// A `path` that is a symbolic link names its target: the target is replaced, the link stays. A `path` that
// is neither a regular file nor a directory (a device such as /dev/null, a FIFO) is written through at the
// commit, not replaced: atomicity means nothing there, and replacing /dev/null would break the system. A
// `path` that is a directory is refused (OutputError) before anything is written.
//
// Fault injection for the kill tests (tests/bake): SEAMLESS_TEST_STOP_AT=created|writing|written|linked|renamed
// makes the process stop itself (SIGSTOP) once: after the first AtomicFile created its temporary, half-way
// through its write, after its fsync, between linkat and rename (only when replacing a file), or after the
// first file of a commit_together() of several was put in place.
class AtomicFile {
public:
    // Throws OutputError when `path` is a directory or the temporary cannot be created or written.
    AtomicFile(const std::string& path, const std::vector<uint8_t>& bytes);
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    void commit();  // commit_together({this}); throws OutputError
    bool unnamed() const { return unnamed_; }  // the O_TMPFILE route was taken

    // An open file descriptor, closed when it goes.
    class Descriptor {
    public:
        Descriptor() = default;
        Descriptor(Descriptor&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
        Descriptor(const Descriptor&) = delete;
        Descriptor& operator=(const Descriptor&) = delete;
        ~Descriptor();
        int get() const { return fd_; }
        void reset(int fd);
    private:
        int fd_ = -1;
    };
    // A name in the file system that is unlinked when it goes, unless released (renamed away) first.
    class Temporary {
    public:
        Temporary() = default;
        Temporary(Temporary&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
        Temporary& operator=(Temporary&&) = delete;
        ~Temporary();
        const std::string& path() const { return path_; }
        bool empty() const { return path_.empty(); }
        void take(std::string path);  // unlinks the one held, if any
        void release() { path_.clear(); }
    private:
        std::string path_;
    };

private:
    friend void commit_together(const std::vector<AtomicFile*>& files);
    struct Installed;
    void create_named_temporary();
    // Puts the bytes at path_ (a device or FIFO: writes them through); `keep_old`: a regular file there is
    // first linked to a named temporary, which *installed keeps so that it can be put back.
    void install(bool keep_old, Installed* installed);
    std::string path_;
    Descriptor fd_;      // the temporary, holding its flock
    Temporary named_;    // the named temporary, once one exists
    bool unnamed_ = false;
    bool special_ = false;  // path_ is a device or FIFO: install() writes bytes_ through it
    std::vector<uint8_t> bytes_;
};

// Puts every file in place, or none: each is linked or renamed into place in turn (devices and FIFOs
// written through last), the old file of each kept under a named temporary until all are in place; when
// one fails, those already in place get their old files back (or are removed where there was none) and the
// OutputError is rethrown. Bytes written through a device or FIFO before a failure cannot be taken back.
// A process killed between two of the renames leaves some outputs new and some old, each whole, and the
// old ones' copies as temporaries for the next bake to remove.
void commit_together(const std::vector<AtomicFile*>& files);

// Removes the named temporaries of `path` (PATH.tmp-*) whose writer has died; returns how many.
int remove_stale_temporaries(const std::string& path);

}  // namespace seamless::bake
