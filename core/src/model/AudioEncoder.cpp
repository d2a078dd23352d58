#include "model/AudioEncoder.h"

#include "model/HubertAudioEncoder.h"
#include "model/MelAudioEncoder.h"
#include "parley/base/Error.h"

namespace parley::model {

std::shared_ptr<AudioEncoderImpl> makeAudioEncoder(const ModelConfig& config, const std::string& hubertWeights) {
    if (config.encoder == "mel") return std::make_shared<MelAudioEncoderImpl>(config);
    if (config.encoder == "hubert") return makeHubertAudioEncoder(config, hubertWeights);
    throw Error("unknown audio encoder '" + config.encoder + "' (expected mel or hubert)");
}

}  // namespace parley::model
