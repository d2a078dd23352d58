#pragma once
// numpy arrays inside pickles, as numpy itself writes them: `_reconstruct` + `__setstate__`
// (protocols 0-4, Python 2 or 3) or `_frombuffer` (protocol 5, in-band). Only plain numeric
// ndarrays are accepted; anything else is an Error saying what was found.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "base/PickleValue.h"

namespace parley::pickle {

struct NdArray {
    std::vector<std::size_t> shape;
    char kind = 'f';  // 'f' float, 'i' signed, 'u' unsigned, 'b' bool
    int itemSize = 8;
    bool bigEndian = false;
    bool fortranOrder = false;
    std::string bytes;  // raw element data as stored

    std::size_t count() const;
    std::string dtypeName() const;                 // "float64", "int32", ...
    std::string shapeText() const;                 // "(5023, 3)"
    std::vector<double> toDoubles() const;         // C order
    std::vector<std::int64_t> toIntegers() const;  // C order; requires an integer or bool kind
};

// Interprets one value; `context` (e.g. "key 'F1'") prefixes problems.
NdArray toNdArray(const std::string& path, const std::string& context, const Value& value);

// Reads a pickle that must hold a dict of str -> ndarray, in the file's key order.
std::vector<std::pair<std::string, NdArray>> readArrayDict(const std::string& path);

}  // namespace parley::pickle
