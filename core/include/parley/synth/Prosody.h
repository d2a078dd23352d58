#pragma once
// Per-frame prosody of an utterance, measured from its audio: loudness and fundamental
// frequency (autocorrelation pitch tracker). Drives the upper face, which in people follows
// intonation and emphasis rather than the jaw.
#include <vector>

namespace parley::synth {

struct Prosody {
    std::vector<double> energyDb;  // RMS level per frame, dB re full scale (floor -80)
    std::vector<double> f0;        // Hz per frame, 0 where unvoiced
};

Prosody analyseProsody(const std::vector<float>& samples, int sampleRate, double fps, std::size_t frames);

// Gaussian smoothing of a per-frame series (sigma in frames), edges handled by renormalising.
std::vector<double> smoothSeries(const std::vector<double>& x, double sigmaFrames);

}  // namespace parley::synth
