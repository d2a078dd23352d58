// parley-cli bench: seconds of compute per second of 30 fps animation on this CPU, against the
// paper's 0.007 s on an RTX 3090, plus training speed.
#include <cstdio>
#include <iostream>

#include "CommandRegistry.h"
#include "parley/base/Error.h"
#include "parley/model/Benchmark.h"

namespace {

constexpr double kPaperSecondsPerSecond = 0.007;  // RTX 3090, the paper's figure

int runBench(parley::cli::Arguments& args) {
    auto presets = args.repeated("preset");
    parley::model::BenchOptions o;
    o.seconds = args.positive("seconds", 10.0);
    o.vertices = std::size_t(args.atLeast("vertices", 5023, 1));
    o.threads = args.threads();
    o.trainSteps = int(args.atLeast("train-steps", 4, 1));
    args.finish();
    if (presets.empty()) presets = {"default", "paper"};
    if (o.seconds <= 0.5) throw parley::Error("--seconds must be above 0.5");

    std::cout << "CPU: " << parley::model::cpuModel() << "\n";
    for (const auto& preset : presets) {
        o.preset = preset;
        const auto r = parley::model::benchmark(o);
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "preset %s: %d threads, %zu vertices, %ld parameters, %.1f s clip\n"
                      "  decoder alone: %.5f s per second of 30 fps animation (%.2fx the paper's 0.007 s on an RTX 3090: %s)\n"
                      "  end to end:    %.5f s per second (audio encoder + decoder; %.2fx the paper's figure)\n"
                      "  training:      %.2f steps/s (batch %d x %ld frames)\n",
                      preset.c_str(), r.threads, r.vertices, r.parameters, r.seconds, r.decoderPerSecond,
                      r.decoderPerSecond / kPaperSecondsPerSecond,
                      r.decoderPerSecond < kPaperSecondsPerSecond ? "faster" : "slower", r.endToEndPerSecond,
                      r.endToEndPerSecond / kPaperSecondsPerSecond, r.trainStepsPerSecond, r.batch, r.cropFrames);
        std::cout << buf << std::flush;
    }
    return 0;
}

const parley::cli::RegisterCommand reg{{
    "bench",
    "measure inference and training speed of the network on this CPU",
    "usage: parley-cli bench [--preset default|paper ...] [--seconds S] [options]\n"
    "\n"
    "Times a randomly initialised network of each preset (default: both default and paper) on a\n"
    "synthetic clip of S seconds (default 10), best of repeated runs after a warm-up: compute seconds per second of 30 fps animation for the\n"
    "decoder alone (modulation, residual decoder and the W^T output layer, from audio features) and end\n"
    "to end (16 kHz audio to vertices with the mel encoder), and training steps per second at the\n"
    "preset's batch size. Ratios are against the paper's 0.007 s per second on an RTX 3090\n"
    "(below 1 = faster). The thread count and the CPU model are printed.\n"
    "\n"
    "options:\n"
    "  --preset NAME      default | paper | tiny (repeatable)\n"
    "  --seconds S        clip length (default 10)\n"
    "  --vertices N       mesh size (default 5023, FLAME/VOCASET)\n"
    "  --train-steps K    timed training steps (default 4)\n"
    "  --threads N        compute threads (default: all cores)\n",
    runBench}};

}  // namespace
