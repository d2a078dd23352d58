// Picking: the ray through the centre pixel of a framed view points at the camera's target,
// and the nearest of two stacked triangles is the one hit.
#include <gtest/gtest.h>

#include "viewport/Camera.h"
#include "viewport/RayPick.h"

using namespace parley::widgets;

TEST(RayPick, TheCentrePixelLooksAtTheTarget) {
    Camera camera;
    camera.frame(glm::vec3(1.f, 2.f, 3.f), 0.5f);
    camera.setOrientation(0.4f, 0.2f);
    const Ray r = rayThroughPixel(camera.view(), camera.projection(1.5f), 300.f, 200.f, 600.f, 400.f);
    const glm::vec3 toTarget = glm::normalize(camera.target() - r.origin);
    EXPECT_GT(glm::dot(toTarget, r.direction), 0.99999f);
}

TEST(RayPick, TheNearestTriangleIsHitWhereTheRayMeetsIt) {
    // Two unit triangles facing +z at z = 0 and z = 1; the ray comes from z = 5 looking down -z.
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1};
    const std::vector<std::uint32_t> triangles = {0, 1, 2, 3, 4, 5};
    const auto hit = pickSurface({{0.25f, 0.25f, 5.f}, {0.f, 0.f, -1.f}}, positions.data(), 6, triangles);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->triangle, 1u);
    EXPECT_NEAR(hit->point.z, 1.f, 1e-6f);
    EXPECT_NEAR(hit->distance, 4.f, 1e-5f);
    EXPECT_FALSE(
        pickSurface({{0.9f, 0.9f, 5.f}, {0.f, 0.f, -1.f}}, positions.data(), 6, triangles).has_value());  // outside
    EXPECT_FALSE(
        pickSurface({{0.25f, 0.25f, 5.f}, {0.f, 0.f, 1.f}}, positions.data(), 6, triangles).has_value());  // behind
}
