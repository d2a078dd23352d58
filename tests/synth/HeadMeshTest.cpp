// The procedural head's mesh: size, closed consistent winding, outward orientation, openings
// designed as genuine slits, identity changing shape but not topology.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "parley/render/SoftwareRenderer.h"
#include "parley/synth/ProceduralHead.h"
#include "parley/synth/Random.h"

using namespace parley;
using namespace parley::synth;

namespace {

std::vector<std::uint32_t> triangles(const HeadModel& head) { return render::triangulate(head.mesh); }

Vec3 at(const std::vector<float>& p, std::uint32_t v) { return {p[3 * v], p[3 * v + 1], p[3 * v + 2]}; }

}  // namespace

TEST(HeadMesh, HasRealisticSizeAndOnlyTriangles) {
    const HeadModel head = buildHead();
    EXPECT_GE(head.mesh.vertexCount(), 3000u);
    EXPECT_LE(head.mesh.vertexCount(), 6000u);
    for (std::size_t f = 0; f < head.mesh.faceCount(); ++f)
        EXPECT_EQ(head.mesh.faceStart[f + 1] - head.mesh.faceStart[f], 3u);
    for (float x : head.mesh.positions) ASSERT_TRUE(std::isfinite(x));
    // Metres, an adult head: about 15 cm wide and 30+ cm from crown to neck.
    float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
    for (std::size_t v = 0; v < head.mesh.vertexCount(); ++v)
        for (int k = 0; k < 3; ++k)
            lo[k] = std::min(lo[k], head.mesh.positions[3 * v + k]),
            hi[k] = std::max(hi[k], head.mesh.positions[3 * v + k]);
    EXPECT_NEAR(hi[0] - lo[0], 0.155, 0.03);
    EXPECT_GT(hi[1] - lo[1], 0.28);
}

TEST(HeadMesh, EveryEdgeIsUsedOnceInEachDirection) {
    const HeadModel head = buildHead();
    const auto tris = triangles(head);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < tris.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = tris[t + k], b = tris[t + (k + 1) % 3];
            ASSERT_NE(a, b) << "degenerate triangle " << t / 3;
            ++directed[{a, b}];
        }
    for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1) << "edge " << edge.first << "->" << edge.second << " used " << count << " times";
        // Closed surface: the mouth and eye openings are closed by the cavity and eyeball sheets.
        ASSERT_EQ(directed.count({edge.second, edge.first}), 1u)
            << "boundary edge " << edge.first << "-" << edge.second;
    }
    // Euler characteristic of a sphere.
    const long v = long(head.mesh.vertexCount()), e = long(directed.size() / 2), f = long(tris.size() / 3);
    EXPECT_EQ(v - e + f, 2);
}

TEST(HeadMesh, FacesPointOutwards) {
    const HeadModel head = buildHead();
    const auto tris = triangles(head);
    double volume = 0;
    for (std::size_t t = 0; t < tris.size(); t += 3) {
        const Vec3 a = at(head.mesh.positions, tris[t]), b = at(head.mesh.positions, tris[t + 1]),
                   c = at(head.mesh.positions, tris[t + 2]);
        volume += dot(a, cross(b, c)) / 6.0;
    }
    // A head is a few litres.
    EXPECT_GT(volume, 0.002);
    EXPECT_LT(volume, 0.008);
}

TEST(HeadMesh, MouthIsASlitWhoseLipsMeetAtRest) {
    const HeadModel head = buildHead();
    ASSERT_EQ(head.upperLip.size(), head.lowerLip.size());
    ASSERT_GE(head.upperLip.size(), 15u);
    EXPECT_NE(head.upperLipMid(), head.lowerLipMid());
    EXPECT_EQ(head.upperLip.front(), head.lowerLip.front());  // shared corners
    EXPECT_EQ(head.upperLip.back(), head.lowerLip.back());
    for (std::size_t i = 0; i < head.upperLip.size(); ++i)
        EXPECT_LT(length(head.rest[head.upperLip[i]] - head.rest[head.lowerLip[i]]), 1e-9);
    // The mouth is at the front, below the nose, with the corners apart.
    const Vec3 left = head.rest[head.upperLip.back()], right = head.rest[head.upperLip.front()];
    EXPECT_NEAR(left.x, -right.x, 1e-9);
    EXPECT_GT(left.x - right.x, 4.0);  // cm
    EXPECT_GT(head.rest[head.upperLipMid()].z, 8.0);
}

TEST(HeadMesh, EyesAreOpenSlitsAtRest) {
    const HeadModel head = buildHead();
    for (int e = 0; e < 2; ++e) {
        ASSERT_EQ(head.upperLid[e].size(), head.lowerLid[e].size());
        ASSERT_GE(head.upperLid[e].size(), 8u);
        const std::size_t mid = head.upperLid[e].size() / 2;
        const double opening = head.rest[head.upperLid[e][mid]].y - head.rest[head.lowerLid[e][mid]].y;
        EXPECT_GT(opening, 0.7);  // cm
        EXPECT_LT(opening, 1.6);
        EXPECT_EQ(e == 0, head.rest[head.upperLid[e][mid]].x > 0);
    }
}

TEST(HeadMesh, IdentityChangesShapeNotTopology) {
    Rng rng(7);
    const HeadModel a = buildHead();
    const HeadModel b = buildHead(HeadIdentity::random(rng));
    ASSERT_EQ(a.mesh.vertexCount(), b.mesh.vertexCount());
    EXPECT_EQ(a.mesh.faceVertices, b.mesh.faceVertices);
    double moved = 0;
    for (std::size_t i = 0; i < a.mesh.positions.size(); ++i)
        moved = std::max(moved, double(std::abs(a.mesh.positions[i] - b.mesh.positions[i])));
    EXPECT_GT(moved, 0.002);  // metres
    // Deterministic.
    Rng again(7);
    EXPECT_EQ(buildHead(HeadIdentity::random(again)).mesh.positions, b.mesh.positions);
}

TEST(HeadMesh, WiderJawAndLongerNoseAreWhereExpected) {
    HeadIdentity wide, longNose;
    wide.jawWidth = 1.15;
    longNose.noseLength = 1.15;
    const HeadModel base = buildHead(), w = buildHead(wide), n = buildHead(longNose);
    auto maxX = [](const HeadModel& h, double y0, double y1) {
        double m = 0;
        for (const Vec3& p : h.rest)
            if (p.y > y0 && p.y < y1 && p.z > 0) m = std::max(m, p.x);
        return m;
    };
    EXPECT_GT(maxX(w, -10, -8), maxX(base, -10, -8) + 0.2);
    auto lowestNose = [](const HeadModel& h) {
        double tipY = 0, tipZ = -1e9;
        for (const Vec3& p : h.rest)
            if (std::abs(p.x) < 0.3 && p.z > tipZ && p.y > -6) tipZ = p.z, tipY = p.y;
        return tipY;
    };
    EXPECT_LT(lowestNose(n), lowestNose(base) - 0.2);
}
