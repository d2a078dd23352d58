#include "model/RunningTimeStats.h"

#include <cmath>

namespace parley::model {

RunningTimeStats::RunningTimeStats(std::vector<double> priorMean, std::vector<double> priorVar, double priorFrames,
                                   double decay)
    : priorMean_(std::move(priorMean)), priorVar_(std::move(priorVar)), sum_(priorMean_.size(), 0.0),
      sumSq_(priorMean_.size(), 0.0), priorFrames_(priorFrames), decay_(decay) {}

void RunningTimeStats::add(const torch::Tensor& frames) {
    const auto z = frames.reshape({int64_t(sum_.size()), -1}).to(torch::kCPU, torch::kFloat64).contiguous();
    const auto a = z.accessor<double, 2>();
    for (int64_t t = 0; t < z.size(1); ++t) {
        weight_ = weight_ * decay_ + 1.0;
        for (std::size_t c = 0; c < sum_.size(); ++c) {
            const double v = a[int64_t(c)][t];
            sum_[c] = sum_[c] * decay_ + v;
            sumSq_[c] = sumSq_[c] * decay_ + v * v;
        }
    }
}

TimeStats RunningTimeStats::current(double eps) const {
    const auto C = int64_t(sum_.size());
    auto mean = torch::empty({1, C}, torch::kFloat32), invStd = torch::empty({1, C}, torch::kFloat32);
    auto m = mean.accessor<float, 2>(), s = invStd.accessor<float, 2>();
    const double total = priorFrames_ + weight_;
    for (std::size_t c = 0; c < sum_.size(); ++c) {
        const double mu = (priorFrames_ * priorMean_[c] + sum_[c]) / total;
        const double second = (priorFrames_ * (priorVar_[c] + priorMean_[c] * priorMean_[c]) + sumSq_[c]) / total;
        m[0][int64_t(c)] = float(mu);
        s[0][int64_t(c)] = float(1.0 / std::sqrt(std::max(0.0, second - mu * mu) + eps));
    }
    return {mean, invStd};
}

}  // namespace parley::model
