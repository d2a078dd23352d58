#pragma once
// Pictures of a character for the CLI, the docs and thumbnails, rendered by the software
// rasteriser. Characters arrive in any orientation; every picture turns them into the template's
// frontal view first (through the fitted similarity, or the one given).
#include "parley/base/Mesh.h"
#include "parley/character/CharacterBinding.h"
#include "parley/character/Landmarks.h"
#include "parley/character/Similarity.h"
#include "parley/render/SoftwareRenderer.h"

namespace parley::character {

// The mesh with a coloured spot at every landmark (red: the five seeds, blue: the rest).
// `toFront` maps the mesh's frame to the template's (identity for the template itself).
render::Image renderLandmarks(const Mesh& mesh, const LandmarkSet& landmarks, const Similarity& toFront, int width,
                              int height);
// Three tiles side by side: the character with its landmarks, the template fitted onto it, and
// the fit's residual as a heat map on the character (blue: on the template's surface, red: at or
// beyond `residualScale`; 0 = 2% of the face size).
render::Image renderFitSheet(const CharacterBinding& binding, int tileWidth, int tileHeight, double residualScale = 0);
// One frame of the character (target positions, 3 N floats), frontal.
render::Image renderCharacter(const CharacterBinding& binding, const float* positions, int width, int height,
                              double yawDegrees = 0);

}  // namespace parley::character
