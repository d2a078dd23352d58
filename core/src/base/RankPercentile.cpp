#include "parley/base/RankPercentile.h"

#include <algorithm>

namespace parley {

double rankPercentile(std::vector<double> values, double p) {
    if (values.empty()) return 0;
    const auto k = std::min(values.size() - 1, std::size_t(p * double(values.size())));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
}

}  // namespace parley
