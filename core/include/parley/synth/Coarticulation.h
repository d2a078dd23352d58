#pragma once
// Coarticulation by dominance functions (after Cohen and Massaro, 1993): every phoneme segment
// pulls each mouth channel towards its target with a dominance that peaks over the segment and
// decays exponentially before (anticipation) and after (carry-over) it; a channel's value is the
// dominance-weighted mean of all targets. A phoneme that insists on a channel (lip closure for
// /p b m/, the tuck for /f v/) has a high dominance there and wins over its neighbours; one that
// does not care (rounding during /m/) lets the neighbours show through.
#include <array>
#include <vector>

#include "parley/synth/Espeak.h"
#include "parley/synth/TalkingStyle.h"
#include "parley/synth/Visemes.h"

namespace parley::synth {

using MouthFrame = std::array<double, kMouthChannels>;

// Mouth channels at `frames` frames of 1/fps seconds (frame t at time t/fps). The style's
// sharpness narrows the dominance functions; its amplitude is applied later (FaceAnimator).
std::vector<MouthFrame> coarticulate(const std::vector<PhonemeEvent>& phonemes, int sampleRate, double fps,
                                     std::size_t frames, double sharpness);

}  // namespace parley::synth
