#include "viewport/RayPick.h"

#include <cmath>
#include <limits>

namespace parley::widgets {

Ray rayThroughPixel(const glm::mat4& view, const glm::mat4& projection, float x, float y, float width, float height) {
    const float ndcX = 2.f * x / std::max(1.f, width) - 1.f;
    const float ndcY = 1.f - 2.f * y / std::max(1.f, height);
    const glm::mat4 inverse = glm::inverse(projection * view);
    glm::vec4 nearPoint = inverse * glm::vec4(ndcX, ndcY, -1.f, 1.f);
    glm::vec4 farPoint = inverse * glm::vec4(ndcX, ndcY, 1.f, 1.f);
    nearPoint /= nearPoint.w;
    farPoint /= farPoint.w;
    Ray r;
    r.origin = glm::vec3(nearPoint);
    r.direction = glm::normalize(glm::vec3(farPoint) - glm::vec3(nearPoint));
    return r;
}

std::optional<SurfaceHit> pickSurface(const Ray& ray, const float* positions, std::size_t vertexCount,
                                      const std::vector<std::uint32_t>& triangles) {
    std::optional<SurfaceHit> best;
    float bestT = std::numeric_limits<float>::infinity();
    auto at = [positions](std::uint32_t v) {
        return glm::vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    };
    for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
        const std::uint32_t a = triangles[i], b = triangles[i + 1], c = triangles[i + 2];
        if (a >= vertexCount || b >= vertexCount || c >= vertexCount) continue;
        const glm::vec3 p0 = at(a), e1 = at(b) - p0, e2 = at(c) - p0;
        const glm::vec3 h = glm::cross(ray.direction, e2);
        const float det = glm::dot(e1, h);
        // Relative to the triangle's size: meshes come in metres or centimetres.
        if (std::abs(det) <= 1e-12f * glm::dot(e1, e1)) continue;
        const float inv = 1.f / det;
        const glm::vec3 s = ray.origin - p0;
        const float u = glm::dot(s, h) * inv;
        if (u < 0.f || u > 1.f) continue;
        const glm::vec3 q = glm::cross(s, e1);
        const float v = glm::dot(ray.direction, q) * inv;
        if (v < 0.f || u + v > 1.f) continue;
        const float t = glm::dot(e2, q) * inv;
        if (t <= 0.f || t >= bestT) continue;
        bestT = t;
        best = SurfaceHit{ray.origin + t * ray.direction, std::uint32_t(i / 3), t};
    }
    return best;
}

}  // namespace parley::widgets
