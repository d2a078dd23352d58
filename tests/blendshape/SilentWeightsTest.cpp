// Rest in silence for blend-shape weights: a .glb of speech with silence around it rests where
// the vertex export of the same audio does. The gated frames are projected back onto W, so on
// the bundled model the weights' frames must match the gated vertices up to what W cannot
// express, and speech frames must keep their decoded weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "parley/base/Audio.h"
#include "parley/blendshape/ModelBlendShapes.h"
#include "parley/blendshape/SilentWeights.h"
#include "parley/model/Animator.h"
#include "parley/model/SilenceGate.h"

namespace parley {
namespace {

const std::string kModel = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";
const std::string kAudio = std::string(PARLEY_RESOURCE_DIR) + "/samples/hello.wav";

// Lip offset (largest |offset| over the mouth vertices) per frame.
std::vector<double> mouthOffsets(const VertexSequence& s, const Mesh& templ, const std::vector<float>& mouth) {
    std::vector<double> out(s.frames, 0);
    for (std::size_t t = 0; t < s.frames; ++t)
        for (std::size_t v = 0; v < templ.vertexCount(); ++v)
            if (mouth[v] > 0.9f)
                for (int k = 0; k < 3; ++k)
                    out[t] = std::max(out[t], double(std::abs(s.frame(t)[3 * v + k] - templ.positions[3 * v + k])));
    return out;
}

TEST(SilentWeights, GatedWeightsRestWhereTheGatedVerticesDo) {
    model::Animator animator(kModel);
    const Mesh templ = animator.defaultTemplate();
    AudioClip audio = loadAudio(kAudio);
    // A second of digital silence before and after the speech.
    std::vector<float> padded(16000, 0.f);
    padded.insert(padded.end(), audio.mono16k.begin(), audio.mono16k.end());
    padded.resize(padded.size() + 16000, 0.f);
    audio.mono16k = padded;

    const auto features = animator.encodeAudio(audio);
    const auto style = animator.neutralStyle();
    VertexSequence vertices = animator.decode(features, style, templ, {});
    const VertexSequence ungated = vertices;
    model::restInSilence(vertices, templ, audio);

    const auto shapes = blendshape::modelBlendShapes(animator, templ);
    auto weights = blendshape::decodedWeights(animator, features, style, templ, {}, shapes.names);
    const auto report = blendshape::restWeightsInSilence(weights, shapes, templ, audio);
    const VertexSequence fromWeights = evaluateBlendShapes(templ.positions, shapes, weights);

    const auto presence = model::speechPresence(audio, vertices.fps, vertices.frames);
    const auto mouth = model::mouthRegionWeights(templ);
    const auto gated = mouthOffsets(vertices, templ, mouth), viaWeights = mouthOffsets(fromWeights, templ, mouth),
               raw = mouthOffsets(ungated, templ, mouth);
    double speech = 0, silentGated = 0, silentWeights = 0, silentRaw = 0;
    std::size_t silent = 0;
    for (std::size_t t = 0; t < vertices.frames; ++t) {
        if (presence[t] > 0.99f) speech = std::max(speech, gated[t]);
        if (presence[t] > 0.01f) continue;
        ++silent;
        silentGated = std::max(silentGated, gated[t]);
        silentWeights = std::max(silentWeights, viaWeights[t]);
        silentRaw = std::max(silentRaw, raw[t]);
    }
    std::cout << "  " << silent << " silent frames; largest mouth offset there: vertex gate " << silentGated
              << ", weight gate " << silentWeights << ", no gate " << silentRaw << " (speech " << speech << ")\n";
    ASSERT_GT(silent, 40u);
    ASSERT_GT(speech, 0);
    EXPECT_LT(silentWeights, 0.15 * speech);                          // the silence goal, through the weights
    EXPECT_LE(silentWeights, silentRaw + 1e-9);                       // the gate only ever closes
    EXPECT_LT(std::abs(silentWeights - silentGated), 0.05 * speech);  // and agrees with the vertex gate
    double err = 0;
    for (std::size_t i = 0; i < vertices.data.size(); ++i)
        err = std::max(err, double(std::abs(fromWeights.data[i] - vertices.data[i])));
    std::cout << "  " << report.gatedFrames << " gated frames; weights' frames vs gated vertices: max |error| " << err
              << " (projection residual " << report.residualMax << ")\n";
    EXPECT_GT(report.gatedFrames, silent);
    EXPECT_LT(err, 0.02 * speech);
    // Where there is speech the weights are left as decoded.
    for (std::size_t t = 0; t < vertices.frames; ++t) {
        if (presence[t] < 1.f) continue;
        for (std::size_t k = 0; k < vertices.data.size() / vertices.frames; k += 97)
            ASSERT_NEAR(fromWeights.frame(t)[k], ungated.frame(t)[k], 1e-4);
    }
}

}  // namespace
}  // namespace parley
