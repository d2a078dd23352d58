// The mouth rests in silence: presence follows the audio's level relative to its own speech, the
// mouth region returns to the template where there is none, and the upper face is left alone.
#include <gtest/gtest.h>

#include <cmath>

#include "parley/model/SilenceGate.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::test {
namespace {

// Silence, a tone burst standing in for speech at `db` dBFS, silence; plus a noise floor.
AudioClip burst(double db, double floorDb) {
    AudioClip clip;
    clip.mono16k.resize(3 * kModelSampleRate);
    unsigned state = 1;
    for (std::size_t i = 0; i < clip.mono16k.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        const double noise = (double(state) / 4294967296.0 - 0.5) * std::sqrt(12.0) * std::pow(10.0, floorDb / 20);
        const bool speech = i >= std::size_t(kModelSampleRate) && i < std::size_t(2 * kModelSampleRate);
        const double tone =
            speech ? std::sqrt(2.0) * std::pow(10.0, db / 20) * std::sin(2 * M_PI * 220 * double(i) / kModelSampleRate)
                   : 0;
        clip.mono16k[i] = float(tone + noise);
    }
    return clip;
}

TEST(SilenceGate, PresenceFollowsSpeechWhateverItsLevel) {
    for (double db : {-12.0, -30.0}) {
        const auto presence = model::speechPresence(burst(db, -70), 30.0, 90);
        ASSERT_EQ(presence.size(), 90u);
        EXPECT_LT(presence[10], 0.01f) << db;  // leading silence
        EXPECT_GT(presence[45], 0.99f) << db;  // speech
        EXPECT_LT(presence[80], 0.01f) << db;  // trailing silence
        EXPECT_GT(presence[28], 0.5f) << db;   // held a little before the onset
    }
}

TEST(SilenceGate, AFaintNoiseFloorIsSilence) {
    const auto presence = model::speechPresence(burst(-15, -60), 30.0, 90);
    EXPECT_LT(presence[10], 0.01f);
    EXPECT_GT(presence[45], 0.99f);
}

TEST(SilenceGate, MouthRestsAndUpperFaceMoves) {
    const synth::HeadModel head = synth::buildHead();
    const auto weights = model::mouthRegionWeights(head.mesh);
    ASSERT_EQ(weights.size(), head.mesh.vertexCount());
    EXPECT_EQ(weights[head.lowerLipMid()], 1.f);
    EXPECT_EQ(weights[head.upperLipMid()], 1.f);
    EXPECT_EQ(weights[head.upperLid[0].front()], 0.f);

    VertexSequence seq(3, head.mesh.vertexCount(), 30.0);
    for (std::size_t f = 0; f < 3; ++f)
        for (std::size_t i = 0; i < 3 * seq.vertices; ++i) seq.frame(f)[i] = head.mesh.positions[i] + 0.01f;
    model::restInSilence(seq, head.mesh, {0.f, 0.5f, 1.f}, weights);
    const std::size_t lip = head.lowerLipMid(), lid = head.upperLid[0].front();
    EXPECT_FLOAT_EQ(seq.frame(0)[3 * lip + 1], head.mesh.positions[3 * lip + 1]);             // at rest
    EXPECT_NEAR(seq.frame(1)[3 * lip + 1], head.mesh.positions[3 * lip + 1] + 0.005f, 1e-6);  // half way
    EXPECT_FLOAT_EQ(seq.frame(2)[3 * lip + 1], head.mesh.positions[3 * lip + 1] + 0.01f);     // speech
    EXPECT_FLOAT_EQ(seq.frame(0)[3 * lid + 1], head.mesh.positions[3 * lid + 1] + 0.01f);     // the lids keep moving
}

TEST(SilenceGate, OtherTopologiesAreLeftAlone) {
    Mesh quad;
    quad.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0};
    quad.addFace({0, 1, 2});
    EXPECT_TRUE(model::mouthRegionWeights(quad).empty());
}

}  // namespace
}  // namespace parley::test
