// Region masks of the procedural head (declared in ProceduralHead.h).
#include <algorithm>

#include "FaceRegions.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::synth {

std::map<std::string, VertexIndices> headRegionMasks(const HeadModel& head) {
    std::map<std::string, VertexIndices> masks;
    VertexIndices& lips = masks["lips"];
    VertexIndices& upper = masks["upper"];
    VertexIndices& eyelids = masks["eyelids"];
    VertexIndices& eyes = masks["eyes"];
    VertexIndices& face = masks["face"];
    // The brows, as the head's appearance paints them: the region users scale first (brows x1.5).
    VertexIndices& brows = masks["brows"];
    // The lower edge of the eyes: the lowest lower-lid margin vertex.
    double eyeBottom = 1e9;
    for (const auto& lid : head.lowerLid)
        for (std::uint32_t v : lid) eyeBottom = std::min(eyeBottom, head.rest[v].y);
    for (std::uint32_t v = 0; v < head.rest.size(); ++v) {
        const Vec3& p = head.rest[v];
        const VertexInfo& info = head.info[v];
        // The lip margins (mouthColumn also marks the two shared corners) and the inner lips.
        const bool lipMargin = info.part == VertexPart::UpperLip || info.part == VertexPart::LowerLip ||
                               info.mouthColumn >= 0 ||
                               (info.part == VertexPart::MouthCavity && info.cavityDepth <= 0.3);
        if (lipMargin || vermilionWeight(head, p) > 0.3) lips.push_back(v);
        if (info.eye != 0 && (info.part == VertexPart::UpperLid || info.part == VertexPart::LowerLid ||
                              (info.part == VertexPart::Skin && std::abs(info.row - head.eyeRow) <= 2)))
            eyelids.push_back(v);
        if (info.part == VertexPart::Eyeball) eyes.push_back(v);
        if (info.part == VertexPart::Skin && eyebrowWeight(head, p) > 0.25) brows.push_back(v);
        const double fw = faceWeight(head, p);
        if (fw > 0.5 || info.part != VertexPart::Skin) face.push_back(v);
        if ((fw > 0.5 || info.eye != 0) && p.y >= eyeBottom - 0.05 && std::abs(p.x) < 6.8 &&
            info.part != VertexPart::MouthCavity)
            upper.push_back(v);
    }
    return masks;
}

}  // namespace parley::synth
