#pragma once
// Turns an utterance into rig controls per frame: the mouth from the coarticulated phoneme
// visemes (scaled and skewed by the speaker's style), the upper face from prosody, independent
// of the jaw: brows follow smoothed pitch and loudness and rise (or frown) on pitch accents;
// blinks fall at phrase pauses and, in long runs of speech, at the speaker's blink interval.
#include <vector>

#include "parley/synth/Espeak.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/TalkingStyle.h"

namespace parley::synth {

class Rng;

// Frames for an utterance of `samples` audio samples: the clip's motion covers the audio
// exactly once the audio is padded to framesFor() * sampleRate / fps samples.
std::size_t framesFor(std::size_t samples, int sampleRate, double fps);

std::vector<RigControls> animateUtterance(const Utterance& utterance, const TalkingStyle& style, double fps,
                                          std::size_t frames, Rng& rng);

}  // namespace parley::synth
