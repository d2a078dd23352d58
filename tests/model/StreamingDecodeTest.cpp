// Streamed output (issue 15, memory flat in the length): decodeStreaming hands every frame on
// once, in order, in bounded chunks, and they are decode()'s frames; animateStreaming is
// animate(), rest in silence included. The blocked log-mel equals the whole-clip computation.
#include <gtest/gtest.h>

#include <cmath>

#include "model/MelSpectrogram.h"
#include "parley/base/Audio.h"
#include "parley/model/Animator.h"
#include "parley/model/SilenceGate.h"

namespace parley::model {
namespace {

const std::string kModel = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";
const std::string kAudio = std::string(PARLEY_RESOURCE_DIR) + "/samples/hello.wav";

TEST(StreamingDecode, FramesArriveOnceInOrderAndEqualDecode) {
    Animator animator(kModel);
    animator.setWindowFrames(40);  // several windows, so the crossfade is streamed too
    const Mesh templ = animator.defaultTemplate();
    AudioClip audio = loadAudio(kAudio);
    audio.mono16k.resize(audio.mono16k.size() + 16000, 0.f);  // a second of silence for the gate
    const auto features = animator.encodeAudio(audio);
    const auto style = animator.neutralStyle();
    const VertexSequence whole = animator.decode(features, style, templ);
    const std::size_t width = templ.positions.size();

    std::size_t next = 0, largest = 0, chunks = 0;
    double err = 0;
    const std::size_t frames = animator.decodeStreaming(
        features, style, templ, {}, [&](const float* rows, std::size_t first, std::size_t count) {
            ASSERT_EQ(first, next);
            next += count;
            largest = std::max(largest, count);
            ++chunks;
            for (std::size_t i = 0; i < count * width; ++i)
                err = std::max(err, double(std::abs(rows[i] - whole.frame(first)[i])));
        });
    EXPECT_EQ(frames, whole.frames);
    EXPECT_EQ(next, whole.frames);
    EXPECT_GT(chunks, 3u);
    EXPECT_LE(largest, 64u);
    EXPECT_LT(err, 1e-6);

    // The gate on the streamed path reads the levels recorded while encoding; the reference gates
    // decode()'s frames from the audio itself.
    VertexSequence animated = whole;
    restInSilence(animated, templ, audio);
    double gatedErr = 0;
    animator.animateStreaming(features, style, templ, {}, [&](const float* rows, std::size_t first, std::size_t count) {
        for (std::size_t i = 0; i < count * width; ++i)
            gatedErr = std::max(gatedErr, double(std::abs(rows[i] - animated.frame(first)[i])));
    });
    EXPECT_LT(gatedErr, 1e-6);
}

// The reference: the whole clip reflect-padded, framed, windowed and transformed at once.
torch::Tensor wholeClipLogMel(const MelSpectrogram& mel, const torch::Tensor& samples) {
    namespace F = torch::nn::functional;
    const int64_t pad = MelSpectrogram::kWindow / 2;
    auto x = F::pad(samples.unsqueeze(0).unsqueeze(1), F::PadFuncOptions({pad, pad}).mode(torch::kReflect)).squeeze(1);
    auto frames = x.unfold(1, MelSpectrogram::kWindow, MelSpectrogram::kHop) *
                  torch::hann_window(MelSpectrogram::kWindow, true, torch::kFloat32);
    const int64_t n = MelSpectrogram::kWindow, bins = n / 2 + 1;
    auto phase = 2.0 * M_PI * torch::arange(n, torch::kFloat64).unsqueeze(1) *
                 torch::arange(bins, torch::kFloat64).unsqueeze(0) / n;
    auto re = torch::matmul(frames, torch::cos(phase).to(torch::kFloat32));
    auto im = torch::matmul(frames, torch::sin(phase).to(torch::kFloat32));
    return torch::log(torch::matmul(re * re + im * im, mel.filterbank()) + 1e-6).transpose(1, 2);
}

TEST(StreamingDecode, BlockedLogMelEqualsTheWholeClip) {
    const MelSpectrogram mel(80);
    // Lengths across the 2048-frame blocks: inside one, exactly at a boundary, a few past it.
    for (int64_t length :
         {int64_t(16000), int64_t(2047 * 320), int64_t(2048 * 320 * 2 + 123), int64_t(2048 * 320 * 3 - 1)}) {
        const auto samples = torch::sin(torch::arange(length, torch::kFloat32) * 0.013) * 0.3 +
                             torch::randn({length}, torch::kFloat32) * 0.01;
        const auto blocked = mel(samples);
        const auto reference = wholeClipLogMel(mel, samples);
        ASSERT_EQ(blocked.sizes(), reference.sizes()) << length;
        // Bins whose sums cancel carry float rounding of ~1e-3 in the log either way; a framing or
        // padding error at a block edge would be of order 1.
        EXPECT_LT((blocked - reference).abs().max().item<float>(), 1e-2f) << length;
        EXPECT_LT((blocked - reference).abs().mean().item<float>(), 1e-5f) << length;
    }
}

}  // namespace
}  // namespace parley::model
