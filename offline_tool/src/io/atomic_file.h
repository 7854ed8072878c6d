// atomic_file.h: outputs appear whole or not at all.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace seamless::bake {

// A file written next to `path` under a temporary name, moved over `path` by commit(). Destroyed without
// commit() (an error, an exception, an interrupt), it removes the temporary and leaves `path` untouched.
class AtomicFile {
public:
    // Throws OutputError when the temporary cannot be created or written.
    AtomicFile(const std::string& path, const std::vector<uint8_t>& bytes);
    // An empty temporary for another writer to fill through temporary_path() before commit().
    explicit AtomicFile(const std::string& path);
    const std::string& temporary_path() const { return temporary_; }
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    void commit();  // throws OutputError

private:
    std::string path_, temporary_;
    bool committed_ = false;
};

}  // namespace seamless::bake
