// atomic_file.cpp: mkstemp in the destination's folder, write, fsync, rename (POSIX).
#include "io/atomic_file.h"

#include "io/input_error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace seamless::bake {

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
    std::string pattern = path + ".tmp-XXXXXX";
    const int fd = mkstemp(pattern.data());
    if (fd < 0) throw OutputError(path, std::string("cannot create a file next to it: ") + std::strerror(errno));
    fchmod(fd, 0644);
    close(fd);
    temporary_ = pattern;
}

// Delegates the temporary's creation, so a throw below runs the destructor, which removes it.
AtomicFile::AtomicFile(const std::string& path, const std::vector<uint8_t>& bytes) : AtomicFile(path) {
    const int fd = open(temporary_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) throw OutputError(path, std::string("cannot write: ") + std::strerror(errno));
    const auto fail = [&](int error) {
        close(fd);
        throw OutputError(path, std::string("cannot write: ") + std::strerror(error));
    };
    size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(n < 0 ? errno : EIO);
        written += static_cast<size_t>(n);
    }
    if (fsync(fd) != 0) fail(errno);
    if (close(fd) != 0) throw OutputError(path, std::string("cannot write: ") + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (!committed_ && !temporary_.empty()) unlink(temporary_.c_str());
}

void AtomicFile::commit() {
    if (rename(temporary_.c_str(), path_.c_str()) != 0)
        throw OutputError(path_, std::string("cannot replace: ") + std::strerror(errno));
    committed_ = true;
}

}  // namespace seamless::bake
