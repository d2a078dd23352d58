#pragma once
// Inference with a trained checkpoint, torch-free for its users (pimpl): the GUI and the CLI
// include only this. Audio features are computed once per clip and reused while the style mix
// or regional gains change, so re-decoding on every slider move stays cheap.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "parley/base/Audio.h"
#include "parley/base/Mesh.h"
#include "parley/base/Progress.h"
#include "parley/base/VertexSequence.h"
#include "parley/hubert/Precision.h"

namespace parley {
class ModelAudioReader;
}

namespace parley::model {

// Opaque per-clip audio features at the mesh frame rate (the projected encoder output).
class AudioFeatures {
public:
    AudioFeatures();
    ~AudioFeatures();
    AudioFeatures(AudioFeatures&&) noexcept;
    AudioFeatures& operator=(AudioFeatures&&) noexcept;
    std::size_t frames() const;
    double fps() const;
    struct Impl;
    std::unique_ptr<Impl> impl;
};

// Style statistics of one reference clip (the composite nature): the modulation parameters
// (sigma_pred, mu_pred; C channels each) it produces. Mixing is a weighted mean of these.
struct StyleStats {
    std::vector<float> sigma;
    std::vector<float> mu;
};

struct WeightedStyle {
    StyleStats style;
    float weight = 1.f;
};

// Per-element gains on the predicted motion features Z_pred (the regional nature): 1 = as
// predicted; "brows x1.5" becomes gains > 1 on the elements of W that drive the brows.
using ElementGains = std::vector<float>;

struct CheckpointInfo {
    std::string path;
    std::string preset;        // "default", "paper", "paper-hubert", "tiny" or a config file name
    std::string audioEncoder;  // "mel" | "hubert"
    std::size_t vertexCount = 0;
    std::size_t channels = 0;  // C (256 in the paper)
    double fps = 30.0;
    std::string topologyFingerprint;
    bool composite = true;  // false for the "w/o Composite" ablation
    double beta = 1e-4;     // L1 weight; 0 for "w/o Regional"
    long epochs = 0, steps = 0;
    std::string datasetDir;  // absolute path of the dataset it was trained on; may no longer exist
};

class Animator {
public:
    // Loads a checkpoint; throws parley::Error naming the file on any problem. `hubertWeights`:
    // the HuBERT folder or file a hubert-encoder checkpoint builds its encoder from (empty: the
    // default place, see parley/hubert/WeightsLocation.h); mel checkpoints ignore it. `device`:
    // auto | cpu | cuda[:N] (parley/model/Device.h); inputs and results stay on the CPU.
    explicit Animator(const std::string& checkpointPath, const std::string& hubertWeights = {},
                      const std::string& device = "auto");
    ~Animator();
    Animator(const Animator&) = delete;
    Animator& operator=(const Animator&) = delete;

    const CheckpointInfo& info() const;
    const Mesh& defaultTemplate() const;  // the template stored in the checkpoint

    // Throws if the mesh's vertex count differs from the checkpoint's (message names both).
    void checkTopology(const Mesh& mesh) const;

    AudioFeatures encodeAudio(const AudioClip& audio, const Progress& progress = {}) const;
    // The same features from a file read a piece at a time (a 16 kHz sample is read once and
    // dropped once the encoder has passed it), so a long clip is encoded in flat memory. Models
    // whose encoder needs clip-wide statistics (HuBERT, utterance-normalised mel) read it whole.
    AudioFeatures encodeAudio(ModelAudioReader& reader, const Progress& progress = {}) const;
    StyleStats styleOf(const VertexSequence& referenceClip) const;  // throws for clips too short
    // The same, for configs that remove the template instead of the clip mean (style_mean template).
    StyleStats styleOf(const VertexSequence& referenceClip, const Mesh& templ) const;
    StyleStats neutralStyle() const;                                  // stored in the checkpoint
    static StyleStats mix(const std::vector<WeightedStyle>& styles);  // weights normalised to sum 1

    // template + alpha * W^T (gains ⊙ Z_pred) for every frame. Empty gains = all ones.
    VertexSequence decode(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                          const ElementGains& gains = {}, const Progress& progress = {}) const;

    // decode() without holding the clip: `sink` gets consecutive frames (3N floats each) in order
    // as each window is finished, about a window (900 frames) at a time, so a long clip can go
    // straight to a SequenceStream in flat memory. Returns the number of frames (features.frames()).
    using FrameSink = std::function<void(const float* frames, std::size_t first, std::size_t count)>;
    std::size_t decodeStreaming(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                                const ElementGains& gains, const FrameSink& sink, const Progress& progress = {}) const;

    // Convenience: encode + decode, windowed for long audio (overlap + crossfade, flat memory).
    // Where the audio is silent the mouth and jaw return to the template (SilenceGate.h) unless
    // setRestInSilence(false); decode() alone never does this (it has no audio).
    VertexSequence animate(const AudioClip& audio, const StyleStats& style, const Mesh& templ,
                           const ElementGains& gains = {}, const Progress& progress = {}) const;
    // animate() streamed like decodeStreaming, for `features` already encoded (their frame count
    // sizes the output file before the first frame is made). The silence gate reads the loudness
    // the features recorded while their audio was encoded, so the audio need not be kept.
    std::size_t animateStreaming(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                                 const ElementGains& gains, const FrameSink& sink, const Progress& progress = {}) const;

    // The regional inspector: per element c, the per-vertex magnitude sqrt(Wx^2+Wy^2+Wz^2),
    // row-major C x N.
    std::vector<float> elementMagnitudes() const;

    // The same output as a linear blend-shape model (what the glTF export writes): decode() is
    // template + sum_c weights[t][c] * targets[c] to float rounding. Targets are alpha * W row c
    // in the data's units (the normalisation's std folded in), row-major C x 3N; they do not
    // depend on the template, the style or the audio.
    std::vector<float> morphTargets() const;
    // Per-frame element weights gains ⊙ Z_pred (style modulation, regional gains and the window
    // crossfade applied exactly as decode() applies them), row-major T x C.
    std::vector<float> decodeWeights(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                                     const ElementGains& gains = {}, const Progress& progress = {}) const;

    // Window length (mesh frames) for long clips; smaller values only cost speed. Default 900.
    void setWindowFrames(std::size_t frames);
    // Rest in silence in animate() (default on).
    void setRestInSilence(bool enabled);
    bool restsInSilence() const;
    // BFloat16 runs the audio encoder's and the decoder's convolutions in bf16 (CPU autocast,
    // oneDNN; fp32 weights, norms and the vertex map stay fp32): 1.6-1.9x faster decoding on
    // CPUs with AVX-512 BF16, vertices within about 1% of the largest fp32 motion (bench prints
    // both). Default Float32. A HuBERT encoder keeps its own precision (FeatureExtractor).
    void setPrecision(hubert::Precision precision);
    hubert::Precision precision() const;
    std::size_t windowFrames() const;

private:
    friend class LiveAnimator;  // runs the same network piece by piece on a stream
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The bundled default model: the first `<dir>/models/default.parleymodel` among `searchDirs`.
// Throws parley::Error listing the places searched when none exists.
std::string findDefaultModel(const std::vector<std::string>& searchDirs);

}  // namespace parley::model
