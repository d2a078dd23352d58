#pragma once
// Binds target vertices to the registered template: the closest registered triangle, its
// barycentric coordinates and the signed offset along its normal. Near an opening (lips, lids),
// where closed lips touch, a vertex binds only to triangles of its own side of the opening, so a
// character's upper lip never follows the template's lower lip.
#include <vector>

#include "parley/character/CharacterBinding.h"
#include "parley/character/SourceRig.h"
#include <Eigen/Core>
#include <cstdint>

namespace parley::character {

struct BindSettings {
    double falloffStart = 0, falloffEnd = 0;  // target units: normal offsets where motion fades out
};

// registered: the template fitted to the target (target frame). Fills binding.bindings for every
// vertex whose motion is Surface (others get weight 0) and returns each vertex's distance to the
// registered surface.
// targetTriangles decide the side of a vertex that lies on the opening itself (the margin of
// closed lips) by the triangles around it.
std::vector<float> bindToSurface(const std::vector<Eigen::Vector3d>& targetPoints,
                                 const std::vector<std::uint32_t>& targetTriangles,
                                 const std::vector<PartMotion>& motion, const SourceRig& rig,
                                 const std::vector<Eigen::Vector3d>& registered, const BindSettings& settings,
                                 std::vector<VertexBinding>& bindings);

}  // namespace parley::character
