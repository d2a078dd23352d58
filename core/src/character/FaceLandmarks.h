#pragma once
// The template's landmarks as points of one pose of the template (aligned or registered, in the
// target's frame), with the axes and opening curves derived from them.
#include <Eigen/Core>
#include <vector>

#include "FaceFrame.h"
#include "parley/character/SourceRig.h"

namespace parley::character {

struct FaceLandmarks {
    Eigen::Vector3d eye[2], eyeInner[2], eyeOuter[2];  // 0 left, 1 right
    Eigen::Vector3d mouthLeft, mouthRight, upperLip, lowerLip, noseTip, chin;
    FaceAxes axes;
    OpeningCurve lips, lids[2];
    double eyeWidth = 0, mouthWidth = 0;
};

// `pose`: the template's vertices in some pose. Landmarks the rig lacks fall back on the seeds
// (eye corners on the eye centre, lip midpoints on the mouth corners' midpoint).
FaceLandmarks faceLandmarks(const SourceRig& rig, const std::vector<Eigen::Vector3d>& pose);

}  // namespace parley::character
