// bf16 inference (issue 17): the bundled model animates hello.wav in bf16 within a stated error
// of its fp32 frames — what animate --precision bf16 and the bench's "decoder bf16" line promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/model/Animator.h"

namespace parley::model {
namespace {

const std::string kModel = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";
const std::string kAudio = std::string(PARLEY_RESOURCE_DIR) + "/samples/hello.wav";

TEST(ReducedPrecision, Bf16FramesStayWithinThreePercentOfTheFp32Motion) {
    const AudioClip audio = loadAudio(kAudio);
    Animator animator(kModel, {}, "cpu");
    const Mesh& templ = animator.defaultTemplate();
    const auto reference = animator.animate(audio, animator.neutralStyle(), templ);
    animator.setPrecision(hubert::Precision::BFloat16);
    EXPECT_EQ(animator.precision(), hubert::Precision::BFloat16);
    const auto reduced = animator.animate(audio, animator.neutralStyle(), templ);
    ASSERT_EQ(reduced.frames, reference.frames);

    double motion = 0, largest = 0, sum = 0;
    const std::size_t width = templ.positions.size();
    for (std::size_t i = 0; i < reference.data.size(); ++i) {
        motion = std::max(motion, double(std::abs(reference.data[i] - templ.positions[i % width])));
        const double d = std::abs(double(reduced.data[i]) - reference.data[i]);
        largest = std::max(largest, d);
        sum += d;
    }
    ASSERT_GT(motion, 1e-3);  // the clip moves the face (metres)
    EXPECT_GT(largest, 0.0);  // bf16 really ran: its rounding shows
    // The stated bound: 3% of the largest motion (2.0% measured with the model shipped on
    // 2026-12-17).
    EXPECT_LT(largest, 0.03 * motion);
    EXPECT_LT(sum / double(reference.data.size()), 0.002 * motion);
}

TEST(ReducedPrecision, Int8IsRefusedForAModelWithoutHubert) {
    // int8 quantises HuBERT's linear layers; the mel-encoder model has none, so it would be fp32
    // under another name. The message names the checkpoint and says what to use.
    Animator animator(kModel, {}, "cpu");
    try {
        animator.setPrecision(hubert::Precision::Int8);
        FAIL() << "int8 accepted for a mel-encoder model";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(kModel), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("fp32 or bf16"), std::string::npos) << e.what();
    }
    EXPECT_EQ(animator.precision(), hubert::Precision::Float32);
}

}  // namespace
}  // namespace parley::model
