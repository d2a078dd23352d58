#include "parley/hubert/FeatureExtractor.h"

#include "hubert/HubertModel.h"
#include "parley/base/Error.h"

namespace parley::hubert {

struct FeatureExtractor::Impl {
    LoadedHubert loaded;
    torch::Device device{torch::kCPU};
};

FeatureExtractor::FeatureExtractor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FeatureExtractor::FeatureExtractor(FeatureExtractor&&) noexcept = default;
FeatureExtractor& FeatureExtractor::operator=(FeatureExtractor&&) noexcept = default;
FeatureExtractor::~FeatureExtractor() = default;

FeatureExtractor FeatureExtractor::load(const std::string& path, const std::string& device) {
    configureTorchThreads();
    auto impl = std::make_unique<Impl>();
    impl->loaded = loadHubert(path);
    impl->device = torch::Device(device);
    impl->loaded.module->to(impl->device);
    return FeatureExtractor(std::move(impl));
}

Features FeatureExtractor::extract(const std::vector<float>& mono16k, int layer, Precision precision,
                                   const Progress& progress, double windowSeconds, double overlapSeconds) const {
    const auto& config = impl_->loaded.config;
    if (config.framesFor(std::int64_t(mono16k.size())) <= 0)
        throw Error("audio too short for HuBERT: " + std::to_string(mono16k.size()) + " samples (at least " +
                    std::to_string(config.receptiveField()) + " at 16 kHz are needed for one frame)");
    resolveLayer(layer, config.numHiddenLayers);  // a bad layer fails before any work
    auto wave = torch::from_blob(const_cast<float*>(mono16k.data()), {std::int64_t(mono16k.size())}, torch::kFloat32);
    if (impl_->loaded.doNormalize) wave = normalizeWaveform(wave);
    wave = wave.to(impl_->device);
    WindowOptions options;
    options.windowSeconds = windowSeconds;
    options.overlapSeconds = overlapSeconds;
    options.precision = precision;
    auto model = impl_->loaded.module;
    auto out = extractLayersWindowed(model, wave, {layer}, options, progress).front();
    Features f;
    f.frames = std::size_t(out.size(0));
    f.channels = std::size_t(out.size(1));
    f.frameRate = 16000.0 / double(config.hopSamples());
    f.data.assign(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
    return f;
}

const HubertConfig& FeatureExtractor::config() const { return impl_->loaded.config; }
bool FeatureExtractor::doNormalize() const { return impl_->loaded.doNormalize; }
const std::string& FeatureExtractor::weightsFile() const { return impl_->loaded.weightsFile; }

}  // namespace parley::hubert
