#pragma once
// The targets that share a reader: every mesh format goes through readMesh, both point caches
// through their reader, and what a successful read promises is checked once here.
#include <cmath>

#include "FuzzInput.h"
#include "parley/base/MeshIO.h"
#include "parley/base/SequenceIO.h"

namespace parley::fuzz {

// readMesh on the input written as `name` (its extension picks the format): a mesh with vertices,
// finite coordinates and valid indices (readMesh validates them), or an Error naming the file.
inline int fuzzMesh(const std::uint8_t* data, std::size_t size, const char* name) {
    const std::string path = writeInput(data, size, name);
    try {
        const Mesh mesh = readMesh(path);
        require(mesh.vertexCount() > 0, "a mesh read has vertices");
        for (float v : mesh.positions) require(std::isfinite(v), "mesh coordinates are finite");
    } catch (const Error& e) {
        requireNamesFile(e, path);
    }
    return 0;
}

// A point-cache reader (readPc2 or readMdd) on the input: counts that match, a finite positive
// rate and finite positions, or an Error naming the file.
template <class Reader>
int fuzzPointCache(const std::uint8_t* data, std::size_t size, const char* name, Reader read) {
    const std::string path = writeInput(data, size, name);
    try {
        const VertexSequence s = read(path);
        require(s.vertices > 0, "a point cache has points");
        require(s.data.size() == s.frames * s.vertices * 3, "cache size matches frames x points");
        require(std::isfinite(s.fps) && s.fps > 0, "a point cache's rate is finite and positive");
        for (float v : s.data) require(std::isfinite(v), "point caches are finite");
    } catch (const Error& e) {
        requireNamesFile(e, path);
    }
    return 0;
}

}  // namespace parley::fuzz
