// Reading OBJ sequences. Only `v` lines matter for a vertex sequence (faces come from the
// template), so frames are scanned with a small parser instead of building a full mesh each.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "FramePattern.h"
#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"
#include "parley/base/SequenceIO.h"

namespace fs = std::filesystem;

namespace parley {
namespace {

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string(), "cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

const char* skipBlanks(const char* p, const char* end) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    return p;
}

// Appends the x y z of every `v` line (extra components such as w or vertex colours ignored).
void parseVertices(const std::string& text, const std::string& path, std::vector<float>& out) {
    const char* p = text.data();
    const char* const end = p + text.size();
    std::size_t line = 0;
    while (p < end) {
        ++line;
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
        if (!eol) eol = end;
        const char* q = skipBlanks(p, eol);
        if (q + 1 < eol && q[0] == 'v' && (q[1] == ' ' || q[1] == '\t')) {
            q += 2;
            for (int k = 0; k < 3; ++k) {
                q = skipBlanks(q, eol);
                if (q < eol && *q == '+') ++q;
                float value = 0;
                const auto r = std::from_chars(q, eol, value);
                if (r.ec != std::errc() || (r.ptr < eol && !std::isspace(static_cast<unsigned char>(*r.ptr))))
                    throw Error(path, "line " + std::to_string(line) + ": malformed vertex (expected 'v x y z')");
                out.push_back(value);
                q = r.ptr;
            }
        }
        p = eol + 1;
    }
}

struct FrameFile {
    long number;
    fs::path path;
};

std::vector<FrameFile> framesOfFolder(const fs::path& folder) {
    std::map<long, fs::path> byNumber;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file() || !hasObjExtension(name) || name[0] == '.') continue;
        const std::string stem = name.substr(0, name.size() - 4);
        std::size_t digits = stem.size();
        while (digits > 0 && std::isdigit(static_cast<unsigned char>(stem[digits - 1]))) --digits;
        if (digits == stem.size() || stem.size() - digits > 9)
            throw Error(entry.path().string(), "OBJ in a sequence folder has no frame number at the end of its name");
        const long n = std::stol(stem.substr(digits));
        if (byNumber.count(n))
            throw Error(folder.string(), "two files for frame " + std::to_string(n) + ": " +
                                             byNumber[n].filename().string() + " and " + name);
        byNumber[n] = entry.path();
    }
    std::vector<FrameFile> out;
    for (auto& [n, p] : byNumber) out.push_back({n, p});
    return out;
}

std::vector<FrameFile> framesOfPattern(const FramePattern& pattern) {
    const fs::path folder = pattern.folder.empty() ? fs::path(".") : pattern.folder;
    if (!fs::is_directory(folder)) throw Error(pattern.display(), "folder " + folder.string() + " does not exist");
    std::map<long, fs::path> byNumber;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        const auto n = pattern.match(name);
        // At least the pattern's digits: face_####.obj takes face_0001.obj and face_12345.obj
        // (and a uniformly widened face_00001.obj), not face_1.obj.
        const std::size_t digits = name.size() - pattern.prefix.size() - pattern.suffix.size();
        if (!entry.is_regular_file() || !n || digits < std::size_t(pattern.width)) continue;
        if (byNumber.count(*n))
            throw Error(pattern.display(), "two files for frame " + std::to_string(*n) + ": " +
                                               byNumber[*n].filename().string() + " and " + name);
        byNumber[*n] = entry.path();
    }
    std::vector<FrameFile> out;
    for (auto& [n, p] : byNumber) out.push_back({n, p});
    return out;
}

}  // namespace

VertexSequence readObjSequence(const std::string& path, double fps, std::size_t expectedVertices) {
    std::vector<FrameFile> files;
    std::string where = path;
    if (auto pattern = parseFramePattern(path)) {
        files = framesOfPattern(*pattern);
        where = pattern->display();
    } else if (fs::is_directory(path)) {
        files = framesOfFolder(path);
    } else if (fs::is_regular_file(path)) {
        files.push_back({0, path});
    } else if (hasObjExtension(path)) {
        // "out/face.obj" names the sequence out/face_0001.obj ... as writeSequence makes it.
        FramePattern p;
        p.folder = fs::path(path).parent_path();
        const std::string file = fs::path(path).filename().string();
        p.prefix = file.substr(0, file.size() - 4) + "_";
        where = p.display();
        if (fs::is_directory(p.folder.empty() ? fs::path(".") : p.folder)) files = framesOfPattern(p);
    } else {
        throw Error(path, "no such file or folder");
    }
    if (files.empty()) throw Error(where, "no OBJ frames found");
    for (std::size_t i = 1; i < files.size(); ++i)
        if (files[i].number != files[i - 1].number + 1)
            throw Error(where, "frame " + std::to_string(files[i - 1].number + 1) +
                                   " is missing (sequence jumps from " + files[i - 1].path.filename().string() +
                                   " to " + files[i].path.filename().string() + ")");

    VertexSequence s;
    s.fps = fps;
    s.frames = files.size();
    std::vector<float> frame;
    for (std::size_t t = 0; t < files.size(); ++t) {
        const std::string file = files[t].path.string();
        frame.clear();
        parseVertices(slurp(files[t].path), file, frame);
        const std::size_t n = frame.size() / 3;
        if (n == 0) throw Error(file, "has no vertices");
        requireFinite(file, frame.data(), frame.size(), "vertex coordinates");
        if (t == 0) {
            if (expectedVertices > 0 && n != expectedVertices)
                throw Error(file, "has " + std::to_string(n) + " vertices, the template has " +
                                      std::to_string(expectedVertices));
            s.vertices = n;
            s.data.reserve(files.size() * n * 3);
        } else if (n != s.vertices) {
            throw Error(file, "has " + std::to_string(n) + " vertices, but " + files[0].path.filename().string() +
                                  " has " + std::to_string(s.vertices) + " (all frames need the same vertices)");
        }
        s.data.insert(s.data.end(), frame.begin(), frame.end());
    }
    return s;
}

}  // namespace parley
