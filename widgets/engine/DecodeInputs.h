#pragma once
// What the engine's current animation was decoded from, published with it: exports that decode
// again (blend shapes: the weights rather than the vertices) use exactly the features, style mix
// and gains the user saw, without re-reading the audio or the style clips.
#include <memory>
#include <vector>

#include "parley/base/Audio.h"
#include "parley/base/Mesh.h"
#include "parley/model/Animator.h"

namespace parley::widgets {

struct DecodeInputs {
    std::shared_ptr<const parley::model::Animator> animator;
    std::shared_ptr<const parley::model::AudioFeatures> features;
    std::shared_ptr<const parley::AudioClip> audio;  // null: no silence gate
    std::shared_ptr<const parley::Mesh> templ;
    parley::model::StyleStats style;
    parley::model::ElementGains gains;
};

}  // namespace parley::widgets
