#include "parley/base/FiniteCheck.h"

#include <algorithm>
#include <cmath>

#include "parley/base/Error.h"

namespace parley {
namespace {

template <typename T>
std::size_t firstBad(const T* data, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
        if (!std::isfinite(data[i])) return i;
    return count;
}

std::string valueName(float v) { return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf"; }

}  // namespace

std::size_t firstNonFinite(const float* data, std::size_t count) { return firstBad(data, count); }
std::size_t firstNonFinite(const double* data, std::size_t count) { return firstBad(data, count); }

void requireFinite(const std::string& path, const float* data, std::size_t count, const std::string& what) {
    const std::size_t i = firstNonFinite(data, count);
    if (i == count) return;
    throw Error(path, what + " hold a non-finite value (" + valueName(data[i]) + ") at index " + std::to_string(i) +
                          "; Parley refuses NaN and infinity at load rather than animate garbage");
}

void requireFinite(const std::string& path, const VertexSequence& s) {
    const std::size_t count = std::min(s.data.size(), s.frames * s.vertices * 3);
    const std::size_t i = firstNonFinite(s.data.data(), count);
    if (i == count) return;
    const std::size_t perFrame = s.vertices * 3;
    const char axis = "xyz"[i % 3];
    throw Error(path, "vertex data hold a non-finite value (" + valueName(s.data[i]) + ") at index " +
                          std::to_string(i) + " (frame " + std::to_string(i / perFrame) + ", vertex " +
                          std::to_string((i % perFrame) / 3) + ", " + axis +
                          "); Parley refuses NaN and infinity at load rather than animate garbage");
}

}  // namespace parley
