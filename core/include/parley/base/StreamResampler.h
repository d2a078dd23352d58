#pragma once
// Sample-rate conversion of a stream that arrives in chunks (a microphone at 44.1 or 48 kHz to
// the model's 16 kHz), with the converter's state carried from chunk to chunk so chunk
// boundaries leave no clicks. Mono float in, mono float out. Whole-number rates in a small ratio
// (every common one) go through a polyphase FIR bank, any other through libsamplerate's sinc.
#include <memory>
#include <vector>

namespace parley {

class StreamResampler {
public:
    // The polyphase bank is flat to 93% of the lower rate's Nyquist and rejects everything above
    // it by 120 dB, whatever the quality. The quality picks libsamplerate's converter for other
    // rates: Medium, its medium sinc (the live input); Best, its best (loadAudio, resample).
    enum class Quality { Medium, Best };
    // Throws parley::Error for rates that are not positive or too far apart for libsamplerate.
    StreamResampler(double fromRate, double toRate, Quality quality = Quality::Medium);
    ~StreamResampler();
    StreamResampler(const StreamResampler&) = delete;
    StreamResampler& operator=(const StreamResampler&) = delete;

    // Converts `count` samples, in bounded pieces whatever `count` is; appends what is ready to
    // `out` (the converter holds back its filter's delay until more input or flush()).
    void process(const float* in, std::size_t count, std::vector<float>& out);
    void flush(std::vector<float>& out);
    double ratio() const { return ratio_; }

private:
    struct State;
    std::unique_ptr<State> state_;
    double ratio_;
};

}  // namespace parley
