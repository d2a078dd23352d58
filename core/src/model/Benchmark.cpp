#include "parley/model/Benchmark.h"

#include <chrono>
#include <fstream>
#include <tuple>

#include <torch/torch.h>

#include "hubert/AutocastScope.h"
#include "model/FaceModel.h"
#include "model/Loss.h"
#include "model/Modulation.h"
#include "parley/model/Device.h"
#include "parley/model/Trainer.h"

namespace parley::model {

namespace {

// Best wall time of fn over repetitions filling ~1 s (at least 5), after ~0.5 s of warm-up
// (oneDNN kernel selection and the allocator's first large blocks would otherwise count).
template <typename Fn>
double timeIt(Fn&& fn) {
    using clock = std::chrono::steady_clock;
    auto seconds = [](clock::time_point a, clock::time_point b) {
        return std::chrono::duration<double>(b - a).count();
    };
    const auto w0 = clock::now();
    for (int i = 0; i < 3 || seconds(w0, clock::now()) < 0.5; ++i) fn();
    double best = 1e30;
    const auto t0 = clock::now();
    for (int reps = 0; reps < 5 || seconds(t0, clock::now()) < 1.0; ++reps) {
        const auto a = clock::now();
        fn();
        best = std::min(best, seconds(a, clock::now()));
    }
    return best;
}

}  // namespace

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(line.find_first_not_of(' ', colon + 1));
        }
    return "unknown CPU";
}

BenchResult benchmark(const BenchOptions& o) {
    BenchResult r;
    r.preset = o.preset;
    r.threads = setComputeThreads(o.threads);
    r.vertices = o.vertices;
    r.seconds = o.seconds;
    ModelConfig config = ModelConfig::resolve(o.preset);
    torch::manual_seed(0);
    FaceModel model(config, int64_t(o.vertices));
    for (const auto& p : model->parameters()) r.parameters += long(p.numel());
    r.device = resolveDevice(o.device);
    const torch::Device device(r.device);
    model->to(device);
    const double fps = 30.0;
    const auto frames = int64_t(std::lround(o.seconds * fps));
    auto audio = torch::randn({int64_t(o.seconds * 16000)}) * 0.1;  // prepared on the CPU, as animate does
    auto templ = torch::randn({1, int64_t(3 * o.vertices)}).to(device);
    torch::Tensor sigma, mu;  // not a structured binding: lambdas below capture them (C++17)
    std::tie(sigma, mu) = model->identityStyle(1);

    {
        torch::NoGradGuard guard;
        model->eval();
        auto input = model->audioEncoder().prepare(audio).unsqueeze(0).to(device);
        auto z = model->encodeAudio(input, frames);
        // The decoder alone (from Z_audio) and end to end (from raw audio), each timed in fp32 and
        // under bf16 autocast, as animate --precision bf16 runs them.
        auto decodeFrom = [&](const torch::Tensor& za) {
            auto fused = model->fuse(za, timeStats(za, config.adainEps), sigma, mu, templ);
            return model->toVertices(model->decode(fused), templ).to(torch::kFloat32);
        };
        auto endToEnd = [&] {
            auto in = model->audioEncoder().prepare(audio).unsqueeze(0).to(device);
            return decodeFrom(model->encodeAudio(in, frames).to(torch::kFloat32));
        };
        const double dec = timeIt([&] { (void)decodeFrom(z); });
        const double all = timeIt([&] { (void)endToEnd(); });
        const double dec16 = timeIt([&] {
            hubert::AutocastScope bf16(true);
            (void)decodeFrom(z);
        });
        const double all16 = timeIt([&] {
            hubert::AutocastScope bf16(true);
            (void)endToEnd();
        });
        const auto reference = decodeFrom(z) - templ.unsqueeze(1);
        torch::Tensor reduced;
        {
            hubert::AutocastScope bf16(true);
            reduced = decodeFrom(z) - templ.unsqueeze(1);
        }
        r.endToEndBf16PerSecond = all16 / o.seconds;
        r.decoderBf16PerSecond = dec16 / o.seconds;
        r.bf16RelativeError =
            (reduced - reference).abs().max().item<double>() / std::max(1e-30, reference.abs().max().item<double>());
        r.decoderPerSecond = dec / o.seconds;
        r.endToEndPerSecond = all / o.seconds;
    }

    // Training: the preset's batch, cropped to its crop cap (4 s when the preset has none).
    model->train();
    r.batch = config.batch;
    r.cropFrames = config.maxCropFrames > 0 ? config.maxCropFrames : 120;
    const double cropSeconds = r.cropFrames / fps;
    auto wave = torch::randn({int64_t(cropSeconds * 16000)}) * 0.1;
    auto one = model->audioEncoder().prepare(wave);
    auto inputs = one.unsqueeze(0).repeat({config.batch, 1, 1}).to(device);
    auto target = torch::randn({config.batch, r.cropFrames, int64_t(3 * o.vertices)}).to(device);
    auto templates = templ.repeat({config.batch, 1});
    torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(config.lr));
    auto step = [&](bool vertexLoss) {
        opt.zero_grad();
        auto motion = model->forwardMotion(inputs, r.cropFrames, target, templates);
        const Loss loss = vertexLoss ? trainingLoss(*model, model->toVertices(motion, templates), target)
                                     : trainingLossOfMotion(*model, motion, templates, target);
        loss.total.backward();
        opt.step();
    };
    // Each variant in alternating rounds after its own warm-up step, so a machine that gets
    // busier or quieter during the run favours none of them.
    auto timed = [&](bool reduced, bool vertexLoss) {
        model->setReducedPrecision(reduced);
        step(vertexLoss);
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < o.trainSteps; ++i) step(vertexLoss);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    double fp32 = 1e300, bf16 = 1e300, vertex = 1e300;
    for (int round = 0; round < 2; ++round) {
        fp32 = std::min(fp32, timed(false, false));
        bf16 = std::min(bf16, timed(true, false));
        vertex = std::min(vertex, timed(false, true));
    }
    model->setReducedPrecision(false);
    r.trainStepsPerSecond = o.trainSteps / fp32;
    r.trainBf16StepsPerSecond = o.trainSteps / bf16;
    r.trainVertexLossStepsPerSecond = o.trainSteps / vertex;
    return r;
}

}  // namespace parley::model
