// OBJ sequences: one Wavefront OBJ per frame with the template's faces, UVs, groups and materials,
// numbered so that Blender's and Houdini's sequence importers pick them up (name_0001.obj,
// name_0002.obj, ...).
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

#include "FrameSpan.h"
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

// Removes the staging folder unless the frames were moved out of it.
struct StagingFolder {
    fs::path path;
    ~StagingFolder() {
        std::error_code ec;
        if (!path.empty()) fs::remove_all(path, ec);
    }
};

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
    if (std::fclose(f) != 0 || !ok) throw Error(path.string(), std::string("write failed (") + std::strerror(ok ? errno : writeErr) + ")");
}

void syncFileSystemOf(const fs::path& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    const int rc = ::syncfs(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0) throw Error(folder.string(), std::string("cannot flush the frames to disk (") + std::strerror(err) + ")");
}

}  // namespace

void writeObjSpan(const FramePattern& pattern, const FrameSpan& span, const Mesh& topology, long firstNumber,
                  const Progress& progress) {
    fs::path folder = fs::absolute(pattern.folder.empty() ? fs::path(".") : pattern.folder).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();  // "out/" -> "out"
    const std::string where = pattern.display();
    if (topology.vertexCount() != span.vertices)
        throw Error(where, "the sequence has " + std::to_string(span.vertices) + " vertices, the template has " +
                               std::to_string(topology.vertexCount()));
    if (firstNumber < 0) throw Error(where, "frame numbers must not be negative");
    const long lastNumber = firstNumber + long(span.frames) - 1;
    const int width = std::max(pattern.width, digitsOf(std::max(lastNumber, 0L)));
    const ObjTopology faces = topologyText(topology, where);

    std::error_code ec;
    const bool folderExisted = fs::exists(folder, ec);
    if (folderExisted && !fs::is_directory(folder)) throw Error(folder.string(), "exists and is not a folder");
    if (!folderExisted) {
        fs::create_directories(folder.parent_path(), ec);
        if (ec) throw Error(folder.parent_path().string(), "cannot create folder (" + ec.message() + ")");
    }
    // Staging lives on the same file system as the target so the final moves are renames.
    StagingFolder staging;
    staging.path = folderExisted ? folder / (".parley-staging-" + randomTag())
                                 : folder.parent_path() / ("." + folder.filename().string() + ".parley-staging-" + randomTag());
    if (!fs::create_directory(staging.path, ec) || ec)
        throw Error(staging.path.string(), "cannot create staging folder (" + ec.message() + ")");

    std::vector<std::string> names;
    names.reserve(span.frames);
    for (std::size_t t = 0; t < span.frames; ++t) {
        progress.checkCancelled();
        names.push_back(pattern.name(firstNumber + long(t), width));
        writeStagedFile(staging.path / names.back(), frameText(span.frame(t), span.vertices, faces));
        progress.report(double(t + 1) / double(span.frames), names.back());
    }
    progress.checkCancelled();
    syncFileSystemOf(staging.path);

    if (!folderExisted) {
        fs::rename(staging.path, folder, ec);
        if (ec) throw Error(folder.string(), "cannot move the finished frames into place (" + ec.message() + ")");
        staging.path.clear();
        return;
    }
    for (const auto& name : names) {
        fs::rename(staging.path / name, folder / name, ec);
        if (ec) throw Error((folder / name).string(), "cannot move the finished frame into place (" + ec.message() + ")");
    }
    // Frames of an earlier, longer export under the same name would otherwise be played after
    // the new ones by every sequence importer.
    const std::set<std::string> written(names.begin(), names.end());
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string file = entry.path().filename().string();
        if (entry.is_regular_file() && pattern.match(file) && !written.count(file)) fs::remove(entry.path(), ec);
    }
}

void writeObjSequence(const std::string& folder, const std::string& baseName, const VertexSequence& s,
                      const Mesh& topology, const Progress& progress) {
    checkSequenceShape(folder, s);
    FramePattern pattern;
    pattern.folder = folder;
    pattern.prefix = baseName + "_";
    writeObjSpan(pattern, FrameSpan::of(s), topology, 1, progress);
}

}  // namespace parley
