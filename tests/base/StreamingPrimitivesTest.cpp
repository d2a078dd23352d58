// The live path's plumbing (issue 14): a resampled stream equals the one-shot resampling in
// length and content whatever the chunking; a stalled consumer cannot grow the frame queue.
#include <gtest/gtest.h>

#include <cmath>

#include "parley/base/Audio.h"
#include "parley/base/BoundedQueue.h"
#include "parley/base/Error.h"
#include "parley/base/StreamResampler.h"

namespace parley {
namespace {

std::vector<float> tone(int rate, double seconds, double hz) {
    std::vector<float> v(std::size_t(rate * seconds));
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(0.5 * std::sin(2 * M_PI * hz * double(i) / rate));
    return v;
}

std::vector<float> streamed(const std::vector<float>& in, std::size_t chunk) {
    StreamResampler r(48000, 16000);
    std::vector<float> out;
    for (std::size_t at = 0; at < in.size(); at += chunk)
        r.process(in.data() + at, std::min(chunk, in.size() - at), out);
    r.flush(out);
    return out;
}

TEST(StreamResampler, ChunkedOutputHasTheRightLengthAndTone) {
    const auto in = tone(48000, 1.0, 440);
    const auto whole = streamed(in, in.size());
    EXPECT_NEAR(double(whole.size()), 16000.0, 2.0);
    // The tone survives: compare with the 16 kHz tone away from the filter's start-up.
    const auto ideal = tone(16000, 1.0, 440);
    double err = 0;
    for (std::size_t i = 200; i + 200 < std::min(whole.size(), ideal.size()); ++i)
        err = std::max(err, double(std::abs(whole[i] - ideal[i])));
    EXPECT_LT(err, 0.01);
    for (std::size_t chunk : {std::size_t(1), std::size_t(480), std::size_t(4097)}) {
        const auto other = streamed(in, chunk);
        ASSERT_EQ(other.size(), whole.size()) << "chunk " << chunk;
        double d = 0;
        for (std::size_t i = 0; i < other.size(); ++i) d = std::max(d, double(std::abs(other[i] - whole[i])));
        EXPECT_LT(d, 1e-4) << "chunk " << chunk;
    }
}

TEST(StreamResampler, RefusesImpossibleRates) {
    EXPECT_THROW(StreamResampler(0, 16000), Error);
    EXPECT_THROW(StreamResampler(48000, -1), Error);
    EXPECT_THROW(StreamResampler(1, 16000000), Error);
}

TEST(BoundedQueue, AStalledConsumerDropsTheOldestAndCountsThem) {
    BoundedQueue<std::vector<float>> q(8);
    for (int i = 0; i < 1000; ++i) q.push(std::vector<float>(100, float(i)));
    EXPECT_EQ(q.size(), 8u);
    EXPECT_EQ(q.dropped(), 992u);
    // What is left is the newest, in order.
    for (int i = 992; i < 1000; ++i) {
        auto item = q.pop();
        ASSERT_TRUE(item);
        EXPECT_EQ((*item)[0], float(i));
    }
    EXPECT_FALSE(q.pop());
}

}  // namespace
}  // namespace parley
