#include "parley/synth/SyntheticSpeaker.h"

#include <cstdio>

#include "parley/synth/Random.h"

namespace parley::synth {

SyntheticSpeaker makeSpeaker(std::uint64_t seed, int index, const std::string& language) {
    SyntheticSpeaker s;
    char name[32];
    std::snprintf(name, sizeof name, "Speaker%02d", index + 1);
    s.name = name;
    Rng identityRng(mixSeed(seed, hashTag("identity"), std::uint64_t(index)));
    s.identity = HeadIdentity::random(identityRng);
    Rng styleRng(mixSeed(seed, hashTag("style"), std::uint64_t(index)));
    s.style = TalkingStyle::random(styleRng);
    Rng voiceRng(mixSeed(seed, hashTag("voice"), std::uint64_t(index)));
    // espeak-ng's standard variants: m1-m7 (male), f1-f5 (female); pitch follows the voice.
    static const char* kMale[] = {"m1", "m2", "m3", "m4", "m5", "m6", "m7"};
    static const char* kFemale[] = {"f1", "f2", "f3", "f4", "f5"};
    const bool female = voiceRng.uniform() < 0.5;
    s.voice.language = language;
    s.voice.variant = female ? kFemale[voiceRng.index(5)] : kMale[voiceRng.index(7)];
    s.voice.pitch = int(female ? voiceRng.uniform(50, 75) : voiceRng.uniform(25, 50));
    s.voice.range = int(voiceRng.uniform(35, 85));
    s.voice.rate = int(voiceRng.uniform(145, 185));
    return s;
}

}  // namespace parley::synth
