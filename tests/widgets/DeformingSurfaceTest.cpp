// The viewport's per-frame geometry (issue 17): incremental normals equal a full recomputation
// bit for bit, the reported ranges cover every vertex whose data changed, and the partial
// midpoint subdivision keeps a closed head closed.
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

#include "parley/synth/ProceduralHead.h"
#include "viewport/DeformingSurface.h"
#include "viewport/MeshGeometry.h"

using namespace parley::widgets;

namespace {

const parley::Mesh& head() {
    static const parley::Mesh mesh = parley::synth::buildHead().mesh;
    return mesh;
}

// Moves the vertices within `radius` of vertex `centre` (a local, face-like region).
std::vector<float> bump(const std::vector<float>& rest, std::size_t centre, float radius, float amount) {
    std::vector<float> p = rest;
    const float* c = &rest[centre * 3];
    for (std::size_t v = 0; v < rest.size() / 3; ++v) {
        const float dx = rest[v * 3] - c[0], dy = rest[v * 3 + 1] - c[1], dz = rest[v * 3 + 2] - c[2];
        if (dx * dx + dy * dy + dz * dz < radius * radius) p[v * 3 + 2] += amount * std::cos(float(v));
    }
    return p;
}

bool bitwiseEqual(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

bool covered(const std::vector<VertexRange>& ranges, std::size_t v) {
    for (const VertexRange& r : ranges)
        if (v >= r.begin && v < r.end) return true;
    return false;
}

}  // namespace

TEST(DeformingSurface, IncrementalNormalsEqualFullRecomputation) {
    const parley::Mesh& mesh = head();
    const RenderTopology topo = buildRenderTopology(mesh);
    const std::size_t n = mesh.vertexCount();
    DeformingSurface s;
    s.setTopology(n, topo.triangles);
    const float radius = 0.02f;  // metres: a few percent of the head
    // First frame, a small bump (incremental), another elsewhere, everything (full), back to rest.
    const std::vector<std::vector<float>> frames = {mesh.positions, bump(mesh.positions, 100, radius, 0.003f),
                                                    bump(mesh.positions, 3000, radius, -0.002f),
                                                    bump(mesh.positions, 0, 10.f, 0.001f), mesh.positions};
    std::vector<float> previousPositions, previousNormals, expected;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        SCOPED_TRACE(f);
        const std::vector<VertexRange> ranges = s.update(frames[f].data());
        computeVertexNormals(frames[f].data(), n, topo.triangles, expected);
        EXPECT_TRUE(bitwiseEqual(s.positions(), frames[f]));
        EXPECT_TRUE(bitwiseEqual(s.normals(), expected));
        if (f == 0) {
            EXPECT_EQ(ranges, (std::vector<VertexRange>{{0, std::uint32_t(n)}}));
        } else {
            std::size_t changed = 0;
            for (std::size_t v = 0; v < n; ++v)
                if (std::memcmp(&previousPositions[v * 3], &frames[f][v * 3], 12) != 0 ||
                    std::memcmp(&previousNormals[v * 3], &expected[v * 3], 12) != 0) {
                    ++changed;
                    EXPECT_TRUE(covered(ranges, v)) << "vertex " << v;
                }
            EXPECT_GT(changed, 0u);
            if (f == 1 || f == 2) {  // local: a small part of the buffer is uploaded
                std::size_t uploaded = 0;
                for (const VertexRange& r : ranges) uploaded += r.end - r.begin;
                EXPECT_LT(uploaded, n / 4);
                EXPECT_LE(ranges.size(), 32u);
            }
        }
        for (std::size_t i = 1; i < ranges.size(); ++i)
            EXPECT_GT(ranges[i].begin, ranges[i - 1].end);  // sorted, disjoint
        previousPositions = frames[f];
        previousNormals = expected;
    }
    EXPECT_TRUE(s.update(mesh.positions.data()).empty());  // the same frame again: nothing to upload
}

TEST(DeformingSurface, LegacyPathUploadsEverythingEveryFrame) {
    const parley::Mesh& mesh = head();
    const RenderTopology topo = buildRenderTopology(mesh);
    DeformingSurface s;
    s.setTopology(mesh.vertexCount(), topo.triangles);
    s.setIncremental(false);
    const std::vector<float> moved = bump(mesh.positions, 100, 0.02f, 0.003f);
    std::vector<float> expected;
    for (const std::vector<float>* p : {&mesh.positions, &moved, &moved}) {
        EXPECT_EQ(s.update(p->data()), (std::vector<VertexRange>{{0, std::uint32_t(mesh.vertexCount())}}));
        computeVertexNormals(p->data(), mesh.vertexCount(), topo.triangles, expected);
        EXPECT_TRUE(bitwiseEqual(s.normals(), expected));
    }
}

TEST(DeformingSurface, DegenerateTrianglesAndIsolatedVertices) {
    // Vertex 3 is in no triangle, triangle 1 repeats a corner: both as computeVertexNormals.
    const std::vector<std::uint32_t> triangles = {0, 1, 2, 1, 1, 2};
    std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5};
    DeformingSurface s;
    s.setTopology(4, triangles);
    std::vector<float> expected;
    for (int f = 0; f < 3; ++f) {
        p[7] = 1.f + 0.25f * float(f);  // only vertex 2 moves
        s.update(p.data());
        computeVertexNormals(p.data(), 4, triangles, expected);
        EXPECT_TRUE(bitwiseEqual(s.normals(), expected));
    }
    EXPECT_FLOAT_EQ(s.normals()[3 * 3 + 2], 1.f);  // no faces: +z
}

TEST(DeformingSurface, MergesNearbyRangesAndCapsTheirNumber) {
    EXPECT_TRUE(mergeVertexRanges({}, 4, 8).empty());
    EXPECT_EQ(mergeVertexRanges({1, 2, 3, 10, 11, 200}, 4, 8),
              (std::vector<VertexRange>{{1, 4}, {10, 12}, {200, 201}}));
    EXPECT_EQ(mergeVertexRanges({1, 2, 3, 10, 11, 200}, 8, 8), (std::vector<VertexRange>{{1, 12}, {200, 201}}));
    // Too many ranges for the cap: the gap widens until they fit.
    EXPECT_EQ(mergeVertexRanges({1, 2, 3, 10, 11, 200}, 1, 2), (std::vector<VertexRange>{{1, 12}, {200, 201}}));
    EXPECT_EQ(mergeVertexRanges({0, 100, 200, 300}, 1, 1), (std::vector<VertexRange>{{0, 301}}));
}

TEST(MeshGeometry, PartialSubdivisionKeepsTheHeadClosed) {
    const parley::Mesh& mesh = head();
    const RenderTopology topo = buildRenderTopology(mesh);
    ASSERT_NE(topo.cull, RenderTopology::Cull::None);
    const std::size_t faces = topo.triangles.size() / 3;
    std::vector<char> refine(faces, 0);
    for (std::size_t f = 0; f < faces; f += 7) refine[f] = 1;  // scattered: the closure must fill in
    const parley::Mesh fine = subdivideMidpoint(mesh, refine);
    EXPECT_GT(fine.vertexCount(), mesh.vertexCount() + faces / 7);
    EXPECT_LT(fine.vertexCount(), mesh.vertexCount() + topo.edges.size() / 2);
    // Closed and consistently wound (every directed edge has its opposite) and on the same side.
    EXPECT_EQ(buildRenderTopology(fine).cull, topo.cull);
    for (std::size_t v = 0; v < mesh.vertexCount() * 3; ++v) EXPECT_EQ(fine.positions[v], mesh.positions[v]);

    const parley::Mesh all = subdivideMidpoint(mesh, std::vector<char>(faces, 1));
    const parley::Mesh whole = subdivideMidpoint(mesh);
    EXPECT_EQ(all.positions, whole.positions);
    EXPECT_EQ(all.faceVertices, whole.faceVertices);
    EXPECT_EQ(whole.vertexCount(), mesh.vertexCount() + topo.edges.size() / 2);
}
