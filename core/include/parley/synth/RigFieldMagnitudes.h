#pragma once
// How far each control of the procedural head's rig moves each vertex at full strength: the
// synthetic corpus' own "elements". Measured like W's (parley::elementLocality), it says how
// local the corpus' motion lets W's elements be (W's figures are compared with it).
#include <string>
#include <vector>

#include "parley/synth/FaceRig.h"

namespace parley::synth {

struct RigFieldMagnitudes {
    std::vector<std::string> controls;  // RigControls::fields() order
    std::vector<float> magnitudes;      // controls x vertices: |posed(control = 1) - neutral|
    std::size_t vertices = 0;
};

RigFieldMagnitudes rigFieldMagnitudes(const FaceRig& rig);

}  // namespace parley::synth
