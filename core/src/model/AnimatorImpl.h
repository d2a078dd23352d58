#pragma once
// Animator's and AudioFeatures' insides, shared with the live stream (LiveAnimator), which runs
// the same network piece by piece.
#include <functional>
#include <string>
#include <vector>

#include "model/Checkpoint.h"
#include "model/FaceModel.h"
#include "model/Modulation.h"
#include "parley/hubert/Precision.h"
#include "parley/model/Animator.h"

namespace parley::model {

struct AudioFeatures::Impl {
    torch::Tensor z;  // (1, C, T) projected features at the mesh rate
    double fps = 30.0;
    std::vector<double> levels;  // T loudness levels (dBFS) the silence gate reads (SpeechPresence.h)
};

struct Animator::Impl {
    std::string path;
    CheckpointMeta meta;
    FaceModel model{nullptr};
    CheckpointInfo info;
    torch::Device device{torch::kCPU};  // where the network runs; results come back to the CPU
    int64_t windowFrames = 900;
    bool restInSilence = true;
    hubert::Precision precision = hubert::Precision::Float32;  // of the audio encoder and the decoder

    // What decode() and decodeWeights() share: the inputs checked, the whole clip's time
    // statistics of Z_audio (so every window is modulated alike), the style's sigma and mu, the
    // normalised template, and the gains as a (1, C, 1) tensor (undefined when there are none).
    // Windows are modulated as they are decoded (fused()), so no clip-long copy of Z_audio is made.
    struct Modulated {
        torch::Tensor z, sigma, mu, templ, gain;
        TimeStats stats;
        int64_t frames = 0;
    };
    Modulated modulate(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                       const ElementGains& gains, const char* what);
    // Decodes Z_pred window by window (gains applied) and crossfades the windows, weighted by the
    // window plan and normalised by the summed weights. Frames of Z_pred (C floats each) go to
    // `emit` (frames, first, count) in order as soon as no later window overlaps them. The
    // vertices are affine in Z_pred and the weights sum to one, so crossfading Z_pred is
    // crossfading the vertices; only about one window of C-wide rows is held at a time.
    void crossfade(const Modulated& m, const FrameSink& emit, const Progress& progress);

    // Frames as writable rows, so the silence gate can work in place on a long clip's output.
    using MutableFrameSink = std::function<void(float* rows, std::size_t first, std::size_t count)>;
    // decode(): modulated, crossfaded and turned into vertices (data units), a chunk at a time.
    std::size_t decodeRows(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                           const ElementGains& gains, const MutableFrameSink& sink, const Progress& progress);
};

}  // namespace parley::model
