#pragma once
// Picking a point on a mesh under the cursor: the ray through a pixel (unprojected with the
// view's own matrices, so it matches what is drawn exactly) and its nearest hit on the
// triangles (Möller–Trumbore, both sides, since open scans show their back faces).
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace parley::widgets {

struct Ray {
    glm::vec3 origin{0.f};
    glm::vec3 direction{0.f, 0.f, -1.f};  // unit length
};

struct SurfaceHit {
    glm::vec3 point{0.f};
    std::uint32_t triangle = 0;  // index into the triangle list / 3
    float distance = 0.f;        // along the ray
};

// x, y in widget pixels (origin top left) of a view `width` x `height` drawn with view and projection.
Ray rayThroughPixel(const glm::mat4& view, const glm::mat4& projection, float x, float y, float width, float height);

// Nearest hit in front of the ray's origin; positions 3N, triangles 3 per triangle.
std::optional<SurfaceHit> pickSurface(const Ray& ray, const float* positions, std::size_t vertexCount,
                                      const std::vector<std::uint32_t>& triangles);

}  // namespace parley::widgets
