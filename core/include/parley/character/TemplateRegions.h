#pragma once
// Named vertex regions of a model's template, for naming its elements after what they move
// (e34_lips). Known for Parley's procedural head (lips, eyelids, eyes, upperface, chin, face);
// other topologies have none yet (their elements are then named e0, e1, ...), since checkpoints
// do not store the masks of the dataset they were trained on.
#include <map>
#include <string>

#include "parley/base/Mesh.h"
#include "parley/base/RegionMask.h"

namespace parley::character {

std::map<std::string, VertexIndices> templateRegionMasks(const Mesh& templ);

}  // namespace parley::character
