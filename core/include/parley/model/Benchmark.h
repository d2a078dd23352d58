#pragma once
// Speed of the network on this machine: compute seconds per second of 30 fps animation for the
// decoder alone (modulation + residual decoder + W^T output, audio features given) and end to
// end (raw 16 kHz audio to vertices), and training steps per second, for a preset.
#include <string>

#include "parley/model/Distributed.h"

namespace parley::model {

struct BenchOptions {
    std::string preset = "default";
    double seconds = 10.0;        // length of the synthetic clip
    std::size_t vertices = 5023;  // FLAME / VOCASET topology size
    int threads = 0;              // 0 = all cores
    int trainSteps = 4;           // timed training steps (after one warm-up)
    std::string device = "auto";  // Device.h
};

struct BenchResult {
    std::string preset;
    std::string device;
    int threads = 1;
    std::size_t vertices = 0;
    double seconds = 0;
    double decoderPerSecond = 0;  // compute s per s of animation
    double endToEndPerSecond = 0;
    // The same decoder pass under bf16 autocast (oneDNN; fp32 weights), and its largest vertex
    // difference from the fp32 pass relative to the largest fp32 motion (W^T z, template removed).
    double decoderBf16PerSecond = 0;
    double endToEndBf16PerSecond = 0;  // encoder and decoder under autocast, as animate --precision bf16
    double bf16RelativeError = 0;
    double trainStepsPerSecond = 0;
    double trainBf16StepsPerSecond = 0;  // the same steps with FaceModel's reduced precision (train --precision bf16)
    double trainVertexLossStepsPerSecond = 0;  // fp32 with the loss through the vertices (train --vertex-loss)
    int batch = 0;
    long cropFrames = 0;
    long parameters = 0;
};

BenchResult benchmark(const BenchOptions& options);

// Data-parallel training speed of one rank (or of a single process, when `distributed` is not
// active): the preset's batch per rank on synthetic clips, gradients through c10d's Reducer and
// BatchNorm synchronised, as the trainer does.
struct DataParallelBenchResult {
    int worldSize = 1, threads = 1, batchPerRank = 0;
    long cropFrames = 0;
    double stepsPerSecond = 0;
    double samplesPerSecond = 0;         // over all ranks
    double stepSeconds = 0;              // mean wall time of a step
    double allReduceBusySeconds = 0;     // per step: gradient buckets, launch to completion (overlaps backward)
    double allReduceExposedSeconds = 0;  // per step: of those, after backward's end
    double stepCollectiveSeconds = 0;    // per step: BatchNorm statistics, loss sum, stop flag (blocking)
    long buckets = 0;                    // gradient buckets per step
    double gradientMegabytes = 0;
};
DataParallelBenchResult benchmarkDataParallel(const BenchOptions& options, const DistributedOptions& distributed);
std::string cpuModel();  // "model name" from /proc/cpuinfo

}  // namespace parley::model
