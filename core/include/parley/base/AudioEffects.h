#pragma once
// The signal-level effects training-time augmentation is made of, each usable on its own (and
// tested on its own): level, additive noise at a chosen SNR, a synthetic room, a telephone
// channel and speed perturbation. All work on 16 kHz mono float audio and keep its length,
// except speed perturbation, which changes the duration on purpose (speedPerturbMotion changes
// the motion to match). Noise and impulse responses are drawn from a seed: the same seed gives
// bit-identical samples.
#include <cstdint>
#include <string>
#include <vector>

#include "parley/base/VertexSequence.h"

namespace parley {

enum class NoiseKind { None, White, Pink, Brown, Babble };
std::string noiseKindName(NoiseKind kind);             // "none", "white", "pink", "brown", "babble"
NoiseKind noiseKindFromName(const std::string& name);  // throws Error for unknown names

// Root mean square of the samples (0 for none).
double rmsOf(const std::vector<float>& samples);

// Multiplies by 10^(dB / 20).
void applyGainDb(std::vector<float>& samples, double db);

// `count` samples of unit-RMS noise: white (flat), pink (-3 dB/octave, Kellet's filter) or
// brown (-6 dB/octave, a leaky integrator with the mean removed). Babble is made by babbleNoise.
std::vector<float> coloredNoise(NoiseKind kind, std::size_t count, std::uint64_t seed);

// Several other voices talking at once: `talkers` of `sources`, each from a random offset and
// looped, summed and scaled to unit RMS. Pink noise when there are no sources with sound.
std::vector<float> babbleNoise(const std::vector<const std::vector<float>*>& sources, std::size_t count, int talkers,
                               std::uint64_t seed);

// signal + noise scaled so that 10 log10(P_signal / P_noise) = snrDb over the whole clip; the
// noise is looped or cut to the signal's length. A silent signal is returned unchanged (an SNR
// of silence is undefined).
std::vector<float> addNoiseAtSnr(const std::vector<float>& signal, const std::vector<float>& noise, double snrDb);

// A synthetic room impulse response: the direct path (1 at sample 0), then from 2.5 ms on
// exponentially decaying Gaussian noise that falls by 60 dB in rt60 seconds, scaled so the tail
// holds 10^(-drrDb / 10) of the direct path's energy (drrDb: direct-to-reverberant ratio).
// Length rt60 seconds.
std::vector<float> roomImpulseResponse(double rt60, double drrDb, int sampleRate, std::uint64_t seed);

// Linear convolution (by FFT) cut to the signal's length, so timing against the motion holds.
std::vector<float> convolveSameLength(const std::vector<float>& signal, const std::vector<float>& impulse);

// A narrowband telephone channel: 16 kHz -> 8 kHz (libsamplerate, which low-passes at 4 kHz),
// a 300-3400 Hz band-pass, 8-bit mu-law companding (G.711-like quantisation), back to 16 kHz.
std::vector<float> telephoneChannel(const std::vector<float>& mono16k);

// Mu-law companding to 8 bits and back (mu = 255), samples clamped to [-1, 1].
std::vector<float> muLawRoundTrip(const std::vector<float>& samples);

// Speed perturbation (Ko et al. 2015): played back `factor` times faster, so duration and pitch
// change together. libsamplerate needs integer rates: the factor used is quantisedSpeed(factor)
// = round(16000 factor) / 16000, and the result has round(n / that) samples.
double quantisedSpeed(double factor);
std::vector<float> speedPerturb(const std::vector<float>& mono16k, double factor);

// The motion of a speed-perturbed clip: the same frame rate, round(frames / factor) frames,
// frame i being the source at time i * factor / fps (linear interpolation), so it stays in step
// with speedPerturb's audio.
VertexSequence speedPerturbMotion(const VertexSequence& sequence, double factor);
// How many frames speedPerturbMotion makes of `frames` (at least 1; `frames` itself at factor 1).
std::size_t speedPerturbedFrames(std::size_t frames, double factor);

}  // namespace parley
