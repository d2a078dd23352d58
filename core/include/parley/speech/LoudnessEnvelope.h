#pragma once
// Loudness at the animation's frame rate: RMS in dBFS of a window two frames long centred on
// each frame time (t / fps), floored 60 dB below the clip's loudest frame so digital silence
// gives a finite, flat value instead of -inf dominating a correlation.
#include <vector>

namespace parley::speech {

inline constexpr double kEnvelopeFloorDb = 60.0;

std::vector<double> loudnessEnvelope(const std::vector<float>& mono, int sampleRate, double fps, std::size_t frames);

// The loudest RMS (dBFS) over 25 ms windows hopped by 10 ms; -inf for digital silence.
double peakLevelDbfs(const std::vector<float>& mono, int sampleRate);

}  // namespace parley::speech
