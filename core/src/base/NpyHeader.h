#pragma once
// The header of a .npy file: a Python dict literal {'descr': ..., 'fortran_order': ...,
// 'shape': (...)}. Parsed strictly (exactly those keys, Python literal syntax) because a lenient
// reader would turn a corrupt header into silently wrong vertex data.
#include <cstddef>
#include <string>
#include <vector>

namespace parley::npy {

struct Header {
    std::string descr;
    bool fortranOrder = false;
    std::vector<std::size_t> shape;
};

// Throws parley::Error(path, ...) describing the first syntax problem.
Header parseHeader(const std::string& text, const std::string& path);

// The dict text numpy 1.24 writes for a little-endian float32 C-order array, before padding:
// "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 6), }" plus numpy's growth spaces.
std::string formatHeader(const std::vector<std::size_t>& shape);

// Everything before the data of a little-endian float32 C-order .npy of `shape`: magic, version,
// length and the dict padded exactly as numpy pads it (data on a 64-byte boundary).
std::string fileHeader(const std::vector<std::size_t>& shape);

}  // namespace parley::npy
