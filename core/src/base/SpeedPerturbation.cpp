// Speed perturbation: the standard cheap way to widen a corpus' speaking rates and pitches
// (Kaldi's 0.9/1.0/1.1). The audio is resampled by libsamplerate (the same converter as every
// other rate change in Parley); the motion is resampled in time by the same factor, so the
// mouth still closes where the audio has its /p/.
#include <algorithm>
#include <cmath>

#include "parley/base/Audio.h"
#include "parley/base/AudioEffects.h"
#include "parley/base/Error.h"

namespace parley {

double quantisedSpeed(double factor) {
    if (!(factor > 0) || !std::isfinite(factor)) throw Error("speed perturbation factor must be positive");
    return double(std::max(1L, std::lround(kModelSampleRate * factor))) / kModelSampleRate;
}

std::vector<float> speedPerturb(const std::vector<float>& mono16k, double factor) {
    const double f = quantisedSpeed(factor);
    if (f == 1.0) return mono16k;
    // Reading the samples as if recorded at 16000 f Hz and converting to 16 kHz plays them back
    // f times faster: n samples become round(n / f).
    return resample(mono16k, int(std::lround(kModelSampleRate * f)), kModelSampleRate);
}

std::size_t speedPerturbedFrames(std::size_t frames, double factor) {
    const double f = quantisedSpeed(factor);
    if (f == 1.0 || frames == 0) return frames;
    return std::max<std::size_t>(1, std::size_t(std::llround(double(frames) / f)));
}

VertexSequence speedPerturbMotion(const VertexSequence& s, double factor) {
    const double f = quantisedSpeed(factor);
    if (f == 1.0 || s.frames == 0) return s;
    const auto frames = speedPerturbedFrames(s.frames, f);
    VertexSequence out(frames, s.vertices, s.fps);
    const std::size_t width = s.vertices * 3;
    for (std::size_t i = 0; i < frames; ++i) {
        const double at = std::min(double(i) * f, double(s.frames - 1));
        const auto a = std::size_t(std::floor(at));
        const std::size_t b = std::min(a + 1, s.frames - 1);
        const float w = float(at - double(a));
        const float *fa = s.frame(a), *fb = s.frame(b);
        float* o = out.frame(i);
        for (std::size_t k = 0; k < width; ++k) o[k] = fa[k] + w * (fb[k] - fa[k]);
    }
    return out;
}

}  // namespace parley
