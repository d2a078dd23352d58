#include "SurfaceBinder.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
                                 const std::vector<std::uint32_t>& targetTriangles, const std::vector<PartMotion>& motion,
                                 const SourceRig& rig, const std::vector<Eigen::Vector3d>& registered,
                                 const BindSettings& settings, std::vector<VertexBinding>& bindings) {
    const auto& tri = rig.triangles;
    const TriangleBvh surface(registered, tri);
    const auto boundary = boundaryVertices(registered.size(), tri);
    // The side a triangle belongs to: the first sided vertex it has.
    std::vector<OpeningSide> triangleSide(tri.size() / 3, OpeningSide::None);
    for (std::size_t t = 0; t < tri.size() / 3; ++t)
        for (int k = 0; k < 3; ++k)
            if (rig.side[tri[3 * t + k]] != OpeningSide::None) triangleSide[t] = rig.side[tri[3 * t + k]];

    std::vector<std::vector<std::uint32_t>> around(targetPoints.size());
    for (std::uint32_t t = 0; t < targetTriangles.size() / 3; ++t)
        for (int k = 0; k < 3; ++k) around[targetTriangles[3 * t + k]].push_back(t);
    // Where closed lips touch, a margin vertex is as close to one lip as to the other; the
    // triangles around it are not (their centres lie inside one lip), so they vote.
    auto sideOf = [&](std::size_t v, OpeningSide own) {
        const OpeningSide other = opposite(own);
        int votes = 0;
        for (auto t : around[v]) {
            const Eigen::Vector3d c = (targetPoints[targetTriangles[3 * t]] + targetPoints[targetTriangles[3 * t + 1]] +
                                       targetPoints[targetTriangles[3 * t + 2]]) / 3.0;
            const OpeningSide s = triangleSide[surface.closest(c).triangle];
            votes += s == own ? 1 : s == other ? -1 : 0;
        }
        return votes < 0 ? other : own;
    };
    bindings.assign(targetPoints.size(), VertexBinding{});
    std::vector<float> distance(targetPoints.size(), 0.f);
    for (std::size_t v = 0; v < targetPoints.size(); ++v) {
        VertexBinding& b = bindings[v];
        const Eigen::Vector3d& p = targetPoints[v];
        SurfacePoint hit = surface.closest(p);
        if (!hit.found()) {
            b.weight = 0;
            continue;
        }
        const OpeningSide near = triangleSide[hit.triangle];
        if (near != OpeningSide::None) {
            const OpeningSide other = opposite(sideOf(v, near));
            const SurfacePoint sided = surface.closest(p, std::numeric_limits<double>::infinity(), [&](std::uint32_t t) {
                for (int k = 0; k < 3; ++k)
                    if (rig.side[tri[3 * t + k]] == other) return false;
                return true;
            });
            if (sided.found()) hit = sided;
        }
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
