// atomic_file.cpp: O_TMPFILE + linkat (+ rename), or mkstemp + rename, in the destination's folder; flock
// marks a temporary as alive (atomic_file.h).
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

void AtomicFile::create_named_temporary() {
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string pattern = temporary_prefix(path_) + "XXXXXX";
        const int fd = mkstemp(pattern.data());
        if (fd < 0) output_error(path_, "cannot create a file next to it", errno);
        // Lock at once; if a concurrent cleanup took the name in between, the name no longer is this file.
        struct stat held, named;
        if (flock(fd, LOCK_EX) == 0 && fstat(fd, &held) == 0 && lstat(pattern.c_str(), &named) == 0 &&
            held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
            fd_ = fd;
            named_ = pattern;
            return;
        }
        close(fd);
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
    if (stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
        special_ = true;
        bytes_ = bytes;
        return;
    }
    remove_stale_temporaries(path_);
#ifdef O_TMPFILE
    if (!named_temporaries_forced() && access("/proc/self/fd", X_OK) == 0) {
        fd_ = open(folder_of(path_).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
        // Unsupported by the file system: EOPNOTSUPP, EISDIR (old kernels) or EINVAL; then the fallback.
        if (fd_ < 0 && errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)
            output_error(path_, "cannot create a file next to it", errno);
        if (fd_ >= 0) {
            unnamed_ = true;
            flock(fd_, LOCK_EX);  // the lock travels with the inode to the name linkat gives it
        }
    }
#endif
    if (fd_ < 0) create_named_temporary();
    fchmod(fd_, 0644);
    stop_point("created");
    if (const int error = write_all(fd_, bytes)) output_error(path_, "cannot write", error);
    if (fsync(fd_) != 0) output_error(path_, "cannot write", errno);
    stop_point("written");
}

AtomicFile::~AtomicFile() {
    if (!committed_ && !named_.empty()) unlink(named_.c_str());
    if (fd_ >= 0) close(fd_);
}

void AtomicFile::commit() {
    if (special_) {
        const int fd = open(path_.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0) output_error(path_, "cannot open", errno);
        const int error = write_all(fd, bytes_);
        close(fd);
        if (error) output_error(path_, "cannot write", error);
        committed_ = true;
        return;
    }
    if (unnamed_) {
        const std::string source = proc_fd_path(fd_);
        if (linkat(AT_FDCWD, source.c_str(), AT_FDCWD, path_.c_str(), AT_SYMLINK_FOLLOW) == 0) {
            committed_ = true;
            sync_folder(path_);
            return;
        }
        if (errno != EEXIST) output_error(path_, "cannot create", errno);
        // Something is there: link under a temporary name and rename that over it.
        for (int attempt = 0; attempt < 100 && named_.empty(); ++attempt) {
            char suffix[16];
            std::snprintf(suffix, sizeof suffix, "%06x", static_cast<unsigned>(std::rand() ^ getpid() ^ attempt) & 0xffffffu);
            const std::string name = temporary_prefix(path_) + suffix;
            if (linkat(AT_FDCWD, source.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) named_ = name;
            else if (errno != EEXIST) output_error(path_, "cannot create a file next to it", errno);
        }
        if (named_.empty()) throw OutputError(path_, "cannot create a temporary file next to it");
        stop_point("linked");
    }
    if (rename(named_.c_str(), path_.c_str()) != 0) output_error(path_, "cannot replace", errno);
    committed_ = true;
    sync_folder(path_);
}

}  // namespace seamless::bake
