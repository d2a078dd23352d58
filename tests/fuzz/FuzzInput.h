#pragma once
// What every fuzz target shares. Most of Parley's readers take a path, not bytes, so an input is
// written to one file per process (its pid in the folder name, so -jobs/-fork workers never share
// one) and the real reader opens it. The only acceptable failure is a parley::Error that names the
// file: any other exception escapes to libFuzzer, which reports it as a crash.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "parley/base/Error.h"

namespace parley::fuzz {

// The per-process folder, removed at exit (inputs that crash are saved by libFuzzer itself).
class InputFolder {
public:
    InputFolder() : path_(std::filesystem::temp_directory_path() / ("parley-fuzz-" + std::to_string(::getpid()))) {
        std::filesystem::create_directories(path_);
    }
    ~InputFolder() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// Writes the input to `<folder>/<name>` and returns that path; `name`'s extension picks the reader.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
    static const InputFolder folder;
    const std::string path = (folder.path() / name).string();
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file || (size > 0 && std::fwrite(data, 1, size, file) != size) || std::fclose(file) != 0) {
        std::perror(path.c_str());
        std::abort();  // the fuzzer's own disk, not the parser: stop rather than fuzz nothing
    }
    return path;
}

// A parley::Error must say which file it is about (house rule: errors name file and problem).
inline void requireNamesFile(const Error& error, const std::string& file) {
    if (std::string(error.what()).find(file) == std::string::npos) {
        std::fprintf(stderr, "parley::Error does not name the file %s: %s\n", file.c_str(), error.what());
        std::abort();
    }
}

// Fails loudly (libFuzzer saves the input) when an invariant of a successful read does not hold.
inline void require(bool condition, const char* what) {
    if (!condition) {
        std::fprintf(stderr, "invariant broken: %s\n", what);
        std::abort();
    }
}

}  // namespace parley::fuzz
