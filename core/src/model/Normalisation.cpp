#include "model/Normalisation.h"

#include <cmath>

#include "parley/base/Error.h"

namespace parley::model {

namespace {
// On x's device: the network may run on a GPU.
torch::Tensor axisTensor(const std::array<float, 3>& m, int64_t lastDim, const torch::Tensor& like) {
    auto t = torch::tensor({m[0], m[1], m[2]}).to(like.device());
    return t.repeat({lastDim / 3});
}
}  // namespace

torch::Tensor Normalisation::apply(const torch::Tensor& x) const { return (x - axisTensor(mean, x.size(-1), x)) / std; }

torch::Tensor Normalisation::invert(const torch::Tensor& x) const { return x * std + axisTensor(mean, x.size(-1), x); }

torch::Tensor Normalisation::fromData(const float* data, std::vector<int64_t> shape) const {
    auto t = torch::from_blob(const_cast<float*>(data), shape, torch::kFloat32);
    return apply(t);  // a new tensor: the blob is not retained
}

void Normalisation::Accumulator::add(const float* frames, std::size_t count) {
    for (std::size_t i = 0; i + 2 < count; i += 3)
        for (int a = 0; a < 3; ++a) {
            sum_[a] += frames[i + a];
            sumSq_[a] += double(frames[i + a]) * frames[i + a];
        }
    n_ += count / 3;
}

Normalisation Normalisation::Accumulator::finish() const {
    if (n_ == 0) throw Error("normalisation: no training vertices");
    Normalisation s;
    double var = 0;
    for (int a = 0; a < 3; ++a) {
        const double m = sum_[a] / n_;
        s.mean[a] = float(m);
        var += sumSq_[a] / n_ - m * m;
    }
    // One global std over all coordinates after removing the per-axis means.
    s.std = float(std::sqrt(std::max(var / 3.0, 1e-20)));
    return s;
}

}  // namespace parley::model
