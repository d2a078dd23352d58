#pragma once
// A contact sheet of the procedural head's key mouth and face shapes, for looking at the rig
// (and the picture in docs/): neutral, /a/ open, /u/ rounded, /m/ closed, /f/ tuck,
// smile + brow raise, blink, each frontal over a three-quarter view.
#include <string>
#include <utility>
#include <vector>

#include "parley/render/SoftwareRenderer.h"
#include "parley/synth/FaceRig.h"

namespace parley::synth {

std::vector<std::pair<std::string, RigControls>> visemePoses();
// tileWidth x tileHeight per view; the sheet is one column per pose, two rows of views.
render::Image renderVisemeSheet(const HeadModel& head, int tileWidth, int tileHeight);

}  // namespace parley::synth
