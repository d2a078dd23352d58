#include "FramePattern.h"

#include <cctype>

#include "parley/base/Error.h"

namespace parley {

std::string FramePattern::name(long number) const { return name(number, width); }

std::string FramePattern::name(long number, int digits) const {
    std::string n = std::to_string(number);
    if (int(n.size()) < digits) n.insert(0, std::size_t(digits) - n.size(), '0');
    return prefix + n + suffix;
}

std::optional<long> FramePattern::match(const std::string& filename) const {
    if (filename.size() <= prefix.size() + suffix.size()) return std::nullopt;
    if (filename.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
    if (filename.compare(filename.size() - suffix.size(), suffix.size(), suffix) != 0) return std::nullopt;
    const std::string digits = filename.substr(prefix.size(), filename.size() - prefix.size() - suffix.size());
    if (digits.size() > 9) return std::nullopt;
    for (char c : digits)
        if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    return std::stol(digits);
}

std::string FramePattern::display() const {
    return (folder / (prefix + std::string(std::size_t(width), '#') + suffix)).string();
}

std::optional<FramePattern> parseFramePattern(const std::string& path) {
    const std::filesystem::path p(path);
    const std::string file = p.filename().string();
    FramePattern pattern;
    pattern.folder = p.parent_path();
    const auto hash = file.find('#');
    const auto percent = file.find('%');
    if (hash == std::string::npos && percent == std::string::npos) return std::nullopt;
    if (hash != std::string::npos && percent != std::string::npos)
        throw Error(path, "frame pattern has both '#' and '%'");
    std::size_t begin = 0, end = 0;
    if (hash != std::string::npos) {
        begin = hash;
        end = file.find_first_not_of('#', hash);
        if (end == std::string::npos) end = file.size();
        pattern.width = int(end - begin);
    } else {
        // %d or %0Nd (printf style, as ffmpeg and Houdini spell it)
        begin = percent;
        std::size_t i = percent + 1;
        int width = 0;
        if (i < file.size() && file[i] == '0') ++i;
        const char* const usage = "frame pattern must use %d or %0Nd (e.g. face_%04d.obj)";
        while (i < file.size() && std::isdigit(static_cast<unsigned char>(file[i]))) {
            width = width * 10 + (file[i++] - '0');
            if (width > 9) throw Error(path, usage);  // checked per digit: a long N must not overflow
        }
        if (i >= file.size() || file[i] != 'd') throw Error(path, usage);
        end = i + 1;
        pattern.width = width > 0 ? width : 1;
    }
    pattern.prefix = file.substr(0, begin);
    pattern.suffix = file.substr(end);
    if (pattern.suffix.find_first_of("#%") != std::string::npos)
        throw Error(path, "frame pattern has more than one placeholder");
    return pattern;
}

bool hasObjExtension(const std::string& path) {
    if (path.size() < 4) return false;
    std::string ext = path.substr(path.size() - 4);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".obj";
}

}  // namespace parley
