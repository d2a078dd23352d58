#include "model/FrameResampling.h"

#include <algorithm>
#include <cmath>

#include "parley/base/Error.h"

namespace parley::model {

FrameTap frameTap(int64_t j, double ratio, int64_t inputFrames) {
    const double at = std::max(0.0, (double(j) + 0.5) * ratio - 0.5);
    FrameTap tap;
    tap.first = std::min<int64_t>(int64_t(std::floor(at)), inputFrames - 1);
    tap.second = std::min<int64_t>(tap.first + 1, inputFrames - 1);
    tap.weight = tap.second == tap.first ? 0.f : float(at - double(tap.first));
    return tap;
}

torch::Tensor resampleFrames(const torch::Tensor& z, int64_t first, int64_t count, double ratio, int64_t inputOffset,
                             int64_t inputFrames) {
    std::vector<int64_t> a(static_cast<std::size_t>(count)), b(static_cast<std::size_t>(count));
    std::vector<float> w(static_cast<std::size_t>(count));
    for (int64_t k = 0; k < count; ++k) {
        const FrameTap tap = frameTap(first + k, ratio, inputFrames);
        a[std::size_t(k)] = tap.first - inputOffset;
        b[std::size_t(k)] = tap.second - inputOffset;
        w[std::size_t(k)] = tap.weight;
        if (a[std::size_t(k)] < 0 || b[std::size_t(k)] >= z.size(2))
            throw Error("frame resampling: mesh frame " + std::to_string(first + k) +
                        " reads encoder frames outside the given ones");
    }
    const auto ia = torch::tensor(a, torch::kInt64).to(z.device()), ib = torch::tensor(b, torch::kInt64).to(z.device());
    const auto wb = torch::tensor(w, torch::kFloat32).to(z.device(), z.scalar_type());
    // lerp as (1 - w) x_a + w x_b, the same sum for every caller whatever slice it holds.
    return z.index_select(2, ia) * (1 - wb) + z.index_select(2, ib) * wb;
}

}  // namespace parley::model
