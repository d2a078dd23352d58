#pragma once
// Checkpoint key -> this encoder's parameter name (HF's HubertModel naming without prefix).
// Handles "hubert."/"wav2vec2."/"module." prefixes, HF's parametrizations weight norm
// (original0 = g, original1 = v), torchaudio's names (encoder.transformer.*,
// encoder.feature_projection.*) and fairseq's (post_extract_proj, encoder.pos_conv.0, self_attn,
// fc1/fc2, conv_layers.i.0 / .2 / .2.1).
#include <string>

namespace parley::hubert {

std::string canonicalWeightName(const std::string& checkpointKey);

}  // namespace parley::hubert
