#include "viewport/DeformingSurface.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "viewport/MeshGeometry.h"

namespace parley::widgets {

namespace {

// Uploads are merged across gaps this short (a few hundred bytes cost less than another call).
constexpr std::uint32_t kMergeGap = 64;
constexpr std::size_t kMaxRanges = 32;
// Past this share of moved vertices one full pass is cheaper than visiting the moved ones'
// neighbourhoods (on the 85k-vertex head the two cost the same at about 45%).
constexpr std::size_t kIncrementalPercent = 40;

std::uint32_t bits(float x) {
    std::uint32_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

}  // namespace

void DeformingSurface::setTopology(std::size_t vertexCount, const std::vector<std::uint32_t>& triangles) {
    vertexCount_ = vertexCount;
    triangles_ = triangles;
    const std::size_t faces = triangles_.size() / 3;
    cornerStart_.assign(vertexCount + 1, 0);
    for (std::size_t i = 0; i < faces * 3; ++i) ++cornerStart_[triangles_[i] + 1];
    for (std::size_t v = 0; v < vertexCount; ++v) cornerStart_[v + 1] += cornerStart_[v];
    cornerFaces_.resize(faces * 3);
    std::vector<std::uint32_t> fill(cornerStart_.begin(), cornerStart_.end() - 1);
    for (std::size_t i = 0; i < faces * 3; ++i) cornerFaces_[fill[triangles_[i]]++] = std::uint32_t(i / 3);
    positions_.clear();  // until the first frame
    normals_.clear();
    faceNormals_.assign(faces * 3, 0.f);
    faceStamp_.assign(faces, 0);
    faceNormalStamp_.assign(faces, 0);
    vertexStamp_.assign(vertexCount, 0);
    stamp_ = 0;
    fresh_ = true;
    changed_.clear();
}

void DeformingSurface::setIncremental(bool incremental) {
    incremental_ = incremental;
    fresh_ = true;
}

// Each vertex sums its incident face normals in ascending triangle order, with the expressions of
// computeVertexNormals, so the result is the full recomputation's to the bit. A face's normal is
// computed once per frame, by the first of its corners that needs it.
void DeformingSurface::gatherNormals(const std::vector<std::uint32_t>& vertices) {
    const float* p = positions_.data();
    for (std::uint32_t v : vertices) {
        float sx = 0.f, sy = 0.f, sz = 0.f;
        for (std::uint32_t k = cornerStart_[v]; k < cornerStart_[v + 1]; ++k) {
            const std::uint32_t f = cornerFaces_[k];
            float* n = &faceNormals_[std::size_t(f) * 3];
            if (faceNormalStamp_[f] != stamp_) {
                faceNormalStamp_[f] = stamp_;
                const std::uint32_t* t = &triangles_[std::size_t(f) * 3];
                const std::uint32_t a = t[0], b = t[1], c = t[2];
                const float ux = p[b * 3] - p[a * 3], uy = p[b * 3 + 1] - p[a * 3 + 1],
                            uz = p[b * 3 + 2] - p[a * 3 + 2];
                const float vx = p[c * 3] - p[a * 3], vy = p[c * 3 + 1] - p[a * 3 + 1],
                            vz = p[c * 3 + 2] - p[a * 3 + 2];
                n[0] = uy * vz - uz * vy;
                n[1] = uz * vx - ux * vz;
                n[2] = ux * vy - uy * vx;
            }
            sx += n[0];
            sy += n[1];
            sz += n[2];
        }
        float* q = &normals_[std::size_t(v) * 3];
        q[0] = sx;
        q[1] = sy;
        q[2] = sz;
        normaliseOrUp(q);
    }
}

const std::vector<VertexRange>& DeformingSurface::update(const float* positions) {
    const std::size_t n = vertexCount_;
    moved_.clear();
    bool full = fresh_ || !incremental_;
    for (std::uint32_t v = 0; v < n && !full; ++v) {  // bitwise: a NaN that stays NaN has not moved
        const float* a = &positions_[std::size_t(v) * 3];
        const float* b = positions + std::size_t(v) * 3;
        if ((bits(a[0]) ^ bits(b[0])) | (bits(a[1]) ^ bits(b[1])) | (bits(a[2]) ^ bits(b[2]))) {
            moved_.push_back(v);
            full = moved_.size() * 100 > n * kIncrementalPercent;
        }
    }
    changed_.clear();
    if (full) {
        positions_.assign(positions, positions + n * 3);
        computeVertexNormals(positions, n, triangles_, normals_);
        fresh_ = false;
        if (n > 0) changed_.push_back({0, std::uint32_t(n)});
        return changed_;
    }
    if (moved_.empty()) return changed_;
    for (std::uint32_t v : moved_)
        std::memcpy(&positions_[std::size_t(v) * 3], positions + std::size_t(v) * 3, 3 * sizeof(float));
    if (++stamp_ == 0) {  // wrapped: forget the old marks
        for (auto* marks : {&faceStamp_, &faceNormalStamp_, &vertexStamp_}) std::fill(marks->begin(), marks->end(), 0);
        stamp_ = 1;
    }
    // The moved vertices' triangles change their normals, and so do all of those triangles' corners.
    touched_.clear();
    for (std::uint32_t v : moved_)
        for (std::uint32_t k = cornerStart_[v]; k < cornerStart_[v + 1]; ++k) {
            const std::uint32_t f = cornerFaces_[k];
            if (faceStamp_[f] == stamp_) continue;
            faceStamp_[f] = stamp_;
            for (int c = 0; c < 3; ++c) vertexStamp_[triangles_[std::size_t(f) * 3 + c]] = stamp_;
        }
    for (std::uint32_t v = 0; v < n; ++v)  // in order, without sorting
        if (vertexStamp_[v] == stamp_) touched_.push_back(v);
    gatherNormals(touched_);
    changed_ = mergeVertexRanges(touched_, kMergeGap, kMaxRanges);
    return changed_;
}

std::vector<VertexRange> mergeVertexRanges(const std::vector<std::uint32_t>& sorted, std::uint32_t gap,
                                           std::size_t maxRanges) {
    std::vector<VertexRange> ranges;
    for (gap = std::max<std::uint32_t>(gap, 1);; gap *= 2) {
        ranges.clear();
        for (std::uint32_t v : sorted) {
            if (!ranges.empty() && v < ranges.back().end + gap) ranges.back().end = std::max(ranges.back().end, v + 1);
            else ranges.push_back({v, v + 1});
        }
        if (ranges.size() <= std::max<std::size_t>(maxRanges, 1)) return ranges;
    }
}

}  // namespace parley::widgets
