#pragma once
// Vertex index sets that define regions (lips, upper face, eyelids, face): from index-list files
// (`lve.txt`/`fdd.txt` style: integers separated by commas and/or whitespace) or from FLAME's
// `FLAME_masks.pkl` (a pickled dict of integer index arrays; upper face = forehead + eye_region).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace parley {

using VertexIndices = std::vector<std::uint32_t>;

// Throws naming the file on non-integers, negatives, or an index >= vertexCount (if > 0).
VertexIndices readIndexList(const std::string& path, std::size_t vertexCount = 0);
void writeIndexList(const std::string& path, const VertexIndices& indices);  // atomic
// All masks of a FLAME_masks.pkl, keyed by name; adds "upper" = forehead U eye_region.
std::map<std::string, VertexIndices> readFlameMasks(const std::string& path);

}  // namespace parley
