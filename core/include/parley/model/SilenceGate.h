#pragma once
// Rest in silence: where the audio holds no speech (digital silence, a faint noise floor, the
// pauses between phrases), the mouth and jaw return to the template's rest pose instead of
// hanging open as a model trained on continuous speech leaves them. The upper face keeps moving
// (blinks and brows live in pauses too). Presence is read from the audio's level relative to
// the clip's own speech level, so a quiet recording and a loud one are treated alike; short
// silences inside words (a plosive's closure) are held over so articulation is not cut.
#include <vector>

#include "parley/base/Audio.h"
#include "parley/base/Mesh.h"
#include "parley/base/VertexSequence.h"

namespace parley::model {

struct SilenceGateOptions {
    double relativeDb = 35;     // silence: this far below the clip's speech level (95th percentile)
    double floorDb = -55;       // and anything below this absolute level (dBFS)
    double holdSeconds = 0.12;  // speech presence reaches this far into a silence on either side
    double rampSeconds = 0.08;  // the mouth closes and opens over this long
};

// Per frame at `fps`, 1 where there is speech, 0 in silence, smooth in between.
std::vector<float> speechPresence(const AudioClip& audio, double fps, std::size_t frames,
                                  const SilenceGateOptions& options = {});

// Per vertex, how much of the mouth and jaw a vertex is (1 on the lips and chin, 0 on the upper
// face), for templates in the procedural head's topology; empty for any other topology (the
// gate then leaves the animation as it is).
std::vector<float> mouthRegionWeights(const Mesh& templ);

// Scales each frame's offset from the template by presence, on the mouth region.
void restInSilence(VertexSequence& sequence, const Mesh& templ, const std::vector<float>& presence,
                   const std::vector<float>& mouthWeights);
// The same for `count` consecutive frames starting at frame `first` of the clip (streamed output).
void restInSilence(float* frames, std::size_t first, std::size_t count, const Mesh& templ,
                   const std::vector<float>& presence, const std::vector<float>& mouthWeights);
// All of it for one clip: presence from `audio`, weights from the template's topology.
void restInSilence(VertexSequence& sequence, const Mesh& templ, const AudioClip& audio,
                   const SilenceGateOptions& options = {});

}  // namespace parley::model
