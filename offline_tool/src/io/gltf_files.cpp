// gltf_files.cpp: see gltf_files.h.
#include "io/gltf_files.h"

#include "io/input_error.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace seamless::bake {

namespace {

namespace fs = std::filesystem;

// An open file descriptor, closed on every path out.
class Fd {
public:
    explicit Fd(int fd) : fd_(fd) {}
    ~Fd() {
        if (fd_ >= 0) close(fd_);
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

// Reads `size` bytes of `fd` into `out`; false with errno set (0: the file ended early).
bool read_exactly(int fd, unsigned char* out, size_t size) {
    size_t done = 0;
    while (done < size) {
        const ssize_t n = read(fd, out + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = 0;
            return false;
        }
        done += static_cast<size_t>(n);
    }
    return true;
}

std::string error_text(int error) { return error ? std::strerror(error) : "the file ended early (it changed while read?)"; }

// The URI with each %XX replaced by its byte, or false (malformed escape, NUL byte).
bool percent_decode(const std::string& uri, std::string* out) {
    auto hex = [](char c) {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    out->clear();
    for (size_t k = 0; k < uri.size(); ++k) {
        char c = uri[k];
        if (c == '%') {
            if (k + 2 >= uri.size()) return false;
            const int hi = hex(uri[k + 1]), lo = hex(uri[k + 2]);
            if (hi < 0 || lo < 0) return false;
            c = static_cast<char>(hi * 16 + lo);
            k += 2;
        }
        if (c == '\0') return false;
        out->push_back(c);
    }
    return true;
}

// The scheme of a URI reference ("file" in "file:///x"), or "" for a relative reference (RFC 3986, 3.1:
// a letter, then letters, digits, '+', '-' or '.', then ':' before any '/').
std::string scheme_of(const std::string& uri) {
    if (uri.empty() || !std::isalpha(static_cast<unsigned char>(uri[0]))) return {};
    for (size_t k = 1; k < uri.size(); ++k) {
        const unsigned char c = static_cast<unsigned char>(uri[k]);
        if (c == ':') return uri.substr(0, k);
        if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return {};
    }
    return {};
}

}  // namespace

std::vector<unsigned char> read_mesh_file(const std::string& path, uint64_t max_bytes) {
    // O_NONBLOCK: opening a FIFO without a writer returns at once (and is refused below) instead of blocking.
    const Fd fd(open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
    if (fd.get() < 0) throw InputError(path, std::string("cannot read the mesh file: ") + std::strerror(errno));
    struct stat st {};
    if (fstat(fd.get(), &st) != 0) throw InputError(path, std::string("cannot read the mesh file: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) throw InputError(path, "cannot read the mesh file: it is not a regular file (a FIFO, a device?)");
    const uint64_t size = static_cast<uint64_t>(st.st_size);
    if (size > max_bytes)
        throw InputError(path, "cannot read the mesh file: it has " + std::to_string(size) + " bytes, more than the " +
                                   std::to_string(max_bytes >> 20) + " MiB a glTF file may have");
    std::vector<unsigned char> bytes(static_cast<size_t>(size));
    if (!read_exactly(fd.get(), bytes.data(), bytes.size()))
        throw InputError(path, "cannot read the mesh file: " + error_text(errno));
    return bytes;
}

std::string resolve_buffer_uri(const std::string& gltf_path, const std::string& uri, const std::string& what) {
    const std::string named = what + ": its uri '" + uri + "'";
    const std::string scheme = scheme_of(uri);
    if (!scheme.empty())
        throw InputError(gltf_path, named + " has a scheme (" + scheme +
                                        ":); seamless-bake reads only files inside the glTF's folder, named by relative URIs");
    std::string decoded;
    if (!percent_decode(uri, &decoded)) throw InputError(gltf_path, named + " has a malformed %-escape or a NUL byte");
    const std::string shown = named + (decoded == uri ? "" : " (decoded: '" + decoded + "')");
    if (!decoded.empty() && decoded[0] == '/')
        throw InputError(gltf_path, shown + " is an absolute path; seamless-bake reads only files inside the glTF's folder");
    // Lexically, before any file is looked at: no ".." may climb above the folder.
    fs::path relative;
    int depth = 0;
    size_t start = 0;
    while (start <= decoded.size()) {
        const size_t end = std::min(decoded.find('/', start), decoded.size());
        const std::string part = decoded.substr(start, end - start);
        start = end + 1;
        if (part.empty() || part == ".") continue;
        if (part == "..") {
            if (--depth < 0)
                throw InputError(gltf_path, shown + " leaves the glTF's folder ('..'); seamless-bake reads only files inside it");
            relative = relative.parent_path();
            continue;
        }
        ++depth;
        relative /= part;
    }
    if (relative.empty()) throw InputError(gltf_path, shown + " names the glTF's folder, not a file");
    std::error_code error;
    fs::path folder = fs::path(gltf_path).parent_path();
    if (folder.empty()) folder = ".";
    const fs::path root = fs::canonical(folder, error);
    if (error) throw InputError(gltf_path, "cannot resolve the glTF's folder: " + error.message());
    const fs::path looked_for = root / relative;
    const fs::path file = fs::canonical(looked_for, error);
    if (error)
        throw InputError(gltf_path, shown + ": a file the glTF refers to cannot be read (" + looked_for.string() + ": " +
                                        error.message() + ")");
    // Symbolic links are followed, but must end inside the folder too.
    const std::string inside = root.string() == "/" ? "/" : root.string() + "/";
    if (file.string().compare(0, inside.size(), inside) != 0)
        throw InputError(gltf_path, shown + " leads through a symbolic link to " + file.string() + ", outside the glTF's folder " +
                                        root.string() + "; seamless-bake reads only files inside it");
    return file.string();
}

std::vector<unsigned char> read_buffer_file(const std::string& gltf_path, const std::string& file, uint64_t byte_length,
                                            const std::string& what) {
    const std::string named = what + " (" + file + ")";
    // O_NOFOLLOW: `file` is canonical; a link put in its place since is not followed.
    const Fd fd(open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOFOLLOW));
    if (fd.get() < 0)
        throw InputError(gltf_path, named + ": a file the glTF refers to cannot be read (" + std::strerror(errno) + ")");
    struct stat st {};
    if (fstat(fd.get(), &st) != 0)
        throw InputError(gltf_path, named + ": a file the glTF refers to cannot be read (" + std::strerror(errno) + ")");
    if (!S_ISREG(st.st_mode)) throw InputError(gltf_path, named + " is not a regular file (a directory, a FIFO, a device?)");
    if (static_cast<uint64_t>(st.st_size) != byte_length)
        throw InputError(gltf_path, named + " has " + std::to_string(st.st_size) + " bytes; its byteLength says " +
                                        std::to_string(byte_length));
    std::vector<unsigned char> bytes(static_cast<size_t>(byte_length));
    if (!read_exactly(fd.get(), bytes.data(), bytes.size()))
        throw InputError(gltf_path, named + ": a file the glTF refers to cannot be read (" + error_text(errno) + ")");
    return bytes;
}

}  // namespace seamless::bake
