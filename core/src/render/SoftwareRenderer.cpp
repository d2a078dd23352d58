#include "parley/render/SoftwareRenderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "parley/base/Error.h"

namespace parley::render {

namespace {

struct V3 {
    double x = 0, y = 0, z = 0;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 normalize(V3 a) {
    const double l = std::sqrt(dot(a, a));
    return l > 0 ? a * (1.0 / l) : V3{0, 0, 1};
}

struct Light {
    V3 direction;  // towards the light, camera space
    double intensity;
};

// Camera-space shading: key light upper left, fill right, rim from behind, soft ambient.
V3 shade(V3 n, V3 albedo, bool backFace) {
    static const Light lights[] = {
        {normalize({-0.45, 0.55, 0.7}), 0.78}, {normalize({0.7, 0.1, 0.5}), 0.32}, {normalize({0.1, 0.6, -0.8}), 0.25}};
    if (backFace) {
        // The inside of an opening: mostly in shadow.
        const double l = 0.12 + 0.18 * std::max(0.0, -n.z);
        return albedo * l;
    }
    const V3 view{0, 0, 1};
    double diffuse = 0.2 + 0.1 * n.y;  // sky-ground ambient
    double specular = 0;
    for (const Light& light : lights) {
        const double d = dot(n, light.direction);
        if (d <= 0) continue;
        diffuse += light.intensity * d;
        const V3 h = normalize(light.direction + view);
        specular += light.intensity * 0.12 * std::pow(std::max(0.0, dot(n, h)), 28.0);
    }
    return albedo * diffuse + V3{specular, specular, specular};
}

std::uint8_t toByte(double v) {
    // Gentle tone curve (gamma 1/2.2 on a linear-ish shading result).
    const double g = std::pow(std::clamp(v, 0.0, 1.0), 1.0 / 2.2);
    return std::uint8_t(std::lround(g * 255.0));
}

}  // namespace

Image::Image(int w, int h, std::array<std::uint8_t, 3> fill) : width(w), height(h), rgb(std::size_t(w) * h * 3) {
    for (std::size_t i = 0; i < rgb.size(); i += 3) rgb[i] = fill[0], rgb[i + 1] = fill[1], rgb[i + 2] = fill[2];
}

void Image::paste(const Image& tile, int x0, int y0) {
    for (int y = 0; y < tile.height; ++y)
        for (int x = 0; x < tile.width; ++x) {
            const int tx = x0 + x, ty = y0 + y;
            if (tx < 0 || ty < 0 || tx >= width || ty >= height) continue;
            std::copy_n(tile.pixel(x, y), 3, pixel(tx, ty));
        }
}

std::vector<std::uint32_t> triangulate(const Mesh& mesh) {
    std::vector<std::uint32_t> tris;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const std::uint32_t b = mesh.faceStart[f], e = mesh.faceStart[f + 1];
        for (std::uint32_t k = b + 1; k + 1 < e; ++k)
            tris.insert(tris.end(), {mesh.faceVertices[b], mesh.faceVertices[k], mesh.faceVertices[k + 1]});
    }
    return tris;
}

std::vector<float> heatColors(const std::vector<float>& values, float lo, float hi) {
    if (lo == hi && !values.empty()) {
        const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
        lo = *mn;
        hi = *mx > *mn ? *mx : *mn + 1.f;
    }
    // Control points of a blue -> cyan -> yellow -> red ramp.
    static const float ramp[5][3] = {
        {0.15f, 0.25f, 0.75f}, {0.2f, 0.7f, 0.85f}, {0.95f, 0.9f, 0.35f}, {0.95f, 0.45f, 0.15f}, {0.75f, 0.08f, 0.08f}};
    std::vector<float> colors(values.size() * 3);
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float t = std::clamp((values[i] - lo) / (hi - lo), 0.f, 1.f) * 4.f;
        const int k = std::min(3, int(t));
        const float u = t - k;
        for (int c = 0; c < 3; ++c) colors[3 * i + c] = ramp[k][c] * (1 - u) + ramp[k + 1][c] * u;
    }
    return colors;
}

Image renderTriangles(const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles,
                      const std::vector<float>& colors, const RenderOptions& options) {
    const std::size_t n = positions.size() / 3;
    if (n == 0 || options.width <= 0 || options.height <= 0) throw Error("renderer: nothing to render");
    for (std::uint32_t t : triangles)
        if (t >= n) throw Error("renderer: triangle index " + std::to_string(t) + " out of range");
    const int ss = std::max(1, options.supersample);
    const int W = options.width * ss, H = options.height * ss;
    const View& view = options.view;

    // Framing.
    V3 center{view.center[0], view.center[1], view.center[2]};
    double radius = view.radius;
    if (radius <= 0) {
        V3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
        for (std::size_t i = 0; i < n; ++i) {
            lo = {std::min(lo.x, double(positions[3 * i])), std::min(lo.y, double(positions[3 * i + 1])),
                  std::min(lo.z, double(positions[3 * i + 2]))};
            hi = {std::max(hi.x, double(positions[3 * i])), std::max(hi.y, double(positions[3 * i + 1])),
                  std::max(hi.z, double(positions[3 * i + 2]))};
        }
        center = (lo + hi) * 0.5;
        radius = 0.5 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    }
    const double yaw = view.yawDegrees * M_PI / 180, pitch = view.pitchDegrees * M_PI / 180;
    const double fov = view.fovYDegrees * M_PI / 180;
    const double distance = radius / std::tan(fov / 2) / std::max(0.05, view.fill);
    // Camera basis: it sits on a sphere around the centre and looks at it.
    const V3 forward = normalize({-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)});
    const V3 eye = center - forward * distance;
    const V3 right = normalize(cross(forward, {0, 1, 0}));
    const V3 up = cross(right, forward);
    const double focal = (H / 2.0) / std::tan(fov / 2);

    // Vertices in camera space (x right, y up, z towards the viewer) and screen space.
    std::vector<V3> cam(n), screen(n), normal(n, V3{});
    for (std::size_t i = 0; i < n; ++i) {
        const V3 p = V3{positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]} - eye;
        cam[i] = {dot(p, right), dot(p, up), -dot(p, forward)};
        const double depth = std::max(1e-6, -cam[i].z);
        screen[i] = {W / 2.0 + focal * cam[i].x / depth, H / 2.0 - focal * cam[i].y / depth, depth};
    }
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const V3 a = cam[triangles[t]], b = cam[triangles[t + 1]], c = cam[triangles[t + 2]];
        const V3 fn = cross(b - a, c - a);  // area-weighted
        for (int k = 0; k < 3; ++k) normal[triangles[t + k]] = normal[triangles[t + k]] + fn;
    }
    for (auto& v : normal) v = normalize(v);

    std::vector<double> zbuf(std::size_t(W) * H, std::numeric_limits<double>::infinity());
    std::vector<float> accum(std::size_t(W) * H * 3);
    const V3 bg{std::pow(options.background[0] / 255.0, 2.2), std::pow(options.background[1] / 255.0, 2.2),
                std::pow(options.background[2] / 255.0, 2.2)};
    for (std::size_t i = 0; i < zbuf.size(); ++i)
        accum[3 * i] = float(bg.x), accum[3 * i + 1] = float(bg.y), accum[3 * i + 2] = float(bg.z);

    auto albedoOf = [&](std::uint32_t v) {
        // Colours are given in sRGB; shading happens in linear light.
        if (colors.size() != 3 * n) return V3{0.45, 0.45, 0.48};
        return V3{std::pow(colors[3 * v], 2.2f), std::pow(colors[3 * v + 1], 2.2f), std::pow(colors[3 * v + 2], 2.2f)};
    };
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const std::uint32_t i0 = triangles[t], i1 = triangles[t + 1], i2 = triangles[t + 2];
        const V3 s0 = screen[i0], s1 = screen[i1], s2 = screen[i2];
        const double area = (s1.x - s0.x) * (s2.y - s0.y) - (s1.y - s0.y) * (s2.x - s0.x);
        if (std::abs(area) < 1e-12) continue;
        // Screen y points down, so counter-clockwise (front-facing) triangles have negative area.
        const bool back = area > 0;
        const int x0 = std::max(0, int(std::floor(std::min({s0.x, s1.x, s2.x}))));
        const int x1 = std::min(W - 1, int(std::ceil(std::max({s0.x, s1.x, s2.x}))));
        const int y0 = std::max(0, int(std::floor(std::min({s0.y, s1.y, s2.y}))));
        const int y1 = std::min(H - 1, int(std::ceil(std::max({s0.y, s1.y, s2.y}))));
        const V3 c0 = albedoOf(i0), c1 = albedoOf(i1), c2 = albedoOf(i2);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double px = x + 0.5, py = y + 0.5;
                double w0 = ((s1.x - px) * (s2.y - py) - (s1.y - py) * (s2.x - px)) / area;
                double w1 = ((s2.x - px) * (s0.y - py) - (s2.y - py) * (s0.x - px)) / area;
                double w2 = 1.0 - w0 - w1;
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                // Perspective-correct weights.
                w0 /= s0.z, w1 /= s1.z, w2 /= s2.z;
                const double sum = w0 + w1 + w2;
                w0 /= sum, w1 /= sum, w2 /= sum;
                const double z = w0 * s0.z + w1 * s1.z + w2 * s2.z;
                const std::size_t pix = std::size_t(y) * W + x;
                if (z >= zbuf[pix]) continue;
                zbuf[pix] = z;
                V3 nrm = normalize(normal[i0] * w0 + normal[i1] * w1 + normal[i2] * w2);
                const V3 albedo = c0 * w0 + c1 * w1 + c2 * w2;
                const V3 col = shade(back ? nrm * -1.0 : nrm, albedo, back);
                accum[3 * pix] = float(col.x), accum[3 * pix + 1] = float(col.y), accum[3 * pix + 2] = float(col.z);
            }
    }

    Image image(options.width, options.height);
    const double norm = 1.0 / (ss * ss);
    for (int y = 0; y < options.height; ++y)
        for (int x = 0; x < options.width; ++x) {
            double r = 0, g = 0, b = 0;
            for (int sy = 0; sy < ss; ++sy)
                for (int sx = 0; sx < ss; ++sx) {
                    const std::size_t pix = std::size_t(y * ss + sy) * W + (x * ss + sx);
                    r += accum[3 * pix], g += accum[3 * pix + 1], b += accum[3 * pix + 2];
                }
            std::uint8_t* out = image.pixel(x, y);
            out[0] = toByte(r * norm), out[1] = toByte(g * norm), out[2] = toByte(b * norm);
        }
    return image;
}

}  // namespace parley::render
