#include "parley/hubert/Benchmark.h"

#include <ATen/Context.h>

#include <algorithm>
#include <chrono>

#include "hubert/Dense.h"
#include "hubert/HubertModel.h"
#include "parley/base/Error.h"

namespace parley::hubert {
namespace {

double timeRuns(HubertModel& model, const torch::Tensor& wave, const std::vector<int>& layers,
                const WindowOptions& options, int repeats, std::vector<torch::Tensor>& outputs) {
    double best = 1e30;
    for (int r = 0; r < std::max(1, repeats); ++r) {
        const auto start = std::chrono::steady_clock::now();
        outputs = extractLayersWindowed(model, wave, layers, options);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
}

}  // namespace

HubertBenchResult benchmarkHubert(const HubertBenchOptions& options) {
    if (options.seconds < 1.0) throw Error("benchmark clip must be at least 1 second");
    configureTorchThreads();
    HubertModel model{nullptr};
    if (!options.weights.empty()) {
        model = loadHubert(options.weights).module;
    } else {
        torch::manual_seed(0);
        model = HubertModel(options.config);
    }
    model->eval();
    HubertBenchResult result;
    result.threads = torch::get_num_threads();
    for (const auto& p : model->parameters()) result.parameters += p.numel();
    result.seconds = options.seconds;
    result.mkldnnBf16 = at::globalContext().userEnabledMkldnn() && at::hasMKLDNN();

    torch::manual_seed(1);
    const auto wave = normalizeWaveform(torch::randn({int64_t(options.seconds * 16000)}) * 0.1);
    std::vector<int> layers;
    for (int k = 1; k <= model->numLayers(); ++k) layers.push_back(k);
    WindowOptions fp32;
    fp32.windowSeconds = options.windowSeconds;
    fp32.overlapSeconds = options.overlapSeconds;
    std::vector<torch::Tensor> warm, a, b;
    timeRuns(model, wave.narrow(0, 0, 16000), {-1}, fp32, 1, warm);  // first-call allocations
    result.fp32PerSecond = timeRuns(model, wave, layers, fp32, options.repeats, a) / options.seconds;
    result.fp32MaxAbs = a.back().abs().max().item<double>();
    if (options.bf16) {
        WindowOptions bf16 = fp32;
        bf16.precision = Precision::BFloat16;
        timeRuns(model, wave.narrow(0, 0, 16000), {-1}, bf16, 1, warm);
        result.bf16PerSecond = timeRuns(model, wave, layers, bf16, options.repeats, b) / options.seconds;
        for (std::size_t k = 0; k < a.size(); ++k)
            result.bf16LayerMaxAbsError.push_back((a[k] - b[k]).abs().max().item<double>());
        result.bf16MaxAbsError = result.bf16LayerMaxAbsError.back();
        result.bf16MeanAbsError = (a.back() - b.back()).abs().mean().item<double>();
    }
    if (options.int8 && int8Available()) {
        WindowOptions int8 = fp32;
        int8.precision = Precision::Int8;
        timeRuns(model, wave.narrow(0, 0, 16000), {-1}, int8, 1, warm);  // packs the weights
        result.int8PerSecond = timeRuns(model, wave, layers, int8, options.repeats, b) / options.seconds;
        for (std::size_t k = 0; k < a.size(); ++k)
            result.int8LayerMaxAbsError.push_back((a[k] - b[k]).abs().max().item<double>());
        result.int8MaxAbsError = result.int8LayerMaxAbsError.back();
        result.int8MeanAbsError = (a.back() - b.back()).abs().mean().item<double>();
    }
    return result;
}

}  // namespace parley::hubert
