#pragma once
// How the procedural head looks when rendered: per-vertex colours for skin, lips, brows, eyes
// (sclera, iris, pupil) and the mouth's interior, and a one-call render of a posed head.
#include <vector>

#include "parley/render/SoftwareRenderer.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::synth {

std::vector<float> headColors(const HeadModel& head);  // 3 floats (sRGB, 0..1) per vertex
// Renders `positions` (3N floats in metres, the head's topology) framed on the neutral head, so
// successive frames line up. yaw in degrees (0 = frontal).
render::Image renderHead(const HeadModel& head, const std::vector<float>& positions, int width, int height,
                         double yawDegrees = 0, const std::vector<float>* colors = nullptr);

}  // namespace parley::synth
