#pragma once
// Splits a character into what moves how. The connected component that holds the placed landmarks
// is the skin: the template is fitted to it and it follows by binding. Other components are
// classified by their name (an imported object "Eye_L", "teeth_lower", "Tongue") or, without a
// telling name, by where they sit relative to the template's aligned landmarks: an eyeball near an
// eye centre stays with the head; teeth and tongue inside the mouth follow the jaw below the lip
// line and the head above it. Anything else (brows, lashes, hair cards) follows the surface.
#include <cstdint>
#include <vector>

#include "FaceLandmarks.h"
#include "parley/base/Mesh.h"
#include "parley/character/CharacterBinding.h"

namespace parley::character {

struct PartClassification {
    std::vector<PartMotion> motion;  // per target vertex
    std::vector<TargetPart> parts;
    std::vector<bool> skinTriangle;  // per target triangle: the surface the template fits to
};

// triangles: fan triangulation of target; triangleFace: the polygon each came from.
// landmarkPoints: the user's landmarks on the target.
PartClassification classifyParts(const Mesh& target, const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<std::uint32_t>& triangles,
                                 const std::vector<std::uint32_t>& triangleFace, const FaceLandmarks& face,
                                 const std::vector<Eigen::Vector3d>& landmarkPoints);

}  // namespace parley::character
