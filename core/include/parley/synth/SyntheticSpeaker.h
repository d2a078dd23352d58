#pragma once
// A synthetic speaker: identity (its head), talking style and voice, drawn deterministically
// from the corpus seed and the speaker's index.
#include <cstdint>
#include <string>

#include "parley/synth/Espeak.h"
#include "parley/synth/HeadIdentity.h"
#include "parley/synth/TalkingStyle.h"

namespace parley::synth {

struct SyntheticSpeaker {
    std::string name;  // "Speaker01": no underscore, so <subject>_<sentence> splits cleanly
    HeadIdentity identity;
    TalkingStyle style;
    VoiceSettings voice;
    // Which engine speaks: "espeak-ng" with `voice`, or "flite"/"festival" with `engineVoice` at
    // the pace of `voice.rate` (the corpus generator sets these; makeSpeaker leaves espeak-ng).
    std::string engine = "espeak-ng";
    std::string engineVoice;
    double durationStretch() const { return 165.0 / double(voice.rate > 0 ? voice.rate : 165); }
};

SyntheticSpeaker makeSpeaker(std::uint64_t seed, int index, const std::string& language);

}  // namespace parley::synth
