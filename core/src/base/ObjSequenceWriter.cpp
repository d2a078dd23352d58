// OBJ sequences: one Wavefront OBJ per frame with the template's faces, UVs, groups and materials,
// numbered so that Blender's and Houdini's sequence importers pick them up (name_0001.obj,
// name_0002.obj, ...). Frames are written one by one into a staging folder beside the target;
// on commit a new folder is renamed into place, and a folder that holds only frames of this
// sequence is swapped with the staging folder in one renameat2(RENAME_EXCHANGE), so readers and
// a kill at any point see either every old frame or every new one.
// Written as text directly: the faces block is formatted once and reused for every frame, and
// positions use the shortest decimal that reads back to the same float (std::to_chars).
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <random>
#include <set>
#include <signal.h>
#include <stdio.h>

#include "FrameSpan.h"
#include "SequenceSink.h"
#include "base/MeshFormats.h"
#include "parley/base/Error.h"
#include "parley/base/SequenceIO.h"

namespace fs = std::filesystem;

namespace parley {
namespace {

void appendFloat(std::string& out, float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

// "mtllib" (as the header) and the "vt", "g", "usemtl" and "f" lines, shared by every frame, so a
// character keeps its UVs, parts and materials in every exported frame.
struct ObjTopology {
    std::string header, body;
};

ObjTopology topologyText(const Mesh& m, const std::string& where) {
    meshio::validateMesh(where, m);
    ObjTopology out;
    meshio::appendObjMaterialLibrary(out.header, m);
    meshio::appendObjTopology(out.body, m);
    return out;
}

std::string frameText(const float* p, std::size_t vertices, const ObjTopology& topology) {
    std::string out;
    out.reserve(vertices * 36 + topology.header.size() + topology.body.size() + 32);
    out += "# Parley vertex sequence frame\n";
    out += topology.header;
    for (std::size_t i = 0; i < vertices; ++i) {
        out += "v ";
        appendFloat(out, p[3 * i]);
        out += ' ';
        appendFloat(out, p[3 * i + 1]);
        out += ' ';
        appendFloat(out, p[3 * i + 2]);
        out += '\n';
    }
    out += topology.body;
    return out;
}

std::string randomTag() {
    std::mt19937_64 rng{std::random_device{}()};
    return std::to_string(rng() % 1000000000ull);
}

int digitsOf(long n) { return int(std::to_string(n).size()); }

// Frames inside the private staging folder need no temporary-and-rename of their own; their
// durability comes from one syncfs() before they are moved into place, which costs one journal
// commit instead of one per frame (per-frame fsync made a 300-frame export ~8x slower).
void writeStagedFile(const fs::path& path, const std::string& text) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw Error(path.string(), std::string("cannot create (") + std::strerror(errno) + ")");
    errno = 0;
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const int writeErr = errno;
    if (std::fclose(f) != 0 || !ok)
        throw Error(path.string(), std::string("write failed (") + std::strerror(ok ? errno : writeErr) + ")");
}

void syncFileSystemOf(const fs::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    const int rc = ::syncfs(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0)
        throw Error(folder.string(), std::string("cannot flush the frames to disk (") + std::strerror(err) + ")");
}

// The staging folder of `folder` is its hidden sibling ".NAME.parley-staging-PID-N"; after a swap
// it holds the old frames until they are removed. A writer killed mid-export leaves it behind (up
// to the size of the export); the next export of the same folder removes those whose process is
// gone.
std::string stagingPrefix(const fs::path& folder) { return "." + folder.filename().string() + ".parley-staging-"; }

fs::path stagingPath(const fs::path& folder) {
    return folder.parent_path() / (stagingPrefix(folder) + std::to_string(::getpid()) + "-" + randomTag());
}

bool writerIsGone(const std::string& name, std::size_t pidAt) {
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + pidAt, &end, 10);
    if (pid <= 0 || !end || *end != '-') return false;  // not one of ours
    return ::kill(pid_t(pid), 0) != 0 && errno != EPERM;
}

void removeStaleSiblings(const fs::path& folder) {
    std::error_code ec;
    const std::string prefix = stagingPrefix(folder);
    for (const auto& entry : fs::directory_iterator(folder.parent_path(), ec)) {
        const std::string name = entry.path().filename().string();
        if (name.compare(0, prefix.size(), prefix) == 0 && writerIsGone(name, prefix.size()))
            fs::remove_all(entry.path(), ec);
    }
    // Earlier versions staged inside the folder, without a process id.
    if (fs::is_directory(folder, ec))
        for (const auto& entry : fs::directory_iterator(folder, ec)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind(".parley-staging-", 0) == 0 && name.find('-', 16) == std::string::npos)
                fs::remove_all(entry.path(), ec);
        }
}

// True when every entry of `folder` is a frame of `pattern`: only then may the whole folder be
// swapped out (anything else in it, a material library or the user's own files, must stay).
bool holdsOnlyFrames(const fs::path& folder, const FramePattern& pattern) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (!entry.is_regular_file() || !pattern.match(entry.path().filename().string())) return false;
    return !ec;
}

void syncFolder(const fs::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

class ObjSink : public SequenceSink {
public:
    ObjSink(const FramePattern& pattern, std::size_t frames, std::size_t vertices, const Mesh& topology,
            long firstNumber)
        : pattern_(pattern), vertices_(vertices), firstNumber_(firstNumber) {
        folder_ = fs::absolute(pattern.folder.empty() ? fs::path(".") : pattern.folder).lexically_normal();
        if (folder_.filename().empty()) folder_ = folder_.parent_path();  // "out/" -> "out"
        const std::string where = pattern.display();
        if (topology.vertexCount() != vertices)
            throw Error(where, "the sequence has " + std::to_string(vertices) + " vertices, the template has " +
                                   std::to_string(topology.vertexCount()));
        if (firstNumber < 0) throw Error(where, "frame numbers must not be negative");
        width_ = std::max(pattern.width, digitsOf(std::max(firstNumber + long(frames) - 1, 0L)));
        faces_ = topologyText(topology, where);

        std::error_code ec;
        folderExisted_ = fs::exists(folder_, ec);
        if (folderExisted_ && !fs::is_directory(folder_)) throw Error(folder_.string(), "exists and is not a folder");
        if (!folderExisted_) {
            fs::create_directories(folder_.parent_path(), ec);
            if (ec) throw Error(folder_.parent_path().string(), "cannot create folder (" + ec.message() + ")");
        }
        removeStaleSiblings(folder_);
        // Beside the target, so the final moves are renames on one file system.
        staging_ = stagingPath(folder_);
        if (!fs::create_directory(staging_, ec) || ec)
            throw Error(staging_.string(), "cannot create staging folder (" + ec.message() + ")");
        names_.reserve(frames);
    }

    ~ObjSink() override {
        std::error_code ec;
        if (!staging_.empty()) fs::remove_all(staging_, ec);
    }

    void append(const float* frames, std::size_t count) override {
        for (std::size_t t = 0; t < count; ++t) {
            names_.push_back(pattern_.name(firstNumber_ + long(names_.size()), width_));
            writeStagedFile(staging_ / names_.back(), frameText(frames + t * vertices_ * 3, vertices_, faces_));
        }
    }

    void commit() override {
        syncFileSystemOf(staging_);
        std::error_code ec;
        if (!folderExisted_) {
            fs::rename(staging_, folder_, ec);
            if (ec) throw Error(folder_.string(), "cannot move the finished frames into place (" + ec.message() + ")");
            staging_.clear();
            syncFolder(folder_.parent_path());
            return;
        }
        if (holdsOnlyFrames(folder_, pattern_) && swapWithStaging()) return;
        moveFramesOneByOne();
    }

private:
    // One atomic exchange of the two folders; the old frames then sit in the staging path and go.
    // False where the file system cannot exchange (the frames are then moved one by one).
    bool swapWithStaging() {
        if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, folder_.c_str(), RENAME_EXCHANGE) != 0) {
            if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP || errno == EXDEV) return false;
            throw Error(folder_.string(),
                        std::string("cannot swap in the finished frames (") + std::strerror(errno) + ")");
        }
        syncFolder(folder_.parent_path());
        std::error_code ec;
        fs::remove_all(staging_, ec);  // killed before this ends, the next export removes the rest
        staging_.clear();
        return true;
    }

    // The folder holds other files too: the frames move in one by one, and frames of an earlier,
    // longer export under the same name go (every sequence importer would play them after ours).
    void moveFramesOneByOne() {
        std::error_code ec;
        for (const auto& name : names_) {
            fs::rename(staging_ / name, folder_ / name, ec);
            if (ec)
                throw Error((folder_ / name).string(),
                            "cannot move the finished frame into place (" + ec.message() + ")");
        }
        const std::set<std::string> written(names_.begin(), names_.end());
        for (const auto& entry : fs::directory_iterator(folder_, ec)) {
            const std::string file = entry.path().filename().string();
            if (entry.is_regular_file() && pattern_.match(file) && !written.count(file)) fs::remove(entry.path(), ec);
        }
    }

    FramePattern pattern_;
    std::size_t vertices_;
    long firstNumber_;
    int width_ = 4;
    ObjTopology faces_;
    fs::path folder_, staging_;
    bool folderExisted_ = false;
    std::vector<std::string> names_;
};

}  // namespace

std::unique_ptr<SequenceSink> makeObjSink(const FramePattern& pattern, std::size_t frames, std::size_t vertices,
                                          const Mesh& topology, long firstNumber) {
    return std::make_unique<ObjSink>(pattern, frames, vertices, topology, firstNumber);
}

void writeObjSequence(const std::string& folder, const std::string& baseName, const VertexSequence& s,
                      const Mesh& topology, const Progress& progress) {
    checkSequenceShape(folder, s);
    FramePattern pattern;
    pattern.folder = folder;
    pattern.prefix = baseName + "_";
    auto sink = makeObjSink(pattern, s.frames, s.vertices, topology, 1);
    for (std::size_t t = 0; t < s.frames; ++t) {
        progress.checkCancelled();
        sink->append(s.frame(t), 1);
        progress.report(double(t + 1) / double(s.frames), "frame " + std::to_string(t + 1));
    }
    progress.checkCancelled();
    sink->commit();
}

}  // namespace parley
