// Long audio in overlapping windows. Each window covers whole output frames of the full clip
// (it starts on a frame's first sample), so window frame i is clip frame start + i. Overlaps are
// cross-faded with linear ramps, which also gives the context-starved window edges little weight.
#include <algorithm>
#include <cmath>

#include "AutocastScope.h"
#include "Int8Scope.h"
#include "hubert/HubertModel.h"
#include "parley/base/Error.h"

namespace parley::hubert {
namespace {

// Window start frames covering [0, total): every `window - overlap` frames, the last one
// aligned to the end of the clip.
std::vector<int64_t> windowStarts(int64_t total, int64_t window, int64_t overlap) {
    std::vector<int64_t> starts;
    for (int64_t s = 0;; s += window - overlap) {
        if (s + window >= total) {
            starts.push_back(std::max<int64_t>(0, total - window));
            break;
        }
        starts.push_back(s);
    }
    return starts;
}

torch::Tensor rampWeights(int64_t frames, int64_t ramp, bool rampIn, bool rampOut) {
    auto w = torch::ones({frames}, torch::kFloat32);
    auto acc = w.accessor<float, 1>();
    for (int64_t i = 0; i < std::min(ramp, frames); ++i) {
        const float up = (float(i) + 0.5f) / float(ramp);
        if (rampIn) acc[i] = std::min(acc[i], up);
        if (rampOut) acc[frames - 1 - i] = std::min(acc[frames - 1 - i], up);
    }
    return w;
}

}  // namespace

std::vector<torch::Tensor> extractLayersWindowed(HubertModel& model, const torch::Tensor& wave,
                                                 const std::vector<int>& layers, const WindowOptions& options,
                                                 const Progress& progress) {
    const auto& config = model->config();
    TORCH_CHECK(wave.dim() == 1, "extractLayersWindowed expects a [samples] waveform, got ", wave.sizes());
    if (layers.empty()) return {};
    std::vector<int> resolved;
    for (int layer : layers) resolved.push_back(resolveLayer(layer, config.numHiddenLayers));
    const int deepest = *std::max_element(resolved.begin(), resolved.end());

    const int64_t samples = wave.size(0);
    const int64_t total = config.framesFor(samples);
    if (total <= 0)
        throw Error("audio too short for HuBERT: " + std::to_string(samples) + " samples, one frame needs " +
                    std::to_string(config.receptiveField()));
    const int64_t hop = config.hopSamples(), field = config.receptiveField();
    const double frameRate = 16000.0 / double(hop);
    const int64_t window = std::max<int64_t>(8, std::llround(options.windowSeconds * frameRate));
    const int64_t overlap = std::clamp<int64_t>(std::llround(options.overlapSeconds * frameRate), 0, window / 2);

    torch::NoGradGuard noGrad;
    AutocastScope autocast(options.precision == Precision::BFloat16);
    Int8Scope int8(options.precision == Precision::Int8);
    auto input = wave.to(torch::kFloat32).contiguous();

    if (total <= window) {
        progress.checkCancelled();
        auto outputs = model->forward(input.unsqueeze(0), deepest);
        std::vector<torch::Tensor> picked;
        for (int k : resolved) picked.push_back(outputs[k - 1][0].to(torch::kCPU, torch::kFloat32).contiguous());
        progress.report(1.0);
        return picked;
    }

    const auto starts = windowStarts(total, window, overlap);
    std::vector<torch::Tensor> sums(resolved.size());
    auto weightSum = torch::zeros({total, 1}, torch::kFloat32);
    for (std::size_t w = 0; w < starts.size(); ++w) {
        progress.checkCancelled();
        const int64_t f0 = starts[w];
        const int64_t frames = std::min(window, total - f0);
        const int64_t first = f0 * hop;
        const int64_t length = std::min(samples - first, (frames - 1) * hop + field);
        auto outputs = model->forward(input.narrow(0, first, length).unsqueeze(0), deepest);
        auto weights = rampWeights(frames, overlap, f0 > 0, f0 + frames < total).unsqueeze(1);
        for (std::size_t i = 0; i < resolved.size(); ++i) {
            // Summed in host memory whichever device ran the window.
            auto y = outputs[resolved[i] - 1][0].narrow(0, 0, frames).to(torch::kCPU, torch::kFloat32);
            if (!sums[i].defined()) sums[i] = torch::zeros({total, y.size(1)}, torch::kFloat32);
            sums[i].narrow(0, f0, frames).add_(y * weights);
        }
        weightSum.narrow(0, f0, frames).add_(weights);
        progress.report(double(w + 1) / double(starts.size()));
    }
    for (auto& s : sums) s = (s / weightSum).contiguous();
    return sums;
}

}  // namespace parley::hubert
