#pragma once
// Training, torch-free for its users. The caller owns the thread: train() blocks, reporting each
// step to the events and polling the cancel flag in Progress.
// Cancellation, as everywhere in core, always throws parley::Cancelled, never returns normally:
// while clips load, at once (no checkpoint yet); once steps run, after the step in progress and
// after writing the checkpoint (onCheckpoint reports it; runCheckpointPath() names it). Pause is
// the caller's: a cancel, then train() again with resume = true.
#include <functional>
#include <string>
#include <vector>

#include "parley/base/Progress.h"
#include "parley/hubert/Precision.h"
#include "parley/model/Distributed.h"

namespace parley::model {

struct TrainOptions {
    std::string dataDir;
    std::string runDir;
    std::string config = "default";  // "paper" | "paper-hubert" | "default" | "tiny" | a JSON config
    long epochs = -1;                // -1 = the preset's
    bool resume = false;
    bool noComposite = false;               // ablation: no style modulation
    bool noRegional = false;                // ablation: beta = 0
    std::string styleReference = "target";  // "target" | "same-speaker"
    std::string hubertWeights;              // for the hubert encoder
    unsigned seed = 0;
    int threads = 0;       // 0 = from the hardware
    long maxSteps = -1;    // stop after this many optimizer steps in total (-1 = none)
    std::string shipPath;  // also write an fp16 inference-only copy here when done
    long keepEvery = 0;    // > 0: also keep RUN/checkpoint-step<N>.parleymodel every N steps
    // Training-time augmentation preset ("off", "real-voices"); empty = the config's "augment".
    // Like the ablation switches, only for a new run: a resumed run keeps its checkpoint's.
    std::string augment;
    long batch = -1;              // clips per step and rank (-1 = the config's); also on --resume
    std::string device = "auto";  // auto | cpu | cuda | cuda:N (Device.h)
    // This process's place among data-parallel ranks (distributedFromEnvironment() under
    // torchrun); one process by default. Only rank 0 writes the log and checkpoints.
    DistributedOptions distributed;
    bool syncBatchNorm = true;  // BatchNorm statistics over the global batch (SyncBatchNorm)
    // BFloat16: the audio encoder's and the decoder's convolutions, forward and backward, in bf16
    // under CPU autocast; weights, optimizer state, norms, W and the loss stay fp32. Also on
    // --resume (a run may change precision). Validation runs at the same precision.
    hubert::Precision precision = hubert::Precision::Float32;
    // The loss in its definition form, through the (B, T, 3N) prediction (Loss.h), instead of the
    // equal and faster form on the motion features: for checking one against the other.
    bool vertexSpaceLoss = false;
};

struct LossPoint {
    long step = 0;
    double epoch = 0;
    double total = 0, reconstruction = 0, l1 = 0;
    double contact = 0;  // the lip contact term (0 when it is off)
    double lr = 0;       // the learning rate this step used
};

struct ValidationPoint {
    long step = 0;
    double epoch = 0;
    double lipMax = 0, lipMean = 0, upperMean = 0, faceMean = 0;
    double fdtw = 0, lve = 0, fdd = 0;
    double loss = 0;  // reconstruction loss on the validation clips (normalised units)
};

// Every rank's pace over the steps since the last report, gathered every
// kRankThroughputInterval steps (one small collective, not one per step) and reported by rank 0
// (a single process reports its own). Only the time inside the training steps counts: rank 0's
// validation and checkpoints, which the others wait out, are left out.
struct RankThroughput {
    long step = 0;
    struct Rank {
        double stepsPerSecond = 0;
        double samplesPerSecond = 0;  // the clips of its share of the global batch
        // Of its step time, blocked in the step's blocking collectives (BatchNorm statistics, the
        // losses: mostly waiting for the others); the gradient all-reduce overlaps backward.
        double waitingFraction = 0;
    };
    std::vector<Rank> ranks;  // in rank order
};
constexpr long kRankThroughputInterval = 10;

struct TrainEvents {
    std::function<void(const LossPoint&)> onLoss;
    std::function<void(const ValidationPoint&)> onValidation;
    std::function<void(const std::string& checkpointPath)> onCheckpoint;
    // Each problem the dataset reader found (a clip without audio, skipped; a clip whose vertex
    // count disagrees with its template), once, before training: a skipped clip is never silent.
    std::function<void(const std::string& warning)> onWarning;
    std::function<void(const RankThroughput&)> onRankThroughput;
};

// Blocks until done; returns the path of the checkpoint. Throws parley::Cancelled when cancelled
// (above), parley::Error for bad data or options.
std::string train(const TrainOptions& options, const TrainEvents& events, const Progress& progress);

// The checkpoint a run directory holds (RUN/checkpoint.parleymodel).
std::string runCheckpointPath(const std::string& runDir);

// Writes an inference-only copy of a checkpoint (no optimizer/RNG state), fp16 if asked: the
// form Parley ships its default model in. Atomic. A non-empty `templatePath` replaces the stored
// default template (same vertex count required) and its topology fingerprint.
void exportCheckpoint(const std::string& from, const std::string& to, bool fp16, const std::string& templatePath = {});

// Whether a preset name or config file (with the preset it starts from) trains with the HuBERT
// encoder. Throws parley::Error naming a file that cannot be read or parsed.
bool configUsesHubert(const std::string& nameOrFile);

// Sets libtorch's intra-op thread count (0 = std::thread::hardware_concurrency()); returns it.
int setComputeThreads(int threads);

}  // namespace parley::model
