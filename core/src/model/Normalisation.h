#pragma once
// Vertex normalisation of the reference implementation: x' = (x - mean_axis) / std, a per-axis
// mean (3 numbers) and one global std, both over the training set. Metrics are computed after
// de-normalising back to the data's units.
#include <array>
#include <vector>

#include <torch/torch.h>

namespace parley::model {

struct Normalisation {
    std::array<float, 3> mean{0.f, 0.f, 0.f};
    float std = 1.f;

    // (…, 3N) data-unit floats -> normalised tensor of the same shape (and back).
    torch::Tensor apply(const torch::Tensor& x) const;
    torch::Tensor invert(const torch::Tensor& x) const;
    torch::Tensor fromData(const float* data, std::vector<int64_t> shape) const;

    // Accumulates sums over frames of 3N floats; finish() gives the statistics.
    class Accumulator {
    public:
        void add(const float* frames, std::size_t count);  // count floats, xyz interleaved
        Normalisation finish() const;

    private:
        std::array<double, 3> sum_{0, 0, 0}, sumSq_{0, 0, 0};
        std::size_t n_ = 0;  // points
    };
};

}  // namespace parley::model
