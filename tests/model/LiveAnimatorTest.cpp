// The live stream (issue 14): with the network's whole look-ahead and the clip's own statistics
// it gives animate()'s frames; any chunking gives the same frames; style changes apply from the
// next frame; bad input is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/model/Animator.h"
#include "parley/model/LiveAnimator.h"

namespace parley::model {
namespace {

const std::string kModel = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";
const std::string kAudio = std::string(PARLEY_RESOURCE_DIR) + "/samples/hello.wav";

// hello.wav with silence either side, so the silence gate and both clip ends are exercised.
AudioClip paddedHello() {
    AudioClip audio = loadAudio(kAudio);
    std::vector<float> padded(8000, 0.f);
    padded.insert(padded.end(), audio.mono16k.begin(), audio.mono16k.end());
    padded.resize(padded.size() + 12000, 0.f);
    audio.mono16k = padded;
    return audio;
}

// Streams `audio` in chunks of `chunk` samples; the frames, checked to arrive once and in order.
// `midway` runs once after half the audio has been pushed.
VertexSequence stream(LiveAnimator& live, const std::vector<float>& audio, std::size_t chunk, std::size_t vertices,
                      const std::function<void()>& midway = {}) {
    VertexSequence out(0, vertices, live.fps());
    const std::size_t width = 3 * vertices;
    auto sink = [&](const float* rows, std::size_t first, std::size_t count) {
        EXPECT_EQ(first, out.frames);
        out.data.insert(out.data.end(), rows, rows + count * width);
        out.frames += count;
    };
    bool called = false;
    for (std::size_t at = 0; at < audio.size(); at += chunk) {
        if (midway && !called && at >= audio.size() / 2) {
            midway();
            called = true;
        }
        live.push(audio.data() + at, std::min(chunk, audio.size() - at), sink);
    }
    live.finish(sink);
    return out;
}

double maxDifference(const VertexSequence& a, const VertexSequence& b, std::size_t fromFrame = 0) {
    double err = 0;
    const std::size_t width = 3 * a.vertices;
    for (std::size_t i = fromFrame * width; i < std::min(a.data.size(), b.data.size()); ++i)
        err = std::max(err, double(std::abs(a.data[i] - b.data[i])));
    return err;
}

double largestMotion(const VertexSequence& s, const Mesh& templ) {
    double m = 0;
    for (std::size_t f = 0; f < s.frames; ++f)
        for (std::size_t i = 0; i < templ.positions.size(); ++i)
            m = std::max(m, double(std::abs(s.frame(f)[i] - templ.positions[i])));
    return m;
}

// The default model, padded hello.wav, the neutral style and their offline animation.
class LiveAnimatorTest : public ::testing::Test {
protected:
    Animator animator{kModel};
    Mesh templ = animator.defaultTemplate();
    AudioClip audio = paddedHello();
    StyleStats style = animator.neutralStyle();
    VertexSequence offline() { return animator.animate(audio, style, templ); }
    // A live animator with the clip's own statistics.
    std::unique_ptr<LiveAnimator> withClipStatistics(const LiveOptions& options) {
        auto live = std::make_unique<LiveAnimator>(animator, templ, style, options);
        live->useClipStatistics(audio, animator.encodeAudio(audio));
        return live;
    }
    VertexSequence run(LiveAnimator& live, std::size_t chunk, const std::function<void()>& midway = {}) {
        return stream(live, audio.mono16k, chunk, templ.vertexCount(), midway);
    }
};

TEST_F(LiveAnimatorTest, FullLookaheadAndClipStatisticsGiveTheOfflineFrames) {
    const VertexSequence expected = offline();
    LiveOptions options;
    options.exact = true;
    auto live = withClipStatistics(options);
    EXPECT_NEAR(live->lookaheadSeconds(), LiveAnimator::fullLookaheadSeconds(animator), 1e-12);
    EXPECT_GT(live->lookaheadSeconds(), 0.2);  // the default model reads ~0.45 s ahead
    const VertexSequence streamed = run(*live, 320);
    ASSERT_EQ(streamed.frames, expected.frames);
    EXPECT_GT(largestMotion(expected, templ), 1e-3);
    EXPECT_LT(maxDifference(streamed, expected), 2e-6);
}

TEST_F(LiveAnimatorTest, TheFullLookaheadInTimeModeIsExactToo) {
    // The look-ahead fullLookaheadSeconds() reports is enough: frames made that far behind the
    // audio never read the padding that stands in for audio not yet heard.
    const VertexSequence expected = offline();
    LiveOptions options;
    options.lookaheadSeconds = LiveAnimator::fullLookaheadSeconds(animator);
    const VertexSequence streamed = run(*withClipStatistics(options), 160);
    ASSERT_EQ(streamed.frames, expected.frames);
    EXPECT_LT(maxDifference(streamed, expected), 2e-6);
    // A shorter one differs: the test can tell.
    options.lookaheadSeconds = 0.05;
    EXPECT_GT(maxDifference(run(*withClipStatistics(options), 160), expected), 1e-4);
}

TEST_F(LiveAnimatorTest, ChunkSizesFromOneSampleToOneSecondGiveTheSameFrames) {
    LiveAnimator reference(animator, templ, style);
    const VertexSequence frames = run(reference, 320);
    EXPECT_EQ(frames.frames, std::size_t(std::lround(audio.mono16k.size() / 16000.0 * 30)));
    for (std::size_t chunk :
         {std::size_t(1), std::size_t(7), std::size_t(161), std::size_t(4799), std::size_t(16000)}) {
        LiveAnimator live(animator, templ, style);
        const VertexSequence other = run(live, chunk);
        ASSERT_EQ(other.frames, frames.frames) << "chunk " << chunk;
        EXPECT_EQ(maxDifference(other, frames), 0.0) << "chunk " << chunk;
    }
}

TEST_F(LiveAnimatorTest, AStyleChangeAppliesFromTheNextFrameOn) {
    StyleStats wide = style;
    for (float& s : wide.sigma) s *= 2.f;
    LiveAnimator plain(animator, templ, style);
    const VertexSequence before = run(plain, 320);
    LiveAnimator changed(animator, templ, style);
    std::size_t switchedAt = 0;
    const VertexSequence after = run(changed, 320, [&] {
        switchedAt = changed.framesOut();
        changed.setStyle(wide);
    });
    ASSERT_GT(switchedAt, 10u);
    ASSERT_EQ(after.frames, before.frames);
    // Identical up to the switch, different after it.
    VertexSequence head = before, headAfter = after;
    head.data.resize(switchedAt * 3 * templ.vertexCount());
    headAfter.data.resize(head.data.size());
    EXPECT_EQ(maxDifference(head, headAfter), 0.0);
    EXPECT_GT(maxDifference(after, before, switchedAt), 1e-4);
}

TEST_F(LiveAnimatorTest, RunningStatisticsFollowTheOfflineMotion) {
    // Without the clip's own statistics the stream estimates them as it goes: its lip motion
    // must still follow the offline animation's (the same openings at the same times).
    const VertexSequence expected = offline();
    LiveAnimator live(animator, templ, style);
    const VertexSequence streamed = run(live, 320);
    ASSERT_EQ(streamed.frames, expected.frames);
    // Per-frame motion magnitude (distance from the template), correlated over the clip.
    auto magnitude = [&](const VertexSequence& s) {
        std::vector<double> m(s.frames, 0.0);
        for (std::size_t f = 0; f < s.frames; ++f)
            for (std::size_t i = 0; i < templ.positions.size(); ++i)
                m[f] += std::pow(s.frame(f)[i] - templ.positions[i], 2);
        return m;
    };
    const auto a = magnitude(expected), b = magnitude(streamed);
    double ma = 0, mb = 0;
    for (std::size_t f = 0; f < a.size(); ++f) ma += a[f], mb += b[f];
    ma /= double(a.size()), mb /= double(b.size());
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t f = 0; f < a.size(); ++f) {
        sab += (a[f] - ma) * (b[f] - mb);
        saa += (a[f] - ma) * (a[f] - ma);
        sbb += (b[f] - mb) * (b[f] - mb);
    }
    const double r = sab / std::sqrt(saa * sbb);
    RecordProperty("motion_correlation", std::to_string(r));
    EXPECT_GT(r, 0.8);
}

TEST_F(LiveAnimatorTest, RefusesNonFiniteSamplesAndAudioAfterTheEnd) {
    LiveAnimator live(animator, templ, style);
    auto sink = [](const float*, std::size_t, std::size_t) {};
    std::vector<float> chunk(320, 0.f);
    live.push(chunk.data(), chunk.size(), sink);
    chunk[17] = std::nanf("");
    try {
        live.push(chunk.data(), chunk.size(), sink);
        FAIL() << "a NaN sample was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("sample 337"), std::string::npos) << e.what();
    }
    chunk[17] = 0.f;
    live.finish(sink);
    EXPECT_THROW(live.push(chunk.data(), chunk.size(), sink), Error);
}

TEST_F(LiveAnimatorTest, RefusesATemplateOfAnotherTopology) {
    Mesh cube;
    cube.positions.assign(24, 0.f);
    EXPECT_THROW(LiveAnimator(animator, cube, style), Error);
}

}  // namespace
}  // namespace parley::model
