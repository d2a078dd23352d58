#include "SurfaceBinder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "FaceLandmarks.h"
#include "SurfaceGeometry.h"
#include "TriangleBvh.h"

namespace parley::character {
namespace {

double smoothstep(double a, double b, double x) {
    if (b <= a) return x < a ? 0.0 : 1.0;
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

OpeningSide opposite(OpeningSide s) {
    switch (s) {
        case OpeningSide::UpperLip: return OpeningSide::LowerLip;
        case OpeningSide::LowerLip: return OpeningSide::UpperLip;
        case OpeningSide::UpperLid: return OpeningSide::LowerLid;
        case OpeningSide::LowerLid: return OpeningSide::UpperLid;
        case OpeningSide::None: break;
    }
    return OpeningSide::None;
}

}  // namespace

std::vector<float> bindToSurface(const std::vector<Eigen::Vector3d>& targetPoints,
                                 const std::vector<std::uint32_t>& targetTriangles,
                                 const std::vector<PartMotion>& motion, const SourceRig& rig,
                                 const std::vector<Eigen::Vector3d>& registered, const BindSettings& settings,
                                 std::vector<VertexBinding>& bindings) {
    const auto& tri = rig.triangles;
    const TriangleBvh surface(registered, tri);
    const auto boundary = boundaryVertices(registered.size(), tri);
    // The side a triangle belongs to: the first sided vertex it has.
    std::vector<OpeningSide> triangleSide(tri.size() / 3, OpeningSide::None);
    for (std::size_t t = 0; t < tri.size() / 3; ++t)
        for (int k = 0; k < 3; ++k)
            if (rig.side[tri[3 * t + k]] != OpeningSide::None) triangleSide[t] = rig.side[tri[3 * t + k]];

    auto closestOnSide = [&](const Eigen::Vector3d& p, OpeningSide side) {
        const OpeningSide other = opposite(side);
        return surface.closest(p, std::numeric_limits<double>::infinity(), [&](std::uint32_t t) {
            for (int k = 0; k < 3; ++k)
                if (rig.side[tri[3 * t + k]] == other) return false;
            return true;
        });
    };
    // Near an opening each vertex has a best point on either side. Where one is clearly nearer
    // the side is decided; where closed lips touch (or a thin mouth pocket runs between them)
    // both are about as near, and the vertex takes the side of the nearest decided vertex along
    // the character's own surface, so whole strips stay on one lip instead of alternating.
    const double clearly = 0.02 * faceLandmarks(rig, registered).mouthWidth;
    const std::size_t n = targetPoints.size();
    std::vector<SurfacePoint> hits(n), sideHits[2];
    sideHits[0].resize(n), sideHits[1].resize(n);
    std::vector<OpeningSide> sideA(n, OpeningSide::None);  // the nearer side's kind (lip or lid pair)
    std::vector<int> choice(n, -1);                        // 0: sideA, 1: its opposite, -1: undecided
    for (std::size_t v = 0; v < n; ++v) {
        hits[v] = surface.closest(targetPoints[v]);
        if (!hits[v].found()) continue;
        const OpeningSide near = triangleSide[hits[v].triangle];
        if (near == OpeningSide::None) continue;
        sideA[v] = near;
        sideHits[0][v] = closestOnSide(targetPoints[v], near);
        sideHits[1][v] = closestOnSide(targetPoints[v], opposite(near));
        const double gap = sideHits[1][v].distance - sideHits[0][v].distance;
        if (std::abs(gap) > clearly) choice[v] = gap > 0 ? 0 : 1;
    }
    {
        std::vector<std::vector<std::uint32_t>> neighbours(n);
        for (const auto& [a, b] : uniqueEdges(targetTriangles)) neighbours[a].push_back(b), neighbours[b].push_back(a);
        // Multi-source Dijkstra from the decided vertices over the sided ones.
        std::vector<double> reach(n, std::numeric_limits<double>::infinity());
        std::vector<OpeningSide> label(n, OpeningSide::None);
        using Item = std::pair<double, std::uint32_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        for (std::uint32_t v = 0; v < n; ++v)
            if (choice[v] >= 0) {
                reach[v] = 0;
                label[v] = choice[v] == 0 ? sideA[v] : opposite(sideA[v]);
                queue.push({0.0, v});
            }
        while (!queue.empty()) {
            const auto [d, v] = queue.top();
            queue.pop();
            if (d > reach[v]) continue;
            for (auto u : neighbours[v]) {
                if (sideA[u] == OpeningSide::None || choice[u] >= 0) continue;
                if (label[v] != sideA[u] && label[v] != opposite(sideA[u])) continue;  // lips do not reach lids
                const double du = d + (targetPoints[u] - targetPoints[v]).norm();
                if (du < reach[u]) reach[u] = du, label[u] = label[v], queue.push({du, u});
            }
        }
        for (std::uint32_t v = 0; v < n; ++v)
            if (sideA[v] != OpeningSide::None && choice[v] < 0) choice[v] = label[v] == opposite(sideA[v]) ? 1 : 0;
    }

    bindings.assign(n, VertexBinding{});
    std::vector<float> distance(n, 0.f);
    for (std::size_t v = 0; v < n; ++v) {
        VertexBinding& b = bindings[v];
        const Eigen::Vector3d& p = targetPoints[v];
        SurfacePoint hit = hits[v];
        if (!hit.found()) {
            b.weight = 0;
            continue;
        }
        if (sideA[v] != OpeningSide::None && sideHits[choice[v]][v].found()) hit = sideHits[choice[v]][v];
        const Eigen::Vector3d n = triangleNormal(registered, tri, hit.triangle);
        b.triangle = hit.triangle;
        for (int k = 0; k < 3; ++k) b.barycentric[k] = float(hit.barycentric[k]);
        b.normalOffset = float((p - hit.point).dot(n));
        distance[v] = float(hit.distance);
        if (motion[v] != PartMotion::Surface) {
            b.weight = 0;
            continue;
        }
        // Hair, a long neck or a collar off the template's surface fade to rest, and so does what
        // lies beyond an open template's rim.
        double w = 1.0 - smoothstep(settings.falloffStart, settings.falloffEnd, hit.distance);
        bool onRim = true;
        for (int k = 0; k < 3; ++k)
            if (hit.barycentric[k] > 1e-9 && !boundary[tri[3 * hit.triangle + k]]) onRim = false;
        if (onRim) w = 0;
        b.weight = float(w);
    }
    return distance;
}

}  // namespace parley::character
