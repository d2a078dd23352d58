#pragma once
// Parley's one policy for NaN and Inf: stopped where they enter, at load, with the file and the
// first bad index. One NaN in a style clip, a float WAV, a gains file or a training clip
// otherwise spreads through every convolution and comes out as an all-NaN animation (or a loss of
// `null`) with exit status 0, far from its cause. Every reader of user numbers calls this.
#include <cstddef>
#include <string>

#include "parley/base/VertexSequence.h"

namespace parley {

// Index of the first NaN or infinity in data[0, count), or count when every value is finite.
std::size_t firstNonFinite(const float* data, std::size_t count);
std::size_t firstNonFinite(const double* data, std::size_t count);

// Throws parley::Error(path, "<what> holds a non-finite value (nan) at index I") at the first bad
// value; `what` names the kind of numbers ("audio samples", "gains").
void requireFinite(const std::string& path, const float* data, std::size_t count, const std::string& what);

// The same for a vertex animation; the message gives the frame, vertex and axis of the bad value.
void requireFinite(const std::string& path, const VertexSequence& sequence);

}  // namespace parley
