#pragma once
// Speed of the HuBERT encoder on this machine, torch-free for the CLI's bench-hubert verb.
// Random weights cost exactly what real ones do, so no checkpoint is needed.
#include <string>
#include <vector>

#include "parley/hubert/HubertConfig.h"

namespace parley::hubert {

struct HubertBenchOptions {
    HubertConfig config = HubertConfig::large();
    std::string weights;    // optional: a real checkpoint instead of random weights
    double seconds = 10.0;  // length of the timed clip
    int repeats = 1;        // timed runs per precision (the fastest is reported)
    double windowSeconds = 20.0;
    double overlapSeconds = 2.0;
    bool bf16 = true;  // also time bf16 and measure its error against fp32
    bool int8 = true;  // also time int8 (the linear layers) and measure its error
};

struct HubertBenchResult {
    int threads = 0;
    long long parameters = 0;
    double seconds = 0.0;          // audio length
    double fp32PerSecond = 0.0;    // compute seconds per second of audio
    double bf16PerSecond = 0.0;    // 0 when not run
    double bf16MaxAbsError = 0.0;  // last layer, max |bf16 - fp32|
    double bf16MeanAbsError = 0.0;
    double fp32MaxAbs = 0.0;                   // scale of the last layer's values
    std::vector<double> bf16LayerMaxAbsError;  // per layer
    bool mkldnnBf16 = false;                   // oneDNN bf16 kernels available on this CPU
    double int8PerSecond = 0.0;                // 0 when not run (or libtorch has no oneDNN int8)
    double int8MaxAbsError = 0.0, int8MeanAbsError = 0.0;
    std::vector<double> int8LayerMaxAbsError;
};

HubertBenchResult benchmarkHubert(const HubertBenchOptions& options);

}  // namespace parley::hubert
