// libFuzzer target for the blend-shape weights table reader, CSV form (readWeightsTable by
// extension), and the column matching applied to an imported table.
#include "FuzzWeightsTable.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return parley::fuzz::fuzzWeightsTable(data, size, "weights.csv");
}
