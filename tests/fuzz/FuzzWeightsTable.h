#pragma once
// Both weights-table targets (.csv and .json, picked by the input's name): the table read, its
// promises checked, and the column matching an import applies to it.
#include <cmath>

#include "FuzzInput.h"
#include "parley/base/WeightsTable.h"

namespace parley::fuzz {

inline int fuzzWeightsTable(const std::uint8_t* data, std::size_t size, const char* name) {
    const std::string path = writeInput(data, size, name);
    BlendShapeWeights w;
    try {
        w = readWeightsTable(path, 30.0);
    } catch (const Error& e) {
        requireNamesFile(e, path);
        return 0;
    }
    require(w.values.size() == w.frames * w.names.size(), "values are frames x columns");
    require(std::isfinite(w.fps) && w.fps > 0, "the table's rate is finite and positive");
    for (float v : w.values) require(std::isfinite(v), "weights are finite");
    try {  // matching works on a table, not a file: its errors name the column instead
        std::vector<std::string> missing;
        const BlendShapeWeights matched = matchWeightColumns(w, {"e0_lips", "e1", "e2_brows"}, &missing);
        require(matched.values.size() == matched.frames * 3, "matched values are frames x 3");
    } catch (const Error&) {}
    return 0;
}

}  // namespace parley::fuzz
