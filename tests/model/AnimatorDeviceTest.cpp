// --device for inference (issue 12): "cpu" and "auto" animate as before, a CUDA device this
// build or machine lacks is refused by name, and on a GPU the frames match the CPU's.
#include <gtest/gtest.h>

#include <cmath>

#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/model/Animator.h"
#include "parley/model/Device.h"
#include "parley/model/LiveAnimator.h"

namespace parley::model {
namespace {

const std::string kModel = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";
const std::string kAudio = std::string(PARLEY_RESOURCE_DIR) + "/samples/hello.wav";

double maxDifference(const VertexSequence& a, const VertexSequence& b) {
    double err = 0;
    for (std::size_t i = 0; i < std::min(a.data.size(), b.data.size()); ++i)
        err = std::max(err, double(std::abs(a.data[i] - b.data[i])));
    return err;
}

TEST(AnimatorDevice, CpuAndAutoAnimateAlike) {
    const AudioClip audio = loadAudio(kAudio);
    Animator cpu(kModel, {}, "cpu"), automatic(kModel);
    const auto a = cpu.animate(audio, cpu.neutralStyle(), cpu.defaultTemplate());
    const auto b = automatic.animate(audio, automatic.neutralStyle(), automatic.defaultTemplate());
    ASSERT_EQ(a.frames, b.frames);
    EXPECT_LT(maxDifference(a, b), cudaAvailable() ? 1e-4 : 1e-7);
}

TEST(AnimatorDevice, AMissingGpuIsRefusedByName) {
    if (cudaAvailable()) GTEST_SKIP() << "this machine has CUDA";
    try {
        Animator animator(kModel, {}, "cuda");
        FAIL() << "cuda accepted without CUDA";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("cuda"), std::string::npos) << e.what();
    }
    EXPECT_THROW(Animator(kModel, {}, "tpu"), Error);
}

TEST(AnimatorDevice, OnAGpuTheFramesMatchTheCpu) {
    if (!cudaAvailable()) GTEST_SKIP() << "no CUDA in this libtorch or no GPU visible: the CUDA run is skipped";
    const AudioClip audio = loadAudio(kAudio);
    Animator cpu(kModel, {}, "cpu"), gpu(kModel, {}, "cuda");
    const auto a = cpu.animate(audio, cpu.neutralStyle(), cpu.defaultTemplate());
    const auto b = gpu.animate(audio, gpu.neutralStyle(), gpu.defaultTemplate());
    EXPECT_LT(maxDifference(a, b), 1e-4);
    // The live path on the GPU too.
    LiveOptions options;
    options.exact = true;
    LiveAnimator live(gpu, gpu.defaultTemplate(), gpu.neutralStyle(), options);
    live.useClipStatistics(audio, gpu.encodeAudio(audio));
    VertexSequence streamed(0, a.vertices, a.fps);
    auto sink = [&](const float* rows, std::size_t, std::size_t count) {
        streamed.data.insert(streamed.data.end(), rows, rows + count * 3 * a.vertices);
        streamed.frames += count;
    };
    live.push(audio.mono16k.data(), audio.mono16k.size(), sink);
    live.finish(sink);
    EXPECT_LT(maxDifference(streamed, a), 1e-4);
}

}  // namespace
}  // namespace parley::model
