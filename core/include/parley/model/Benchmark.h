#pragma once
// Speed of the network on this machine: compute seconds per second of 30 fps animation for the
// decoder alone (modulation + residual decoder + W^T output, audio features given) and end to
// end (raw 16 kHz audio to vertices), and training steps per second, for a preset.
#include <string>

namespace parley::model {

struct BenchOptions {
    std::string preset = "default";
    double seconds = 10.0;          // length of the synthetic clip
    std::size_t vertices = 5023;    // FLAME / VOCASET topology size
    int threads = 0;                // 0 = all cores
    int trainSteps = 4;             // timed training steps (after one warm-up)
};

struct BenchResult {
    std::string preset;
    int threads = 1;
    std::size_t vertices = 0;
    double seconds = 0;
    double decoderPerSecond = 0;     // compute s per s of animation
    double endToEndPerSecond = 0;
    double trainStepsPerSecond = 0;
    int batch = 0;
    long cropFrames = 0;
    long parameters = 0;
};

BenchResult benchmark(const BenchOptions& options);
std::string cpuModel();  // "model name" from /proc/cpuinfo

}  // namespace parley::model
