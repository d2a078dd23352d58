#pragma once
// Atomic writes: data goes to a temporary file beside the target, is flushed, then renamed over
// it. A failed or cancelled write leaves no partial file and the previous file untouched.
#include <cstdio>
#include <string>

namespace parley {

class AtomicFile {
public:
    explicit AtomicFile(std::string target);  // opens "<target>.tmp-<random>"; throws on failure
    ~AtomicFile();                            // not committed: removes the temporary
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const void* data, std::size_t bytes);  // throws parley::Error naming the target
    void write(const std::string& text) { write(text.data(), text.size()); }
    void commit();  // flush, fsync, rename over the target
    const std::string& temporaryPath() const { return tmp_; }

private:
    std::string target_, tmp_;
    std::FILE* file_ = nullptr;
    bool committed_ = false;
};

// Convenience: the whole content at once.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace parley
