#pragma once
// A small UV-mapped grid with a seam down its middle and a few local blend shapes on it, made in
// the test, so the glTF writer's split, sparse storage and animation are checked without a model.
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "parley/base/BlendShapes.h"
#include "parley/base/Mesh.h"

namespace parley::test {

// Where the blend-shape tests write their files.
inline std::string tempPath(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "parley-blendshape-tests";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

// (cols+1) x (rows+1) vertices of quads; the UVs of the left and right half are separate islands,
// so the middle column of vertices carries two UVs each.
inline Mesh seamedGrid(int cols = 12, int rows = 8) {
    Mesh m;
    for (int r = 0; r <= rows; ++r)
        for (int c = 0; c <= cols; ++c)
            m.positions.insert(m.positions.end(), {float(c) * 0.01f, float(r) * 0.01f, 0.f});
    const int mid = cols / 2;
    auto uvIndex = [&](int c, int r, bool rightIsland) {
        const std::uint32_t i = std::uint32_t(m.uvs.size() / 2);
        m.uvs.push_back(float(c) / float(cols) + (rightIsland ? 0.05f : 0.f));
        m.uvs.push_back(float(r) / float(rows));
        return i;
    };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const bool right = c >= mid;
            const std::uint32_t v00 = std::uint32_t(r * (cols + 1) + c), v10 = v00 + 1,
                                v01 = v00 + std::uint32_t(cols + 1), v11 = v01 + 1;
            m.addFace({v00, v10, v11, v01});
            for (auto [cc, rr] : {std::pair{c, r}, {c + 1, r}, {c + 1, r + 1}, {c, r + 1}})
                m.faceUvs.push_back(uvIndex(cc, rr, right));
        }
    return m;
}

// `count` shapes, each a bump around its own centre (local: zero beyond its radius), and one
// global shape (a tilt of every vertex), which a writer should store densely.
inline BlendShapes localShapes(const Mesh& mesh, std::size_t count) {
    BlendShapes s;
    s.vertices = mesh.vertexCount();
    s.targets.assign((count + 1) * s.vertices * 3, 0.f);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.f, 0.12f);
    for (std::size_t c = 0; c < count; ++c) {
        const float cx = u(rng), cy = u(rng) * 0.66f;
        for (std::size_t v = 0; v < s.vertices; ++v) {
            const float dx = mesh.positions[3 * v] - cx, dy = mesh.positions[3 * v + 1] - cy;
            const float r = std::sqrt(dx * dx + dy * dy);
            if (r < 0.025f) s.target(c)[3 * v + 2] = 0.004f * (1.f - r / 0.025f), s.target(c)[3 * v] = 0.001f;
        }
        s.names.push_back("e" + std::to_string(c) + "_bump");
    }
    for (std::size_t v = 0; v < s.vertices; ++v) s.target(count)[3 * v + 2] = 0.01f * mesh.positions[3 * v];
    s.names.push_back("e" + std::to_string(count));
    return s;
}

inline BlendShapeWeights wavyWeights(std::size_t count, std::size_t frames, double fps) {
    BlendShapeWeights w;
    w.frames = frames;
    w.fps = fps;
    for (std::size_t c = 0; c < count; ++c) w.names.push_back("e" + std::to_string(c));
    for (std::size_t t = 0; t < frames; ++t)
        for (std::size_t c = 0; c < count; ++c) w.values.push_back(float(std::sin(0.3 * double(t) + double(c)) * 1.5));
    return w;
}

}  // namespace parley::test
