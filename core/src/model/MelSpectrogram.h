#pragma once
// Log-mel filterbank of 16 kHz mono audio at 50 frames/s (25 ms Hann window, hop 320 samples,
// centred frames with reflect padding), computed with plain torch ops: framing by unfold, a DFT
// as a matrix product, an HTK-scale triangular filterbank, log with a small floor.
#include <cmath>

#include <torch/torch.h>

namespace parley::model {

// Per-utterance cepstral-mean-style normalisation of (bins, frames) log-mel frames: subtracts
// each bin's mean over the utterance's speech frames (those within 40 dB of its loudest), so a
// microphone's or room's colouring and the recording level, constant over a clip, leave the
// features alone; silence frames are left out of the mean so a long pause does not shift it.
torch::Tensor utteranceNormalised(const torch::Tensor& logMel);

class MelSpectrogram {
public:
    static constexpr int kHop = 320;     // 20 ms at 16 kHz -> 50 Hz frames
    static constexpr int kWindow = 400;  // 25 ms
    // Added to the mel power before the log: digital silence reads as logFloor().
    static constexpr double kPowerFloor = 1e-6;
    static double logFloor() { return std::log(kPowerFloor); }
    // `warp` != 1 warps the filterbank's frequency axis for vocal tract length perturbation
    // (VTLP, Jaitly & Hinton 2013): the energy at f Hz is read as if it were at warp * f (up to
    // 4.8 kHz, then linearly back to Nyquist), as a shorter (warp > 1) or longer vocal tract
    // would move the formants. Training-time augmentation only; 1 is the plain filterbank.
    explicit MelSpectrogram(int bins, int sampleRate = 16000, double warp = 1.0);

    // (S) or (B, S) samples -> (B, bins, 1 + S / hop) log-mel frames.
    torch::Tensor operator()(const torch::Tensor& samples) const;
    // Frames [first, first + count) of a clip `clipLength` samples long (over 200) of which
    // `piece` (B, n) holds samples [offset, offset + n): at least those the frames read, i.e.
    // from first * hop - 200 to (first + count - 1) * hop + 200 clipped to the clip. The same
    // numbers operator() gives those frames, so a clip can be read in pieces.
    torch::Tensor frames(const torch::Tensor& piece, int64_t offset, int64_t first, int64_t count,
                         int64_t clipLength) const;
    int bins() const { return bins_; }
    // The centre of mel bin `bin` of a `bins`-bin filterbank, in Hz (unwarped); -1 and `bins`
    // give the filterbank's outer edges, 0 Hz and Nyquist.
    static double centreFrequency(int bin, int bins, int sampleRate);
    // Log-mel frames of explicit windows (B, F, window) -> (B, bins, F), padding already done by
    // the caller: the live stream frames its own samples exactly as operator() would.
    torch::Tensor ofWindows(const torch::Tensor& windows) const { return logMel(windows); }
    // The VTLP frequency map itself: f Hz -> the frequency the filterbank reads it at.
    static double warpFrequency(double hz, double warp, int sampleRate);
    // The filterbank itself (fft bins x mel bins), for tests.
    const torch::Tensor& filterbank() const { return filterbank_; }

private:
    torch::Tensor logMel(const torch::Tensor& frames) const;  // (B, F, window) -> (B, bins, F)
    int bins_;
    torch::Tensor window_, cosBasis_, sinBasis_, filterbank_;
};

}  // namespace parley::model
