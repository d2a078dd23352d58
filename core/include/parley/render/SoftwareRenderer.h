#pragma once
// An offscreen CPU rasteriser for meshes: z-buffer, per-pixel interpolated normals, Lambert plus
// Blinn-Phong shading from a fixed three-light rig, supersampled for smooth edges. It needs no
// GL or display, so the CLI, tests and thumbnails can render anywhere. Back faces (the inside of
// an opening such as the mouth) are shaded dark, as the interior of a cavity looks.
#include <array>
#include <cstdint>
#include <vector>

#include "parley/base/Mesh.h"

namespace parley::render {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row-major, top row first, 3 bytes per pixel
    Image() = default;
    Image(int w, int h, std::array<std::uint8_t, 3> fill = {0, 0, 0});
    std::uint8_t* pixel(int x, int y) { return rgb.data() + 3 * (std::size_t(y) * width + x); }
    const std::uint8_t* pixel(int x, int y) const { return rgb.data() + 3 * (std::size_t(y) * width + x); }
    void paste(const Image& tile, int x0, int y0);  // clipped copy
};

struct View {
    // Orbit around the mesh's bounding-box centre: yaw about y (0 = looking at the +z side), pitch
    // about x (positive looks down from above), in degrees. The mesh is framed to fill `fill` of
    // the image height.
    double yawDegrees = 0, pitchDegrees = 0;
    double fovYDegrees = 24;
    double fill = 0.9;
    // Fix the framing (centre and radius in mesh units) so several renders line up; radius 0 means
    // frame each mesh by its own bounding box.
    std::array<double, 3> center{0, 0, 0};
    double radius = 0;
};

struct RenderOptions {
    int width = 512, height = 512;
    int supersample = 2;
    std::array<std::uint8_t, 3> background{236, 238, 242};
    View view;
};

// positions: 3N floats; triangles: 3 indices each; colors: 3N floats in [0,1] or empty (grey).
Image renderTriangles(const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles,
                      const std::vector<float>& colors, const RenderOptions& options);
// Fan-triangulates the mesh's polygons.
std::vector<std::uint32_t> triangulate(const Mesh& mesh);
// Maps scalars to a perceptual blue-yellow-red ramp; lo/hi equal means "use the data range".
std::vector<float> heatColors(const std::vector<float>& values, float lo = 0, float hi = 0);

}  // namespace parley::render
