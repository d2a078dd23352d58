#pragma once
// A split of a dataset preloaded for training: each clip's prepared audio input (log-mel frames
// for the mel encoder: computed once, not per step) and its normalised vertices, plus the
// normalised template of every subject. Small corpora fit in memory easily.
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "model/AudioEncoder.h"
#include "model/Normalisation.h"
#include "parley/base/Dataset.h"
#include "parley/base/Progress.h"

namespace parley::model {

struct PreparedClip {
    ClipRef ref;
    torch::Tensor input;     // (D, F) encoder input at encoder.inputRate()
    torch::Tensor vertices;  // (T, 3N) normalised
    int64_t frames = 0;
};

class TrainingSet {
public:
    // Reads every clip of `split`; vertices are normalised with `norm`, audio cut or zero-padded
    // to the motion's duration. `limit` > 0 keeps only the first clips (validation).
    TrainingSet(const Dataset& data, Split split, const AudioEncoderImpl& encoder, const Normalisation& norm,
                const Progress& progress, std::size_t limit = 0);

    const std::vector<PreparedClip>& clips() const { return clips_; }
    const torch::Tensor& templateOf(const std::string& subject) const;  // (3N) normalised
    // Indices of the clips of `subject`.
    const std::vector<std::size_t>& clipsOf(const std::string& subject) const;

    // The per-axis mean and global std of a split's vertices (data units).
    static Normalisation statistics(const Dataset& data, Split split, const Progress& progress);

private:
    std::vector<PreparedClip> clips_;
    std::map<std::string, torch::Tensor> templates_;
    std::map<std::string, std::vector<std::size_t>> bySubject_;
};

// Cuts or zero-pads 16 kHz samples to `count` and prepares them for the encoder.
torch::Tensor prepareAudio(const AudioEncoderImpl& encoder, const std::vector<float>& mono16k, std::size_t count);

// Crops prepared input frames to the time span [t0, t0 + seconds), zero-padding past the end.
torch::Tensor cropInput(const AudioEncoderImpl& encoder, const torch::Tensor& input, double t0, double seconds);

}  // namespace parley::model
