#pragma once
// NumPy .npy files: format versions 1-3, float32/float64 (either endian), C order.
// Readers reject truncated data, bad magic, unsupported dtypes and Fortran order with an Error
// that names the file.
#include <cstddef>
#include <string>
#include <vector>

#include "parley/base/VertexSequence.h"

namespace parley {

struct NpyArray {
    std::vector<std::size_t> shape;
    std::vector<float> data;  // converted to host float32, C order
    std::string dtype;        // as written in the header, e.g. "<f4", ">f8"
    int version = 1;          // format major version of the file
};

NpyArray readNpy(const std::string& path);
// Only the shape, from the header: cheap enough to check every clip of a dataset up front.
std::vector<std::size_t> readNpyShape(const std::string& path);
// Writes little-endian float32, version 1 (version 2 only if the header needs it). Atomic.
void writeNpy(const std::string& path, const float* data, const std::vector<std::size_t>& shape);

// A vertex sequence from (T, 3N) or (T, N, 3). `fps` is attached, not read (npy has no rate).
// If expectedVertices > 0 and the file disagrees, throws naming both counts.
VertexSequence readSequenceNpy(const std::string& path, double fps, std::size_t expectedVertices = 0);
// Writes (T, 3N) float32, the datasets' layout.
void writeSequenceNpy(const std::string& path, const VertexSequence& sequence);

}  // namespace parley
