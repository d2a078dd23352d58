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

double MelSpectrogram::centreFrequency(int bin, int bins, int sampleRate) {
    return melToHz(hzToMel(sampleRate / 2.0) * (bin + 1) / (bins + 1));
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
    // Edge i is the centre of bin i - 1: 0 Hz, every bin's centre, Nyquist.
    std::vector<double> edges(bins + 2);
    for (int i = 0; i < bins + 2; ++i) edges[i] = centreFrequency(i - 1, bins, sampleRate);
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
    const int64_t pad = kWindow / 2, length = x.size(1);
    namespace F = torch::nn::functional;
    // Reflect padding needs more samples than the pad; very short input is zero-padded instead.
    if (length <= pad) return logMel(F::pad(x, F::PadFuncOptions({pad, pad})).unfold(1, kWindow, kHop)).contiguous();
    // Centred frames (1 + S / hop of them), a block at a time: the whole clip's windowed frames
    // and spectra at once were ~4 KB per frame (120 MB for ten minutes), a block's are a few MB
    // whatever the length.
    const int64_t count = 1 + length / kHop;
    auto out = torch::empty({x.size(0), bins_, count}, x.options());
    constexpr int64_t kBlock = 2048;
    for (int64_t f = 0; f < count; f += kBlock) {
        const int64_t n = std::min(kBlock, count - f);
        out.narrow(2, f, n).copy_(frames(x, 0, f, n, length));
    }
    return out;
}

torch::Tensor MelSpectrogram::frames(const torch::Tensor& piece, int64_t offset, int64_t first, int64_t count,
                                     int64_t clipLength) const {
    namespace F = torch::nn::functional;
    const int64_t pad = kWindow / 2;
    // Each call reflects the clip's ends itself where its frames reach past them, which is what
    // padding the whole clip would have put there.
    const int64_t lo = first * kHop - pad, hi = (first + count - 1) * kHop + kWindow - pad;
    const int64_t a = std::max<int64_t>(lo, 0), b = std::min(hi, clipLength);
    auto x = piece.narrow(1, a - offset, b - a);
    if (a > lo || b < hi)
        x = F::pad(x.unsqueeze(1), F::PadFuncOptions({a - lo, hi - b}).mode(torch::kReflect)).squeeze(1);
    return logMel(x.unfold(1, kWindow, kHop));
}

torch::Tensor MelSpectrogram::logMel(const torch::Tensor& frames) const {
    const auto windowed = frames * window_;
    const auto re = torch::matmul(windowed, cosBasis_);
    const auto im = torch::matmul(windowed, sinBasis_);
    const auto mel = torch::matmul(re * re + im * im, filterbank_);  // (B, frames, bins)
    return torch::log(mel + kPowerFloor).transpose(1, 2);
}

torch::Tensor utteranceNormalised(const torch::Tensor& logMel) {
    if (logMel.size(1) == 0) return logMel;
    const double floor40dB = std::log(1e4);  // 40 dB of power in natural-log units
    auto energy = logMel.mean(0);            // (frames)
    auto speech = (energy > energy.max() - floor40dB).to(logMel.dtype());
    auto mean = (logMel * speech).sum(1, /*keepdim=*/true) / speech.sum().clamp_min(1.0);
    return logMel - mean;
}

}  // namespace parley::model
