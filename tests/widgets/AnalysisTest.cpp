// The pure computations behind the panels: waveform summaries, regional gains, W element
// statistics, the camera and the per-frame geometry.
#include <cmath>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <random>

#include "engine/RegionalGains.h"
#include "inspector/ElementStats.h"
#include "library/LibraryClip.h"
#include "timeline/WaveformSummary.h"
#include "viewport/Camera.h"
#include "viewport/MeshGeometry.h"

using namespace parley::widgets;

TEST(WaveformSummary, ColumnsMatchBruteForceAtEveryZoom) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    std::vector<float> s(16000 * 3 + 123);
    for (float& x : s) x = u(rng) * 0.5f;
    s[20000] = 0.99f;  // a peak that every level must keep
    const WaveformSummary w(s, 16000);
    EXPECT_GT(w.levelCount(), 8u);
    EXPECT_EQ(w.level(w.levelCount() - 1).size(), 1u);
    EXPECT_FLOAT_EQ(w.level(w.levelCount() - 1)[0].hi, 0.99f);
    for (int columns : {7, 100, 1500, 40000}) {
        const double t0 = 0.3, t1 = 2.9;
        const auto cols = w.columns(t0, t1, columns);
        ASSERT_EQ(int(cols.size()), columns);
        float hi = -2.f;
        for (const auto& c : cols) hi = std::max(hi, c.hi);
        EXPECT_FLOAT_EQ(hi, 0.99f) << columns << " columns";
        // Each column bounds the raw samples it covers (it may reach a little wider, never narrower).
        for (int c = 0; c < columns; c += std::max(1, columns / 13)) {
            const long long a = (long long)std::ceil((t0 + (t1 - t0) * c / columns) * 16000);
            const long long b = (long long)std::floor((t0 + (t1 - t0) * (c + 1) / columns) * 16000);
            for (long long i = a; i < b; ++i) {
                EXPECT_LE(cols[c].lo, s[i]);
                EXPECT_GE(cols[c].hi, s[i]);
            }
        }
    }
    const auto outside = w.columns(10.0, 11.0, 10);  // past the end: empty spans
    for (const auto& c : outside) EXPECT_LT(c.hi, c.lo);
}

TEST(RegionalGains, ElementsAndPaintedRegions) {
    // 3 elements over 4 vertices: #0 only on vertex 0, #1 spread evenly, #2 only on vertex 3.
    const std::vector<float> m = {1, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 2};
    EXPECT_EQ(elementGainsFor({}, m, 3, 4), (std::vector<float>{1, 1, 1}));
    RegionAdjustment chosen;
    chosen.elements = {2, 7};  // 7 is out of range: ignored
    chosen.gain = 0.5;
    EXPECT_EQ(elementGainsFor({chosen}, m, 3, 4), (std::vector<float>{1, 1, 0.5f}));
    RegionAdjustment painted;
    painted.vertices = {0, 1};
    painted.gain = 1.5;
    const auto shares = regionShares(painted.vertices, m, 3, 4);
    EXPECT_FLOAT_EQ(shares[0], 1.f);
    EXPECT_FLOAT_EQ(shares[1], 0.5f);
    EXPECT_FLOAT_EQ(shares[2], 0.f);
    const auto g = elementGainsFor({painted, chosen}, m, 3, 4);
    EXPECT_FLOAT_EQ(g[0], 1.5f);   // wholly inside: full gain
    EXPECT_FLOAT_EQ(g[1], 1.25f);  // half inside: half the change
    EXPECT_FLOAT_EQ(g[2], 0.5f);   // outside the painting, scaled by the explicit adjustment
}

TEST(ElementStats, ConcentrationAndOrder) {
    const std::size_t n = 100;
    std::vector<float> m(3 * n, 0.f);
    m[0 * n + 5] = 2.f;                                       // #0: one vertex
    for (std::size_t v = 0; v < n; ++v) m[1 * n + v] = 1.f;   // #1: everywhere
    for (std::size_t v = 0; v < 10; ++v) m[2 * n + v] = 1.f;  // #2: ten vertices
    std::vector<float> pos(3 * n, 0.f);
    for (std::size_t v = 0; v < n; ++v) pos[v * 3 + 1] = float(v);  // y = index
    const auto stats = elementStatistics(m, 3, n, pos.data());
    ASSERT_EQ(stats.size(), 3u);
    EXPECT_FLOAT_EQ(stats[0].concentration, 0.01f);
    EXPECT_FLOAT_EQ(stats[1].concentration, 0.90f);
    EXPECT_FLOAT_EQ(stats[2].concentration, 0.09f);
    EXPECT_FLOAT_EQ(stats[0].centroid.y, 5.f);
    EXPECT_EQ(orderElements(stats, ElementOrder::Locality), (std::vector<int>{0, 2, 1}));
    EXPECT_EQ(orderElements(stats, ElementOrder::Position), (std::vector<int>{1, 0, 2}));  // highest centroid first
}

TEST(Camera, FramesAndOrbits) {
    Camera cam;
    cam.frame(glm::vec3(1, 2, 3), 0.1f);
    EXPECT_NEAR(glm::length(cam.eye() - glm::vec3(1, 2, 3)), cam.distance(), 1e-5);
    EXPECT_GT(cam.eye().z, 3.f);  // front view looks from +Z
    // The framed sphere's edge projects inside the image.
    const glm::mat4 mvp = cam.projection(1.f) * cam.view();
    const glm::vec4 edge = mvp * glm::vec4(1.1f, 2.f, 3.f, 1.f);
    EXPECT_LT(std::abs(edge.x / edge.w), 1.f);
    const float d = cam.distance();
    cam.orbit(100, 0);
    EXPECT_NEAR(glm::length(cam.eye() - cam.target()), d, 1e-5);
    EXPECT_NE(cam.yaw(), 0.f);
    cam.orbit(0, 100000);  // pitch is limited short of the pole
    EXPECT_LT(cam.pitch(), 1.571f);
    cam.setView(Camera::View::Right);
    EXPECT_GT(cam.eye().x, 1.f + 0.9f * d);
    cam.zoom(2);
    EXPECT_LT(cam.distance(), d);
}

TEST(MeshGeometry, TopologyNormalsAndMotion) {
    parley::Mesh quad;
    quad.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    quad.addFace({0, 1, 2, 3});
    const RenderTopology t = buildRenderTopology(quad);
    EXPECT_EQ(t.triangles.size(), 6u);  // a fan of two triangles
    EXPECT_EQ(t.edges.size(), 8u);      // four polygon edges, not the diagonal
    std::vector<float> n;
    computeVertexNormals(quad.positions.data(), 4, t.triangles, n);
    for (int v = 0; v < 4; ++v) EXPECT_FLOAT_EQ(n[v * 3 + 2], 1.f);

    const parley::Mesh fine = subdivideMidpoint(quad);
    EXPECT_EQ(fine.vertexCount(), 9u);  // 4 corners + 5 edge midpoints (incl. the diagonal)
    EXPECT_EQ(fine.faceCount(), 8u);

    parley::VertexSequence s(4, 2, 30.0);
    for (std::size_t f = 0; f < 4; ++f) s.frame(f)[3] = (f % 2) ? 1.f : -1.f;  // vertex 1 swings in x
    const auto m = motionMagnitude(s);
    EXPECT_FLOAT_EQ(m[0], 0.f);
    EXPECT_FLOAT_EQ(m[1], 1.f);
    const QVector<float> spark = motionSparkline(s, 4);
    ASSERT_EQ(spark.size(), 4);
    EXPECT_FLOAT_EQ(spark[0], 1.f);
}

TEST(MeshGeometry, CullsOnlyClosedConsistentlyWoundMeshes) {
    // A unit cube, quads wound counter-clockwise seen from outside.
    parley::Mesh cube;
    cube.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    const std::vector<std::vector<std::uint32_t>> faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                           {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    auto add = [](parley::Mesh& m, const std::vector<std::uint32_t>& face) {
        if (m.faceStart.empty()) m.faceStart.push_back(0);
        m.faceVertices.insert(m.faceVertices.end(), face.begin(), face.end());
        m.faceStart.push_back(std::uint32_t(m.faceVertices.size()));
    };
    for (const auto& f : faces) add(cube, f);
    EXPECT_EQ(buildRenderTopology(cube).cull, RenderTopology::Cull::Back);

    parley::Mesh inverted;  // the same cube wound the other way: its front faces point inwards
    inverted.positions = cube.positions;
    for (const auto& f : faces) add(inverted, {f.rbegin(), f.rend()});
    EXPECT_EQ(buildRenderTopology(inverted).cull, RenderTopology::Cull::Front);

    parley::Mesh open;  // one side missing: the inside can be seen
    open.positions = cube.positions;
    for (std::size_t i = 1; i < faces.size(); ++i) add(open, faces[i]);
    EXPECT_EQ(buildRenderTopology(open).cull, RenderTopology::Cull::None);

    parley::Mesh mixed;  // closed, but one face wound against the others
    mixed.positions = cube.positions;
    for (std::size_t i = 0; i < faces.size(); ++i)
        add(mixed, i == 2 ? std::vector<std::uint32_t>(faces[i].rbegin(), faces[i].rend()) : faces[i]);
    EXPECT_EQ(buildRenderTopology(mixed).cull, RenderTopology::Cull::None);
}
