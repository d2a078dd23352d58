// The polyphase converter that reads 44.1/48 kHz files and microphones at the model's 16 kHz
// (issue 17's long-audio path): what it keeps, what it rejects, where it puts the signal in
// time, and that chunking changes nothing. The answers are the filter's specification.
#include <gtest/gtest.h>

#include <samplerate.h>

#include <algorithm>
#include <cmath>

#include "base/PolyphaseResampler.h"
#include "parley/base/StreamResampler.h"

namespace parley {
namespace {

std::vector<float> tone(int rate, double seconds, double hz, double amplitude = 0.5) {
    std::vector<float> v(std::size_t(rate * seconds));
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(amplitude * std::sin(2 * M_PI * hz * double(i) / rate));
    return v;
}

std::vector<float> convert(const std::vector<float>& in, int from, int to, std::size_t chunk = 0) {
    PolyphaseResampler r(from, to, PolyphaseResampler::Design{});
    std::vector<float> out;
    if (chunk == 0) chunk = std::max<std::size_t>(in.size(), 1);
    for (std::size_t at = 0; at < in.size(); at += chunk)
        r.process(in.data() + at, std::min(chunk, in.size() - at), out);
    r.flush(out);
    return out;
}

// Root mean square away from the filter's start and end.
double rms(const std::vector<float>& v, std::size_t margin) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = margin; i + margin < v.size(); ++i, ++n) sum += double(v[i]) * v[i];
    return std::sqrt(sum / double(std::max<std::size_t>(n, 1)));
}

TEST(PolyphaseResampler, PicksTheUsualRatesAndLeavesTheRestToLibsamplerate) {
    EXPECT_TRUE(PolyphaseResampler::supports(48000, 16000));
    EXPECT_TRUE(PolyphaseResampler::supports(44100, 16000));  // 160 / 441
    EXPECT_TRUE(PolyphaseResampler::supports(22050, 16000));  // espeak-ng's rate
    EXPECT_TRUE(PolyphaseResampler::supports(8000, 16000));
    EXPECT_TRUE(PolyphaseResampler::supports(16000, 8000));
    EXPECT_FALSE(PolyphaseResampler::supports(16000, 14545));  // a speed perturbation's rate
    EXPECT_FALSE(PolyphaseResampler::supports(44100.5, 16000));
    EXPECT_FALSE(PolyphaseResampler::supports(0, 16000));
}

TEST(PolyphaseResampler, KeepsThePassbandAndRejectsWhatWouldAlias) {
    for (int from : {48000, 44100, 22050}) {
        // 1 and 7 kHz pass at their level (the passband ends at 7.44 kHz)...
        for (double hz : {1000.0, 7000.0}) {
            const auto out = convert(tone(from, 1.0, hz), from, 16000);
            EXPECT_NEAR(rms(out, 2000) / (0.5 / std::sqrt(2.0)), 1.0, 1e-3) << from << " Hz, " << hz << " Hz tone";
        }
        // ...and 9 and 10.5 kHz, which 16 kHz would fold onto 7 and 5.5 kHz, are gone (120 dB).
        for (double hz : {9000.0, 10500.0}) {
            if (hz >= from / 2.0) continue;
            const auto out = convert(tone(from, 1.0, hz), from, 16000);
            EXPECT_LT(20 * std::log10(rms(out, 2000) / (0.5 / std::sqrt(2.0))), -110) << from << " Hz, " << hz << " Hz";
        }
    }
}

TEST(PolyphaseResampler, UpsamplingRemovesTheImages) {
    // 8 kHz telephone audio to 16 kHz: a 3 kHz tone stays, its image at 5 kHz must not appear.
    const auto out = convert(tone(8000, 1.0, 3000), 8000, 16000);
    const auto ideal = tone(16000, 1.0, 3000);
    ASSERT_EQ(out.size(), ideal.size());
    double err = 0;
    for (std::size_t i = 1000; i + 1000 < out.size(); ++i) err = std::max(err, double(std::abs(out[i] - ideal[i])));
    EXPECT_LT(err, 1e-4);  // any image would show as a difference of its size
}

TEST(PolyphaseResampler, AddsNoDelay) {
    // An impulse at input sample 4800 (0.1 s at 48 kHz) peaks at output sample 1600.
    std::vector<float> in(48000, 0.f);
    in[4800] = 1.f;
    const auto out = convert(in, 48000, 16000);
    EXPECT_EQ(std::max_element(out.begin(), out.end()) - out.begin(), 1600);
    // And a 44.1 kHz tone lands on the 16 kHz tone of the same phase.
    const auto tone44 = convert(tone(44100, 1.0, 440), 44100, 16000);
    const auto ideal = tone(16000, 1.0, 440);
    double err = 0;
    for (std::size_t i = 1000; i + 1000 < ideal.size(); ++i)
        err = std::max(err, double(std::abs(tone44[i] - ideal[i])));
    EXPECT_LT(err, 1e-4);
}

TEST(PolyphaseResampler, GivesTheSameSamplesWhateverTheChunking) {
    const auto in = tone(44100, 0.5, 523.25);
    const auto whole = convert(in, 44100, 16000);
    EXPECT_EQ(whole.size(), std::size_t(std::ceil(double(in.size()) * 160 / 441)));
    for (std::size_t chunk : {std::size_t(1), std::size_t(441), std::size_t(4097)})
        EXPECT_EQ(convert(in, 44100, 16000, chunk), whole) << "chunk " << chunk;
}

TEST(PolyphaseResampler, AgreesWithLibsamplerateBestOnSpeechLikeNoise) {
    // Band-limited noise (below 7 kHz, where both filters are flat): the two converters give
    // the same signal to within their passband ripple and the difference of their bandwidths.
    std::vector<float> in(48000);
    std::uint32_t state = 12345;
    for (float& v : in) {
        state = state * 1664525u + 1013904223u;
        v = float(state >> 8) / float(1u << 24) - 0.5f;
    }
    const auto lowpassed = convert(convert(in, 48000, 14000), 14000, 48000);
    const auto ours = convert(lowpassed, 48000, 16000);
    std::vector<float> theirs(ours.size() + 64);
    SRC_DATA data{};
    data.data_in = lowpassed.data();
    data.input_frames = long(lowpassed.size());
    data.data_out = theirs.data();
    data.output_frames = long(theirs.size());
    data.src_ratio = 1.0 / 3.0;
    ASSERT_EQ(src_simple(&data, SRC_SINC_BEST_QUALITY, 1), 0);
    double diff = 0, level = 0;
    for (std::size_t i = 2000; i + 2000 < ours.size(); ++i) {
        diff = std::max(diff, double(std::abs(ours[i] - theirs[i])));
        level = std::max(level, double(std::abs(ours[i])));
    }
    EXPECT_LT(diff, 1e-3 * level);
}

TEST(StreamResampler, FlushesToTheRoundedLengthAtTheUsualRates) {
    // The callers fix the length to round(n * ratio); the converter lands within a sample of it.
    for (int from : {48000, 44100, 22050, 8000}) {
        StreamResampler r(from, 16000, StreamResampler::Quality::Best);
        const auto in = tone(from, 0.37, 300);
        std::vector<float> out;
        r.process(in.data(), in.size(), out);
        r.flush(out);
        EXPECT_NEAR(double(out.size()), double(in.size()) * 16000 / from, 1.0) << from;
    }
}

}  // namespace
}  // namespace parley
