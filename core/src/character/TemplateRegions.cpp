#include "parley/character/TemplateRegions.h"

#include "parley/character/SourceRig.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::character {

std::map<std::string, VertexIndices> templateRegionMasks(const Mesh& templ) {
    std::map<std::string, VertexIndices> out;
    if (!isProceduralHeadTopology(templ)) return out;
    auto masks = synth::headRegionMasks(synth::buildHead());
    for (auto& [name, indices] : masks) out[name == "upper" ? "upperface" : name] = std::move(indices);
    // The chin region the fit moves rigidly with the jaw: elements that open the mouth live there.
    out["chin"] = sourceRigFor(templ).jawVertices;
    return out;
}

}  // namespace parley::character
