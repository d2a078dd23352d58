// `parley-cli stream` (issue 14): the live path on a file prints its latency and compute, writes
// the frames, and with the whole look-ahead and the clip's statistics they are animate()'s.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "CliRunner.h"
#include "parley/base/Npy.h"

using namespace parley;
using parley::test::runCli;
using parley::test::ScratchDir;
using ::testing::HasSubstr;

namespace {
const std::string kAudio = std::string(PARLEY_RESOURCE_DIR) + "/samples/hello.wav";

double number(const std::string& text, const std::string& pattern) {
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(pattern))) return -1;
    return std::atof(m[1].str().c_str());
}
}  // namespace

TEST(StreamCommand, ReportsLatencyWritesFramesAndMatchesAnimateWhenExact) {
    ScratchDir dir("stream");
    const auto r = runCli(
        dir, {"stream", "--audio", kAudio, "--out", dir.file("live.npy"), "--exact", "--clip-statistics", "--compare"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("latency "));
    EXPECT_THAT(r.out, HasSubstr("chunk compute: median"));
    // The whole look-ahead of the default model is ~0.45 s; the frames then equal animate's.
    const double lookahead = number(r.out, "look-ahead ([0-9.]+) ms");
    EXPECT_GT(lookahead, 400);
    EXPECT_LT(lookahead, 500);
    const double difference = number(r.out, "max difference ([0-9.e+-]+)");
    ASSERT_GE(difference, 0) << r.out;
    EXPECT_LT(difference, 1e-5) << r.out;
    const auto npy = readNpy(dir.file("live.npy"));
    ASSERT_EQ(npy.shape.size(), 2u);
    EXPECT_EQ(npy.shape[0], 178u);  // hello.wav: 5.93 s at 30 fps
}

TEST(StreamCommand, TheLookaheadIsAHundredMillisecondsUnlessAsked) {
    // The latency itself is timing; the look-ahead it is made of is not.
    ScratchDir dir("stream");
    auto r = runCli(dir, {"stream", "--audio", kAudio, "--chunk-ms", "10"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(number(r.out, "look-ahead ([0-9.]+) ms"), 100.0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("chunks of 10.0 ms (160 samples)"));
    r = runCli(dir, {"stream", "--audio", kAudio, "--lookahead-ms", "200"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(number(r.out, "look-ahead ([0-9.]+) ms"), 200.0) << r.out;
}

TEST(StreamCommand, BadOptionsAndFilesAreRefusedByName) {
    ScratchDir dir("stream");
    auto r = runCli(dir, {"stream", "--audio", dir.file("missing.wav")});
    EXPECT_NE(r.status, 0);
    EXPECT_THAT(r.err, HasSubstr("missing.wav"));
    r = runCli(dir, {"stream", "--audio", kAudio, "--chunk-ms", "0"});
    EXPECT_NE(r.status, 0);
    EXPECT_THAT(r.err, HasSubstr("chunk-ms"));
    r = runCli(dir, {"stream", "--audio", kAudio, "--lookahead-ms", "-5"});
    EXPECT_NE(r.status, 0);
    EXPECT_THAT(r.err, HasSubstr("lookahead"));
    r = runCli(dir, {"stream", "--audio", kAudio, "--lookahead-ms", "1e300"});
    EXPECT_NE(r.status, 0);
    EXPECT_THAT(r.err, HasSubstr("lookahead"));
    r = runCli(dir, {"stream", "--audio", kAudio, "--chunk-ms", "1e300"});
    EXPECT_NE(r.status, 0);
    EXPECT_THAT(r.err, HasSubstr("chunk-ms"));
}
