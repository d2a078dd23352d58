#pragma once
// Training batches in two halves: plan() draws everything random for a whole batch (which
// augmented copy of each clip, the crop length and starts, the style references) and build()
// makes tensors of any contiguous share of it. A data-parallel rank plans the global batch, as a
// single process would, with the same generator state on every rank, and builds only its share:
// N ranks of batch B see exactly the crops one process of batch N x B sees.
#include <random>
#include <vector>

#include <torch/torch.h>

#include "model/TrainingSet.h"

namespace parley::model {

struct Batch {
    torch::Tensor input, target, style, templ;
    int64_t length = 0;
    torch::Tensor contact;  // (B, T) lip contact frames; undefined when the set has none marked
    Batch to(const torch::Device& device) const {
        return {input.to(device), target.to(device),
                style.to(device), templ.to(device),
                length,           contact.defined() ? contact.to(device) : contact};
    }
};

class BatchMaker {
public:
    // `augment`'s feature-domain effects (colour, mask), when on, are drawn for every sample.
    BatchMaker(const TrainingSet& set, const AudioEncoderImpl& encoder, int maxCropFrames, bool sameSpeakerStyle,
               double fps, const AugmentationSettings& augment = {})
        : set_(set), encoder_(encoder), maxCropFrames_(maxCropFrames), sameSpeakerStyle_(sameSpeakerStyle), fps_(fps),
          augment_(augment) {}

    struct Sample {
        std::size_t clip = 0, styleClip = 0;
        const torch::Tensor* input = nullptr;  // the clean clip's or an augmented copy's
        const ClipVariant* variant = nullptr;  // null for the clean clip
        int64_t frames = 0, start = 0, styleStart = 0;
        std::uint64_t spectralSeed = 0;  // the colour and mask recipe's (when they are on)
    };
    struct Plan {
        std::vector<Sample> samples;
        int64_t length = 0, styleLength = 0;
    };

    // Every sample is cropped to the shortest clip of the batch (random starts from `rng`).
    Plan plan(const std::vector<std::size_t>& clips, std::mt19937_64& rng) const;
    // Samples [begin, end) of a plan.
    Batch build(const Plan& plan, std::size_t begin, std::size_t end) const;

private:
    const TrainingSet& set_;
    const AudioEncoderImpl& encoder_;
    int maxCropFrames_;
    bool sameSpeakerStyle_;
    double fps_;
    AugmentationSettings augment_;
};

}  // namespace parley::model
