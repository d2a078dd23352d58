#pragma once
// Smooth region weights on the neutral head (cm), shared by the rig (where a control acts), the
// masks (which vertices the metrics look at) and the appearance (what is lip, brow, skin).
#include "parley/synth/ProceduralHead.h"

namespace parley::synth {

// Height of the lip line at lateral offset x.
double lipLineY(const HeadModel& head, double x);
// 1 on the red of the lips, 0 on skin; a soft edge of about 1 mm.
double vermilionWeight(const HeadModel& head, const Vec3& p);
// Where the lip controls act: the lips and the skin around them (orbicularis), smooth to 0.
double perioralWeight(const HeadModel& head, const Vec3& p);
// The eyebrow hair band (both sides).
double eyebrowWeight(const HeadModel& head, const Vec3& p);
// Forehead and brows that brow raise/frown move, 1 at the brows fading up to the hairline.
double browRegionWeight(const HeadModel& head, const Vec3& p);
// Front of the head: the face proper (not the neck, back or top of the head).
double faceWeight(const HeadModel& head, const Vec3& p);

}  // namespace parley::synth
