#pragma once
// Fitting a character: a similarity pre-alignment from the landmarks, optimal-step non-rigid ICP
// of the template onto the target's skin (Amberg et al. 2007: a decreasing stiffness schedule,
// a landmark term, closest points with normal compatibility and rejection at boundaries), then
// the per-vertex binding. Long: reports progress and honours cancel.
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/Progress.h"
#include "parley/character/CharacterBinding.h"
#include "parley/character/Landmarks.h"
#include "parley/character/SourceRig.h"

namespace parley::character {

struct FitOptions {
    // Stiffness per stage (relative: the template is scaled to unit mean edge length); the
    // landmark weight falls with it so the data term decides the details.
    std::vector<double> stiffness{50, 20, 8, 4, 2, 1, 0.5};
    std::vector<double> landmarkWeight{10, 6, 4, 3, 2, 1.5, 1};
    int iterationsPerStage = 3;
    double normalAngleDegrees = 60;                 // closest points whose normals differ more are rejected
    double maxDistanceFraction = 0.08;              // rejected beyond this fraction of the face size
    double falloffStart = 0.03, falloffEnd = 0.10;  // normal offset (fraction of face size) where motion fades out
};

// Throws parley::Error: fewer than the five seed landmarks, unknown names, a landmark off the
// target surface, a target without faces, a fit that diverges; parley::Cancelled on cancel.
CharacterBinding fitCharacter(const Mesh& target, const LandmarkSet& targetLandmarks, const SourceRig& rig,
                              const FitOptions& options = {}, const Progress& progress = {});

// The automatic first guess: from the five seed landmarks (eyes, nose tip, mouth corners), every
// other landmark of the rig, placed by the similarity fit and snapped to the target's surface.
// Landmarks already in `placed` are kept.
LandmarkSet guessLandmarks(const Mesh& target, const LandmarkSet& placed, const SourceRig& rig);

}  // namespace parley::character
