#pragma once
// Torch-free facade over the HuBERT encoder for the CLI and the GUI (pimpl: no torch headers).
//   auto fx = parley::hubert::FeatureExtractor::load(parley::hubert::resolveWeights(userPath));
//   auto f = fx.extract(clip.mono16k, -1, Precision::Float32);   // f.frames x f.channels at 50 Hz
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "parley/base/Progress.h"
#include "parley/hubert/HubertConfig.h"
#include "parley/hubert/Precision.h"

namespace parley::hubert {

struct Features {
    std::size_t frames = 0;    // 50 per second of 16 kHz audio
    std::size_t channels = 0;  // hidden size (1024 for large, 768 for base)
    std::vector<float> data;   // frames x channels, row-major
    double frameRate = 50.0;
};

class FeatureExtractor {
public:
    // `path`: a Hugging Face folder (model.safetensors + config.json [+ preprocessor_config.json]),
    // a .safetensors file with those beside it, or a torchaudio / fairseq state dict saved with
    // torch.save (.pt/.pth/.bin). Throws parley::Error naming the file (and a missing tensor).
    // `device`: "cpu" or "cuda:N" as parley::model::resolveDevice gives it (the caller checks that
    // it exists); the features always come back in host memory.
    static FeatureExtractor load(const std::string& path, const std::string& device = "cpu");
    FeatureExtractor(FeatureExtractor&&) noexcept;
    FeatureExtractor& operator=(FeatureExtractor&&) noexcept;
    ~FeatureExtractor();

    // One layer's output (1-based, -1 = last; pre-norm models without the final layer norm), for
    // mono 16 kHz audio as parley::loadAudio gives it. Normalises the waveform when the
    // checkpoint's preprocessor_config.json says do_normalize. Long audio runs in overlapping
    // windows (windowSeconds/overlapSeconds). Throws parley::Error for audio shorter than one
    // frame (25 ms) or a bad layer.
    Features extract(const std::vector<float>& mono16k, int layer = -1, Precision precision = Precision::Float32,
                     const Progress& progress = {}, double windowSeconds = 20.0, double overlapSeconds = 2.0) const;

    const HubertConfig& config() const;
    bool doNormalize() const;
    const std::string& weightsFile() const;

private:
    struct Impl;
    explicit FeatureExtractor(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace parley::hubert
