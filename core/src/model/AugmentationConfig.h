#pragma once
// The "augment" key of a model config: AugmentationSettings as JSON. Either a preset name
// ("real-voices") or an object, which may start from a preset and override parts of it:
//
//   "augment": {"preset": "real-voices", "copies": 4, "seed": 0,
//               "gain":      {"p": 0.8, "db": [-12, 6]},
//               "noise":     {"p": 0.5, "snr_db": [5, 30], "kinds": ["white", "pink", "brown", "babble"]},
//               "reverb":    {"p": 0.4, "rt60": [0.15, 0.8], "drr_db": [0, 12]},
//               "telephone": {"p": 0.15},
//               "speed":     {"p": 0.5, "range": [0.9, 1.1]},
//               "vtlp":      {"p": 0.6, "range": [0.9, 1.1]}}
//
// An effect given as a number is its probability; as a two-number array, its range with
// probability 1 ("speed": [0.9, 1.1]; for noise the SNR range, for gain the dB range).
#include <nlohmann/json.hpp>

#include "parley/base/AudioAugmentation.h"

namespace parley::model {

nlohmann::json augmentationToJson(const AugmentationSettings& settings);
AugmentationSettings augmentationFromJson(const nlohmann::json& j);  // throws parley::Error

}  // namespace parley::model
