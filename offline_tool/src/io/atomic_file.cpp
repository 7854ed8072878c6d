// atomic_file.cpp: O_TMPFILE + linkat (+ rename), or mkstemp + rename, in the destination's folder; the old
// files of a commit of several kept as hard links until all are in place; flock marks a temporary as alive
// (atomic_file.h).
#include "io/atomic_file.h"

#include "io/input_error.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <filesystem>
#include <system_error>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace seamless::bake {

namespace {

std::string folder_of(const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) {
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string temporary_prefix(const std::string& path) { return path + ".tmp-"; }

// SEAMLESS_TEST_STOP_AT (atomic_file.h): stops the process once, at the named point.
void stop_point(const char* point) {
    static bool stopped = false;
    const char* wanted = std::getenv("SEAMLESS_TEST_STOP_AT");
    if (stopped || !wanted || std::strcmp(wanted, point) != 0) return;
    stopped = true;
    raise(SIGSTOP);
}

bool named_temporaries_forced() {
    const char* mode = std::getenv("SEAMLESS_TEMPORARY");
    return mode && std::strcmp(mode, "named") == 0;
}

std::string proc_fd_path(int fd) { return "/proc/self/fd/" + std::to_string(fd); }

[[noreturn]] void output_error(const std::string& path, const std::string& what, int error) {
    throw OutputError(path, what + ": " + std::strerror(error));
}

// Writes all of `bytes`; stops half-way for the "writing" fault-injection point.
int write_all(int fd, const std::vector<uint8_t>& bytes) {
    size_t written = 0;
    const size_t half = bytes.size() / 2;
    bool halfway = false;
    while (written < bytes.size()) {
        const size_t chunk = !halfway && written < half ? half - written : bytes.size() - written;
        const ssize_t n = write(fd, bytes.data() + written, chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return n < 0 ? errno : EIO;
        written += static_cast<size_t>(n);
        if (!halfway && written >= half) {
            halfway = true;
            stop_point("writing");
        }
    }
    return 0;
}

void sync_folder(const std::string& path) {
    const int dir = open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0) return;  // best effort: the rename itself is already atomic
    fsync(dir);
    close(dir);
}

}  // namespace

int remove_stale_temporaries(const std::string& path) {
    const std::string folder = folder_of(path), prefix = name_of(temporary_prefix(path));
    DIR* dir = opendir(folder.c_str());
    if (!dir) return 0;
    int removed = 0;
    while (const dirent* entry = readdir(dir)) {
        const std::string name = entry->d_name;
        if (name.compare(0, prefix.size(), prefix) != 0 || name.size() == prefix.size()) continue;
        const std::string candidate = folder + "/" + name;
        const int fd = open(candidate.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
        if (fd < 0) continue;
        struct stat held, named;
        // Unlocked means its writer is gone; the name must still be the file we locked.
        if (flock(fd, LOCK_EX | LOCK_NB) == 0 && fstat(fd, &held) == 0 && S_ISREG(held.st_mode) &&
            lstat(candidate.c_str(), &named) == 0 && named.st_ino == held.st_ino && named.st_dev == held.st_dev &&
            unlink(candidate.c_str()) == 0)
            ++removed;
        close(fd);
    }
    closedir(dir);
    return removed;
}

AtomicFile::Descriptor::~Descriptor() { reset(-1); }

void AtomicFile::Descriptor::reset(int fd) {
    if (fd_ >= 0) close(fd_);
    fd_ = fd;
}

AtomicFile::Temporary::~Temporary() { take({}); }

void AtomicFile::Temporary::take(std::string path) {
    if (!path_.empty()) unlink(path_.c_str());
    path_ = std::move(path);
}

// What commit_together() needs to undo one file put in place: its old file (kept under a named temporary,
// and held with an flock so that no concurrent bake removes it as stale), or that nothing was there.
struct AtomicFile::Installed {
    std::string path;
    Temporary old;
    Descriptor old_lock;
    bool created = false;  // nothing was at `path`: undone by removing what was put there
    dev_t device = 0;
    ino_t inode = 0;       // the file put at `path`
    // Puts back what `path` held; false when that failed (the old file then stays under old.path()).
    bool restore() {
        if (!old.empty()) {
            if (rename(old.path().c_str(), path.c_str()) != 0) return false;
            old.release();
            return true;
        }
        struct stat now;
        if (created && lstat(path.c_str(), &now) == 0 && now.st_dev == device && now.st_ino == inode)
            return unlink(path.c_str()) == 0;
        return true;
    }
};

namespace {

// Links `source` under a fresh temporary name of `path` (PATH.tmp-XXXXXX), following `source` when it is a
// /proc/self/fd link; returns the name. Throws OutputError saying `what` failed.
std::string link_under_temporary_name(const std::string& source, const std::string& path, bool follow, const char* what) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        char suffix[16];
        std::snprintf(suffix, sizeof suffix, "%06x", static_cast<unsigned>(std::rand() ^ getpid() ^ attempt) & 0xffffffu);
        const std::string name = temporary_prefix(path) + suffix;
        if (linkat(AT_FDCWD, source.c_str(), AT_FDCWD, name.c_str(), follow ? AT_SYMLINK_FOLLOW : 0) == 0) return name;
        if (errno != EEXIST) output_error(path, what, errno);
    }
    throw OutputError(path, std::string(what) + " (every temporary name tried was taken)");
}

}  // namespace

void AtomicFile::create_named_temporary() {
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string pattern = temporary_prefix(path_) + "XXXXXX";
        const int fd = mkstemp(pattern.data());
        if (fd < 0) output_error(path_, "cannot create a file next to it", errno);
        fd_.reset(fd);
        named_.take(pattern);
        // Lock at once; if a concurrent cleanup took the name in between, the name no longer is this file
        // (and must not be unlinked as ours).
        struct stat held, named;
        if (flock(fd, LOCK_EX) == 0 && fstat(fd, &held) == 0 && lstat(pattern.c_str(), &named) == 0 &&
            held.st_ino == named.st_ino && held.st_dev == named.st_dev)
            return;
        named_.release();
        fd_.reset(-1);
    }
    throw OutputError(path_, "cannot create a temporary file next to it (its name keeps being removed)");
}

AtomicFile::AtomicFile(const std::string& path, const std::vector<uint8_t>& bytes) : path_(path) {
    struct stat st;
    if (lstat(path_.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
        std::error_code error;
        const std::filesystem::path target = std::filesystem::weakly_canonical(path_, error);
        if (error) output_error(path_, "cannot follow the link", error.value());
        path_ = target.string();
    }
    if (stat(path_.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) throw OutputError(path_, "is a directory, not a file name for the output");
        if (!S_ISREG(st.st_mode)) {
            special_ = true;
            bytes_ = bytes;
            return;
        }
    }
    remove_stale_temporaries(path_);
#ifdef O_TMPFILE
    if (!named_temporaries_forced() && access("/proc/self/fd", X_OK) == 0) {
        fd_.reset(open(folder_of(path_).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644));
        // Unsupported by the file system: EOPNOTSUPP, EISDIR (old kernels) or EINVAL; then the fallback.
        if (fd_.get() < 0 && errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)
            output_error(path_, "cannot create a file next to it", errno);
        if (fd_.get() >= 0) {
            unnamed_ = true;
            flock(fd_.get(), LOCK_EX);  // the lock travels with the inode to the name linkat gives it
        }
    }
#endif
    if (fd_.get() < 0) create_named_temporary();
    fchmod(fd_.get(), 0644);
    stop_point("created");
    if (const int error = write_all(fd_.get(), bytes)) output_error(path_, "cannot write", error);
    if (fsync(fd_.get()) != 0) output_error(path_, "cannot write", errno);
    stop_point("written");
}

void AtomicFile::install(bool keep_old, Installed* installed) {
    installed->path = path_;
    if (special_) {
        const int fd = open(path_.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0) output_error(path_, "cannot open", errno);
        const int error = write_all(fd, bytes_);
        close(fd);
        if (error) output_error(path_, "cannot write", error);
        return;
    }
    struct stat st;
    if (fstat(fd_.get(), &st) == 0) installed->device = st.st_dev, installed->inode = st.st_ino;
    if (unnamed_) {
        const std::string source = proc_fd_path(fd_.get());
        if (linkat(AT_FDCWD, source.c_str(), AT_FDCWD, path_.c_str(), AT_SYMLINK_FOLLOW) == 0) {
            installed->created = true;
            sync_folder(path_);
            return;
        }
        if (errno != EEXIST) output_error(path_, "cannot create", errno);
        // Something is there: link under a temporary name and rename that over it.
        named_.take(link_under_temporary_name(source, path_, true, "cannot create a file next to it"));
        stop_point("linked");
    }
    const bool existed = lstat(path_.c_str(), &st) == 0;
    installed->created = !existed;
    if (existed && keep_old && S_ISREG(st.st_mode)) {
        installed->old.take(link_under_temporary_name(path_, path_, false, "cannot keep the old file while the outputs are replaced"));
        installed->old_lock.reset(open(installed->old.path().c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK));
        if (installed->old_lock.get() >= 0) flock(installed->old_lock.get(), LOCK_EX | LOCK_NB);  // best effort
    }
    if (rename(named_.path().c_str(), path_.c_str()) != 0) output_error(path_, "cannot replace", errno);
    named_.release();
    sync_folder(path_);
}

void AtomicFile::commit() { commit_together({this}); }

void commit_together(const std::vector<AtomicFile*>& files) {
    std::vector<AtomicFile*> order;  // files, then devices and FIFOs (which cannot be undone)
    for (AtomicFile* file : files)
        if (!file->special_) order.push_back(file);
    for (AtomicFile* file : files)
        if (file->special_) order.push_back(file);
    std::vector<AtomicFile::Installed> done;
    done.reserve(order.size());
    for (size_t k = 0; k < order.size(); ++k) {
        AtomicFile::Installed installed;
        try {
            // The last one needs no copy of its old file: nothing after it can fail.
            order[k]->install(k + 1 < order.size(), &installed);
        } catch (...) {  // an OutputError, or anything else (std::bad_alloc): every file back as it was
            std::string unrestored;
            for (auto undo = done.rbegin(); undo != done.rend(); ++undo)
                if (!undo->restore()) {
                    unrestored += "; and " + undo->path + " could not be put back: its old bytes are in " + undo->old.path();
                    undo->old.release();
                }
            if (unrestored.empty()) throw;
            std::string problem = "cannot be put in place";
            try {
                throw;
            } catch (const OutputError& e) {
                problem = std::string(e.what()).substr(order[k]->path_.size() + 2);  // install() names path_ first
            } catch (...) {
            }
            throw OutputError(order[k]->path_, problem + unrestored);
        }
        done.push_back(std::move(installed));
        if (k == 0 && order.size() > 1) stop_point("renamed");
    }
    // Every file is in place: the old files' copies go with `done`.
}

}  // namespace seamless::bake
