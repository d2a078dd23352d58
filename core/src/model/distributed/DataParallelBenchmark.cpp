// parley::model::benchmarkDataParallel: the trainer's data-parallel step on synthetic clips, timed.
#include <chrono>
#include <memory>

#include <torch/torch.h>

#include "model/FaceModel.h"
#include "model/Loss.h"
#include "model/distributed/DataParallel.h"
#include "parley/model/Benchmark.h"
#include "parley/model/Device.h"
#include "parley/model/Trainer.h"

namespace parley::model {

DataParallelBenchResult benchmarkDataParallel(const BenchOptions& o, const DistributedOptions& distributed) {
    using Clock = std::chrono::steady_clock;
    DataParallelBenchResult r;
    r.threads = setComputeThreads(o.threads);
    const torch::Device device(resolveDevice(o.device, distributed.localRank));
    std::unique_ptr<DataParallel> dp;
    if (distributed.active()) dp = std::make_unique<DataParallel>(distributed, true, device.is_cuda());
    r.worldSize = dp ? dp->size() : 1;
    const ModelConfig config = ModelConfig::resolve(o.preset);
    torch::manual_seed(0);
    FaceModel model(config, int64_t(o.vertices));
    model->to(device);
    if (dp) dp->broadcast(*model);
    model->train();
    for (const auto& p : model->parameters()) r.gradientMegabytes += double(p.numel()) * 4 / 1e6;

    // Each rank its own clips (as its own share of a global batch would be).
    torch::manual_seed(1 + uint64_t(dp ? dp->rank() : 0));
    r.batchPerRank = config.batch;
    r.cropFrames = config.maxCropFrames > 0 ? config.maxCropFrames : 120;
    const double fps = 30.0;
    auto wave = torch::randn({int64_t(r.cropFrames / fps * 16000)}) * 0.1;
    auto inputs = model->audioEncoder().prepare(wave).unsqueeze(0).repeat({config.batch, 1, 1}).to(device);
    auto target = torch::randn({config.batch, r.cropFrames, int64_t(3 * o.vertices)}).to(device);
    auto templates = torch::randn({1, int64_t(3 * o.vertices)}).repeat({config.batch, 1}).to(device);
    torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(config.lr));
    const double weight = 1.0 / r.worldSize;
    auto step = [&] {
        if (dp) dp->anyStop(false);  // the trainer's per-step flag
        opt.zero_grad();
        const auto scope = dp ? dp->batchNormScope(true) : std::optional<SyncBatchNormScope>();
        GradientReducer* reducer = dp ? &dp->reducer(*model, !config.composite) : nullptr;
        if (reducer) reducer->beforeForward();
        auto motion = model->forwardMotion(inputs, r.cropFrames, target, templates);
        const auto loss = trainingLossOfMotion(*model, motion, templates, target).total * weight;
        if (reducer) reducer->beforeBackward(loss);
        loss.backward();
        if (reducer) reducer->afterBackward();
        opt.step();
        if (dp) dp->sum({loss.item<double>()});
    };
    step();
    step();
    GradientReducer* reducer = dp ? &dp->reducer(*model, !config.composite) : nullptr;
    if (reducer) reducer->resetTimes();
    const double blocking0 = dp ? dp->communicator().blockingSeconds() : 0;
    const auto t0 = Clock::now();
    for (int i = 0; i < o.trainSteps; ++i) step();
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    r.stepSeconds = t / o.trainSteps;
    r.stepsPerSecond = o.trainSteps / t;
    r.samplesPerSecond = r.stepsPerSecond * config.batch * r.worldSize;
    if (dp) {
        const ReductionTimes times = reducer->times();
        r.allReduceBusySeconds = times.busy / std::max(1L, times.steps);
        r.allReduceExposedSeconds = times.exposed / std::max(1L, times.steps);
        r.buckets = times.buckets / std::max(1L, times.steps);
        r.stepCollectiveSeconds = (dp->communicator().blockingSeconds() - blocking0) / o.trainSteps;
    }
    return r;
}

}  // namespace parley::model
