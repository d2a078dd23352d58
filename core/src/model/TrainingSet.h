#pragma once
// A split of a dataset preloaded for training: each clip's prepared audio input (log-mel frames
// for the mel encoder: computed once, not per step) and its normalised vertices, plus the
// normalised template of every subject. Small corpora fit in memory easily.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "model/AudioEncoder.h"
#include "model/Normalisation.h"
#include "parley/base/AudioAugmentation.h"
#include "parley/base/Dataset.h"
#include "parley/base/Progress.h"

namespace parley::model {

// An augmented copy. Its motion is the clean clip's, resampled in time by `speed` when the copy
// is sped up; it is made per crop (motion()) rather than stored, since a stored copy of the
// motion costs 64 kB per frame at 5k vertices (10 GB for the default corpus at 4 copies).
struct ClipVariant {
    torch::Tensor input;  // (D, F)
    double speed = 1.0;   // quantised speed factor; frames = round(T / speed)
    int64_t frames = 0;
    std::string recipe;  // AugmentationRecipe::describe(), for logs and tests
    // Frames [start, start + length) of the copy's motion, from the clean clip's (T, 3N) motion:
    // the same linear resampling as speedPerturbMotion.
    torch::Tensor motion(const torch::Tensor& clean, int64_t start, int64_t length) const;
    // The same frames of the clean clip's (T) contact mask: each copy frame takes the clean
    // frame nearest its time, so a sped-up bilabial keeps its frames.
    torch::Tensor contact(const torch::Tensor& clean, int64_t start, int64_t length) const;
};

struct PreparedClip {
    ClipRef ref;
    torch::Tensor input;     // (D, F) encoder input at encoder.inputRate()
    torch::Tensor vertices;  // (T, 3N) normalised
    int64_t frames = 0;
    torch::Tensor contact;              // (T) lip contact frames (LipContact.h); undefined: none marked
    std::vector<ClipVariant> variants;  // augmented copies (training split with "augment" only)
};

class TrainingSet {
public:
    // Reads every clip of `split`; vertices are normalised with `norm`, audio cut or zero-padded
    // to the motion's duration. `limit` > 0 keeps only the first clips (validation).
    // With `augment` enabled every clip also gets augment.copies augmented copies, drawn from
    // augmentationSeed(augment.seed, clip's index in the split, copy): the same for every run
    // with that seed, so a resumed run sees the same copies as the one it continues.
    TrainingSet(const Dataset& data, Split split, const AudioEncoderImpl& encoder, const Normalisation& norm,
                const Progress& progress, std::size_t limit = 0, const AugmentationSettings& augment = {});

    const std::vector<PreparedClip>& clips() const { return clips_; }
    const torch::Tensor& templateOf(const std::string& subject) const;  // (3N) normalised
    torch::Tensor meanTemplate() const;                                 // (3N) over the subjects
    // Indices of the clips of `subject`.
    const std::vector<std::size_t>& clipsOf(const std::string& subject) const;

    // Marks every clip's lip contact frames from `spansOf(clip)` (seconds; contactFrames()).
    void markContactFrames(const std::function<std::vector<std::pair<double, double>>(const ClipRef&)>& spansOf,
                           double fps);
    bool hasContactFrames() const { return !clips_.empty() && clips_.front().contact.defined(); }

    // The per-axis mean and global std of a split's vertices (data units).
    static Normalisation statistics(const Dataset& data, Split split, const Progress& progress);

private:
    void addVariants(const AudioEncoderImpl& encoder, const AugmentationSettings& augment, double fps,
                     const std::vector<std::size_t>& splitIndex, const std::vector<std::vector<float>>& audio,
                     const Progress& progress);

    std::vector<PreparedClip> clips_;
    std::map<std::string, torch::Tensor> templates_;
    std::map<std::string, std::vector<std::size_t>> bySubject_;
};

// Cuts or zero-pads 16 kHz samples to `count` and prepares them for the encoder.
torch::Tensor prepareAudio(const AudioEncoderImpl& encoder, const std::vector<float>& mono16k, std::size_t count);

// Crops prepared input frames to the time span [t0, t0 + seconds), zero-padding past the end.
torch::Tensor cropInput(const AudioEncoderImpl& encoder, const torch::Tensor& input, double t0, double seconds);

}  // namespace parley::model
