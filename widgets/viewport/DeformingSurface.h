#pragma once
// Positions and area-weighted vertex normals of a mesh whose topology stays and whose positions
// change every frame, and which vertices changed since the previous frame. A character's
// animation moves the face and leaves its head-rigid parts and the vertices faded to rest (hair,
// shoulders) exactly where they were, so only the vertices that moved and their one-ring get new
// normals, and only their ranges need uploading. The normals equal computeVertexNormals bit for
// bit: each vertex sums its incident triangles' normals in ascending order, with the same expressions.
#include <cstdint>
#include <vector>

namespace parley::widgets {

struct VertexRange {
    std::uint32_t begin = 0, end = 0;  // half-open
    bool operator==(const VertexRange& o) const { return begin == o.begin && end == o.end; }
};

class DeformingSurface {
public:
    void setTopology(std::size_t vertexCount, const std::vector<std::uint32_t>& triangles);
    // Incremental (default) or the path before issue 17: computeVertexNormals over the whole mesh
    // and everything reported changed every frame (kept for the viewport benchmark's comparison).
    void setIncremental(bool incremental);

    // Takes the frame's 3N positions. Returns the vertex ranges whose position or normal changed,
    // sorted, disjoint, with short gaps merged so that a few uploads cover them; everything on the
    // first frame after setTopology, nothing when the frame equals the previous one.
    const std::vector<VertexRange>& update(const float* positions);

    std::size_t vertexCount() const { return vertexCount_; }
    const std::vector<float>& positions() const { return positions_; }
    const std::vector<float>& normals() const { return normals_; }

private:
    void gatherNormals(const std::vector<std::uint32_t>& vertices);

    std::size_t vertexCount_ = 0;
    bool incremental_ = true, fresh_ = true;
    std::vector<std::uint32_t> triangles_;
    std::vector<std::uint32_t> cornerStart_, cornerFaces_;  // vertex -> incident triangles, ascending
    std::vector<float> positions_, normals_, faceNormals_;  // face normals: scratch, valid where stamped
    std::vector<std::uint32_t> faceStamp_, faceNormalStamp_, vertexStamp_;  // == stamp_: this frame's
    std::uint32_t stamp_ = 0;
    std::vector<std::uint32_t> moved_, touched_;
    std::vector<VertexRange> changed_;
};

// Sorted vertex indices as ranges, joining runs whose gap is shorter than `gap` and widening the
// gap until at most `maxRanges` remain (each range is one glBufferSubData call).
std::vector<VertexRange> mergeVertexRanges(const std::vector<std::uint32_t>& sortedVertices, std::uint32_t gap,
                                           std::size_t maxRanges);

}  // namespace parley::widgets
