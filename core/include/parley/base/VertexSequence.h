#pragma once
// An animation of a fixed topology: T frames x N vertices x 3 floats, row-major, with its frame
// rate. The same memory layout as a (T, 3N) float32 npy file.
#include <cstddef>
#include <vector>

namespace parley {

struct VertexSequence {
    std::size_t frames = 0;
    std::size_t vertices = 0;
    double fps = 30.0;
    std::vector<float> data;  // frames * vertices * 3

    VertexSequence() = default;
    VertexSequence(std::size_t t, std::size_t n, double rate)
        : frames(t), vertices(n), fps(rate), data(t * n * 3, 0.f) {}

    float* frame(std::size_t t) { return data.data() + t * vertices * 3; }
    const float* frame(std::size_t t) const { return data.data() + t * vertices * 3; }
    double duration() const { return fps > 0 ? frames / fps : 0.0; }
};

}  // namespace parley
