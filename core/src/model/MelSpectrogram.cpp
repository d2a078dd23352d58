#include "model/MelSpectrogram.h"

#include <algorithm>
#include <cmath>

namespace parley::model {

namespace {
double hzToMel(double hz) { return 2595.0 * std::log10(1.0 + hz / 700.0); }
double melToHz(double mel) { return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0); }
}  // namespace

double MelSpectrogram::warpFrequency(double hz, double warp, int sampleRate) {
    if (warp == 1.0) return hz;  // exactly the unwarped filterbank, bit for bit
    // Piecewise linear so that Nyquist stays Nyquist: no energy is warped out of the band.
    const double nyquist = sampleRate / 2.0, high = 4800.0 * std::min(warp, 1.0);
    const double knee = high / warp;
    if (hz <= knee) return hz * warp;
    return nyquist - (nyquist - high) / (nyquist - knee) * (nyquist - hz);
}

MelSpectrogram::MelSpectrogram(int bins, int sampleRate, double warp) : bins_(bins) {
    const int n = kWindow, fftBins = kWindow / 2 + 1;
    auto opts = torch::TensorOptions().dtype(torch::kFloat32);
    window_ = torch::hann_window(n, /*periodic=*/true, opts);
    auto t = torch::arange(n, torch::kFloat64).unsqueeze(1);
    auto k = torch::arange(fftBins, torch::kFloat64).unsqueeze(0);
    auto phase = 2.0 * M_PI * t * k / n;
    cosBasis_ = torch::cos(phase).to(torch::kFloat32);
    sinBasis_ = torch::sin(phase).to(torch::kFloat32);

    // Triangles equally spaced on the mel scale between 0 Hz and Nyquist.
    filterbank_ = torch::zeros({fftBins, bins}, opts);
    auto fb = filterbank_.accessor<float, 2>();
    const double melMax = hzToMel(sampleRate / 2.0);
    std::vector<double> edges(bins + 2);
    for (int i = 0; i < bins + 2; ++i) edges[i] = melToHz(melMax * i / (bins + 1));
    for (int m = 0; m < bins; ++m) {
        const double lo = edges[m], mid = edges[m + 1], hi = edges[m + 2];
        for (int f = 0; f < fftBins; ++f) {
            const double hz = warpFrequency(double(f) * sampleRate / n, warp, sampleRate);
            double w = 0;
            if (hz > lo && hz <= mid) w = (hz - lo) / (mid - lo);
            else if (hz > mid && hz < hi) w = (hi - hz) / (hi - mid);
            fb[f][m] = float(w);
        }
    }
}

torch::Tensor MelSpectrogram::operator()(const torch::Tensor& samples) const {
    auto x = samples.dim() == 1 ? samples.unsqueeze(0) : samples;
    x = x.to(torch::kFloat32);
    const int64_t pad = kWindow / 2;
    // Reflect padding needs more samples than the pad; very short input is zero-padded instead.
    if (x.size(1) > pad)
        x = torch::nn::functional::pad(x.unsqueeze(1), torch::nn::functional::PadFuncOptions({pad, pad}).mode(torch::kReflect))
                .squeeze(1);
    else
        x = torch::nn::functional::pad(x, torch::nn::functional::PadFuncOptions({pad, pad}));
    // Frames: (B, F, window); F = 1 + S / hop for centred frames.
    auto frames = x.unfold(1, kWindow, kHop) * window_;
    auto re = torch::matmul(frames, cosBasis_);
    auto im = torch::matmul(frames, sinBasis_);
    auto power = re * re + im * im;
    auto mel = torch::matmul(power, filterbank_);
    return torch::log(mel + 1e-6).transpose(1, 2).contiguous();
}

torch::Tensor utteranceNormalised(const torch::Tensor& logMel) {
    if (logMel.size(1) == 0) return logMel;
    const double floor40dB = std::log(1e4);   // 40 dB of power in natural-log units
    auto energy = logMel.mean(0);                               // (frames)
    auto speech = (energy > energy.max() - floor40dB).to(logMel.dtype());
    auto mean = (logMel * speech).sum(1, /*keepdim=*/true) / speech.sum().clamp_min(1.0);
    return logMel - mean;
}

}  // namespace parley::model
