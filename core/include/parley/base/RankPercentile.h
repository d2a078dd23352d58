#pragma once
// The nearest-rank percentile: the value at index floor(p * n) of the sorted values (the largest
// for p = 1). What the silence gate's speech level and the live latency figures report.
#include <vector>

namespace parley {

// 0 when there are no values.
double rankPercentile(std::vector<double> values, double p);

}  // namespace parley
