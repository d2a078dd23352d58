#pragma once
// The "hubert" encoder: a pretrained HuBERT (parley/hubert) giving 50 Hz features from raw
// 16 kHz samples: the last layer by default, another layer, or a learned weighted sum.
// The weights come from `weights` or the default location (parley/hubert/WeightsLocation.h);
// without them the error says which files to download and where to put them.
#include "model/AudioEncoder.h"

namespace parley::model {

std::shared_ptr<AudioEncoderImpl> makeHubertAudioEncoder(const ModelConfig& config, const std::string& weights);

}  // namespace parley::model
