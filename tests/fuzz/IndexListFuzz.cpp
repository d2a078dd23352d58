// libFuzzer target for vertex index lists (region masks as text: numbers separated by commas,
// blanks, semicolons or brackets), with and without a mesh size to check against.
#include <algorithm>

#include "FuzzInput.h"
#include "parley/base/RegionMask.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = fuzz::writeInput(data, size, "mask.txt");
    for (std::size_t vertices : {std::size_t(0), std::size_t(5023)}) {
        try {
            const VertexIndices indices = readIndexList(path, vertices);
            fuzz::require(!indices.empty(), "an index list is not empty");
            fuzz::require(std::adjacent_find(indices.begin(), indices.end(), std::greater_equal<>()) == indices.end(),
                          "indices are sorted and unique");
            if (vertices > 0) fuzz::require(indices.back() < vertices, "indices are in range");
        } catch (const Error& e) {
            fuzz::requireNamesFile(e, path);
        }
    }
    return 0;
}
