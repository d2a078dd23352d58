#pragma once
// Sample-rate conversion by a rational factor up/down (48 kHz -> 16 kHz is 1/3, 44.1 kHz is
// 160/441) with a bank of precomputed polyphase FIR filters: each output sample is one dot
// product of contiguous taps with contiguous input. libsamplerate's sinc converter handles any
// ratio by interpolating its filter per sample, which made reading 10 minutes of 48 kHz audio
// take 17 s; this takes a fraction of a second for the same stopband. Streaming: the input may
// arrive in chunks of any size and gives the same output as one call.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace parley {

class PolyphaseResampler {
public:
    // The default puts the band edge where libsamplerate's best sinc has it (-0.6 dB at 7.6 kHz,
    // -4.5 at 7.7, -16 at 7.8 for 16 kHz output; theirs -0.3, -3.9, -16.5), so features match
    // those the bundled model was trained on.
    struct Design {
        double passband = 0.93;      // flat up to this fraction of the lower rate's Nyquist
        double attenuationDb = 120;  // rejection from that Nyquist on (no aliasing into the band)
    };
    // The largest interpolation factor (numerator of the reduced ratio) a bank is built for;
    // beyond it the bank would be too large to be worth it (callers fall back to libsamplerate).
    static constexpr std::int64_t kMaxUp = 1024;
    static constexpr std::int64_t kMaxCoefficients = 1 << 22;  // 16 MB of bank

    // True when both rates are whole numbers whose reduced ratio has a numerator of at most
    // kMaxUp and whose bank (at the default design) has at most kMaxCoefficients.
    static bool supports(double fromRate, double toRate);

    PolyphaseResampler(double fromRate, double toRate, Design design);

    void process(const float* in, std::size_t count, std::vector<float>& out);
    // Ends the stream: the outputs up to ceil(inputs * up / down), the filter's tail included.
    void flush(std::vector<float>& out);

    int tapsPerPhase() const { return taps_; }

private:
    // Outputs while their input is there (indices below `available`), up to `limit` in all.
    void produce(std::vector<float>& out, std::int64_t available, std::int64_t limit);
    // The newest input index output n needs: floor((n * down + delay) / up).
    std::int64_t lastInputFor(std::int64_t n) const { return (n * down_ + delay_) / up_; }

    std::int64_t up_ = 1, down_ = 1;
    int taps_ = 0;
    std::int64_t delay_ = 0;      // the prototype filter's centre, in upsampled samples
    std::vector<float> bank_;     // up_ phases of taps_ coefficients, each in input order
    std::vector<float> history_;  // input from index base_ on (zeros before the first sample)
    std::int64_t base_ = 0;
    std::int64_t received_ = 0;  // input samples taken
    std::int64_t produced_ = 0;  // output samples given
};

}  // namespace parley
