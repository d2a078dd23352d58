#pragma once
// Which way a character is shown: the viewports orbit a Y-up world with the face looking down +Z
// (the template's frame), and a character may be modelled Z-up, facing -X, or anything. These
// give the display rotation (Viewport::setModelRotation) that shows it upright and facing the
// camera: from the fit's similarity, from placed landmarks, or from a stated up axis.
#include <QVector>
#include <glm/glm.hpp>
#include <optional>

#include "document/ProjectState.h"
#include "parley/character/Similarity.h"
#include "parley/character/SourceRig.h"

namespace parley::widgets {

enum class CharacterUp { FromLandmarks, Y, Z };

// Target coordinates -> the template's orientation (the rotation of the inverse similarity).
glm::mat3 uprightRotation(const parley::character::Similarity& sourceToTarget);
// From at least three of the placed landmarks that the template also has; nothing when there are
// too few or they are (nearly) collinear.
std::optional<glm::mat3> uprightFromLandmarks(const parley::character::SourceRig& rig,
                                              const QVector<CharacterLandmark>& placed);
// A stated up axis: Y up (identity) or Z up with the face towards -Y (Blender, 3ds Max).
glm::mat3 rotationForUpAxis(CharacterUp up);

}  // namespace parley::widgets
