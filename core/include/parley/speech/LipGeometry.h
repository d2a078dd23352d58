#pragma once
// The handful of vertices the lip metrics follow, for one topology, and the per-frame measures
// taken from them. Distances are Euclidean, in the data's units, and invariant to rigid head
// motion: lip gap and mouth width are between lip points; jaw opening is between the chin and
// a point on the skull (the nose bridge) that no mouth or brow control moves.
#include <cstdint>
#include <string>
#include <vector>

#include "parley/base/VertexSequence.h"

namespace parley::speech {

struct LipGeometry {
    std::uint32_t upperLip = 0;    // upper lip margin on the midline
    std::uint32_t lowerLip = 0;    // lower lip margin on the midline
    std::uint32_t leftCorner = 0;  // mouth corners
    std::uint32_t rightCorner = 0;
    std::uint32_t chin = 0;         // moves with the jaw
    std::uint32_t skullAnchor = 0;  // moves with the head only
    std::size_t vertexCount = 0;    // of the topology these indices belong to (0 = unchecked)
};

// The procedural head's (every synthetic speaker and the bundled model share its topology):
// its lip margin midline, the shared corner vertices of the lip rows, the skin vertex nearest
// its chin point, and the one nearest its nose bridge.
LipGeometry proceduralHeadLipGeometry();
// "U,L,LC,RC,CHIN,ANCHOR" (six vertex indices) for other topologies; throws parley::Error.
LipGeometry parseLipGeometry(const std::string& text);

struct LipTracks {
    std::vector<double> gap;    // |upperLip - lowerLip| per frame
    std::vector<double> width;  // |leftCorner - rightCorner|
    std::vector<double> jaw;    // |chin - skullAnchor|
    double fps = 30;
    std::size_t frames() const { return gap.size(); }
};

// Throws parley::Error when an index is out of range or the vertex count differs from the
// geometry's topology (message names both counts).
LipTracks measureLips(const VertexSequence& sequence, const LipGeometry& geometry);
// The same measures of one pose (a template's 3N positions): the rest values.
LipTracks measureLips(const std::vector<float>& positions, const LipGeometry& geometry);

}  // namespace parley::speech
