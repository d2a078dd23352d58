// The viewport's level of detail (issue 17): its vertices are full-mesh vertices, so a deformed
// frame maps to it by indexing; it cuts the triangle count to the target without holes, cracks or
// flipped triangles; small meshes are left alone. And when the viewport counts its picture as moving.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <gtest/gtest.h>
#include <set>

#include "parley/base/Error.h"
#include "parley/synth/ProceduralHead.h"
#include "viewport/LevelOfDetail.h"
#include "viewport/MeshGeometry.h"
#include "viewport/MotionStream.h"

using namespace parley::widgets;

namespace {

const parley::Mesh& denseHead() {  // 21k vertices, closed and consistently wound
    static const parley::Mesh mesh = subdivideMidpoint(parley::synth::buildHead().mesh);
    return mesh;
}

const LevelOfDetail& denseHeadLod() {
    static const LevelOfDetail lod = LevelOfDetail::build(denseHead(), 6000);
    return lod;
}

// An open, wavy n x n grid of quads: its outer ring is a border.
parley::Mesh grid(int n) {
    parley::Mesh m;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            m.positions.insert(m.positions.end(), {float(x), float(y), 0.3f * std::sin(0.2f * float(x * y))});
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const auto a = std::uint32_t(y * n + x);
            m.addFace({a, a + 1, a + 1 + std::uint32_t(n), a + std::uint32_t(n)});
        }
    return m;
}

glm::vec3 at(const std::vector<float>& p, std::uint32_t v) { return {p[v * 3], p[v * 3 + 1], p[v * 3 + 2]}; }

}  // namespace

TEST(LevelOfDetail, MapsEachOfItsVerticesToASurvivingFullVertex) {
    const LevelOfDetail& lod = denseHeadLod();
    ASSERT_TRUE(lod.valid());
    const std::vector<std::uint32_t>& map = lod.fullVertices();
    ASSERT_EQ(map.size(), lod.mesh().vertexCount());
    EXPECT_EQ(lod.fullVertexCount(), denseHead().vertexCount());
    EXPECT_TRUE(std::is_sorted(map.begin(), map.end()));
    EXPECT_EQ(std::adjacent_find(map.begin(), map.end()), map.end());  // each full vertex once
    EXPECT_LT(map.back(), denseHead().vertexCount());
    for (std::size_t i = 0; i < map.size(); ++i)  // where it was: collapses do not move survivors
        ASSERT_EQ(at(lod.mesh().positions, std::uint32_t(i)), at(denseHead().positions, map[i])) << i;
}

TEST(LevelOfDetail, GathersADeformedFrameAndPerVertexValuesByIndex) {
    const LevelOfDetail& lod = denseHeadLod();
    const parley::Mesh& full = denseHead();
    std::vector<float> frame = full.positions, scalars(full.vertexCount());
    for (std::size_t v = 0; v < full.vertexCount(); ++v) {
        frame[v * 3 + 1] += 0.01f * std::sin(float(v));
        scalars[v] = float(v);
    }
    std::vector<float> gathered(lod.vertexCount() * 3);
    lod.gather(frame.data(), 3, gathered.data());
    const std::vector<float> gatheredScalars = lod.gather(scalars, 1);
    ASSERT_EQ(gatheredScalars.size(), lod.vertexCount());
    for (std::size_t i = 0; i < lod.vertexCount(); ++i) {
        const std::uint32_t v = lod.fullVertices()[i];
        ASSERT_EQ(at(gathered, std::uint32_t(i)), at(frame, v)) << i;
        ASSERT_EQ(gatheredScalars[i], float(v)) << i;
    }
    // An attribute the full mesh does not have (another size) is none on the LOD either.
    EXPECT_TRUE(lod.gather(std::vector<float>(7, 1.f), 1).empty());
    EXPECT_TRUE(lod.gather(std::vector<float>{}, 3).empty());
}

TEST(LevelOfDetail, CutsTheMeshToTheTargetKeepingItClosedAndTheRightWayOut) {
    const LevelOfDetail& lod = denseHeadLod();
    const RenderTopology full = buildRenderTopology(denseHead()), light = buildRenderTopology(lod.mesh());
    EXPECT_NEAR(double(lod.vertexCount()), 6000.0, 300.0);
    EXPECT_LT(light.triangles.size() * 3, full.triangles.size());  // 6k of 21k vertices: about 2/7 of the triangles
    // Still closed and consistently wound (no holes), and culled the same way (no face turned inside out).
    ASSERT_EQ(full.cull, RenderTopology::Cull::Back);
    EXPECT_EQ(light.cull, full.cull);
    // Triangles facing against the full mesh's surface normals at their corners: a few sit in the
    // full mesh's own creases (lips, eyelids); the LOD turns none over of its own.
    std::vector<float> normals;
    computeVertexNormals(denseHead().positions.data(), denseHead().vertexCount(), full.triangles, normals);
    auto againstSurface = [&](const std::vector<float>& p, const std::vector<std::uint32_t>& triangles,
                              const std::vector<std::uint32_t>* fullVertex) {
        int count = 0;
        for (std::size_t t = 0; t < triangles.size(); t += 3) {
            const std::uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
            const glm::vec3 n = glm::cross(at(p, b) - at(p, a), at(p, c) - at(p, a));
            glm::vec3 surface(0.f);
            for (std::uint32_t v : {a, b, c}) surface += at(normals, fullVertex ? (*fullVertex)[v] : v);
            if (glm::dot(n, surface) <= 0.f) ++count;
        }
        return count;
    };
    EXPECT_LE(againstSurface(lod.mesh().positions, light.triangles, &lod.fullVertices()),
              againstSurface(denseHead().positions, full.triangles, nullptr));
}

TEST(LevelOfDetail, KeepsEveryBorderVertexSoOpenMeshesGetNoCracks) {
    const int n = 60;
    const parley::Mesh open = grid(n);
    const LevelOfDetail lod = LevelOfDetail::build(open, 1000);
    ASSERT_TRUE(lod.valid());
    EXPECT_LT(lod.vertexCount(), open.vertexCount() / 2);
    const std::set<std::uint32_t> kept(lod.fullVertices().begin(), lod.fullVertices().end());
    for (int i = 0; i < n; ++i)
        for (int v : {i, (n - 1) * n + i, i * n, i * n + n - 1}) EXPECT_TRUE(kept.count(std::uint32_t(v))) << v;
}

TEST(LevelOfDetail, PutsBackFacesOpenMeshRefused) {
    parley::Mesh open = grid(40);
    // A fin on an inner edge: a third face there is non-manifold, which OpenMesh will not take.
    open.positions.insert(open.positions.end(), {20.5f, 20.f, 5.f});
    const std::uint32_t tip = std::uint32_t(open.vertexCount() - 1), a = 20 * 40 + 20, b = a + 1;
    open.addFace({a, b, tip});
    const LevelOfDetail lod = LevelOfDetail::build(open, 400);
    ASSERT_TRUE(lod.valid());
    const auto& map = lod.fullVertices();
    auto index = [&](std::uint32_t full) {
        const auto it = std::lower_bound(map.begin(), map.end(), full);
        return it != map.end() && *it == full ? std::int64_t(it - map.begin()) : -1;
    };
    ASSERT_GE(index(tip), 0);
    ASSERT_GE(index(a), 0);
    ASSERT_GE(index(b), 0);
    const parley::Mesh& m = lod.mesh();
    bool found = false;
    for (std::size_t f = 0; f < m.faceCount(); ++f) {
        std::set<std::int64_t> corners(m.faceVertices.begin() + m.faceStart[f],
                                       m.faceVertices.begin() + m.faceStart[f + 1]);
        found |= corners == std::set<std::int64_t>{index(a), index(b), index(tip)};
    }
    EXPECT_TRUE(found);
}

TEST(LevelOfDetail, LeavesSmallMeshesAndMeshesWithoutFacesAlone) {
    const parley::Mesh head = parley::synth::buildHead().mesh;  // 5k vertices: fast enough in full
    EXPECT_FALSE(LevelOfDetail::worthBuilding(head));
    EXPECT_FALSE(LevelOfDetail::worthBuilding(denseHead()));  // 21k: 100 fps on llvmpipe in full
    EXPECT_FALSE(LevelOfDetail::build(head, 4500).valid());   // would not remove a quarter
    parley::Mesh points;
    points.positions.assign(3 * 40000, 0.f);
    EXPECT_FALSE(LevelOfDetail::worthBuilding(points));
    EXPECT_FALSE(LevelOfDetail::build(points, 1000).valid());
}

TEST(LevelOfDetail, StopsWhenCancelled) {
    std::atomic<bool> cancel{true};
    const parley::Progress progress({}, &cancel);
    EXPECT_THROW(LevelOfDetail::build(denseHead(), 6000, progress), parley::Cancelled);
}

TEST(MotionStream, ChangesInQuickSuccessionAreMotionUntilItSettles) {
    MotionStream s(100);
    EXPECT_FALSE(s.moving());
    s.change(1000);
    EXPECT_FALSE(s.moving());  // a single step is drawn in full at once
    s.change(1033);
    EXPECT_TRUE(s.moving());
    s.change(1066);
    EXPECT_TRUE(s.moving());
    s.settle();
    EXPECT_FALSE(s.moving());
    s.change(1099);  // after a settle, the first change is a step again however soon it comes
    EXPECT_FALSE(s.moving());
    s.change(5000);  // long after the last: a step
    EXPECT_FALSE(s.moving());
}
