#pragma once
// A fresh temporary folder per test, removed with everything in it when the test ends.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace parley::test {

class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag = "test") {
        std::random_device rd;
        path_ = std::filesystem::temp_directory_path() /
                ("parley-" + tag + "-" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    // Sorted names directly inside `sub` (default: the scratch folder itself), hidden ones too.
    std::vector<std::string> names(const std::string& sub = {}) const {
        std::vector<std::string> out;
        for (const auto& e : std::filesystem::directory_iterator(sub.empty() ? path_ : path_ / sub))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }

private:
    std::filesystem::path path_;
};

inline std::string readBytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void writeBytes(const std::filesystem::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

}  // namespace parley::test
