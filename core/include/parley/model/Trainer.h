#pragma once
// Training, torch-free for its users. The caller owns the thread: run() blocks, reporting each
// step to the sink and polling the cancel flag in Progress; pause is the caller's (it simply
// stops calling run() after a cancel and resumes from the last checkpoint with resume = true).
#include <functional>
#include <string>
#include <vector>

#include "parley/base/Progress.h"
#include "parley/model/Distributed.h"

namespace parley::model {

struct TrainOptions {
    std::string dataDir;
    std::string runDir;
    std::string config = "default";  // "paper" | "default" | "tiny" | path to a JSON config
    long epochs = -1;                // -1 = the preset's
    bool resume = false;
    bool noComposite = false;        // ablation: no style modulation
    bool noRegional = false;         // ablation: beta = 0
    std::string styleReference = "target";  // "target" | "same-speaker"
    std::string hubertWeights;       // for the hubert encoder
    unsigned seed = 0;
    int threads = 0;                 // 0 = from the hardware
    long maxSteps = -1;              // stop after this many optimizer steps in total (-1 = none)
    std::string shipPath;            // also write an fp16 inference-only copy here when done
    long keepEvery = 0;              // > 0: also keep RUN/checkpoint-step<N>.parleymodel every N steps
    // Training-time augmentation preset ("off", "real-voices"); empty = the config's "augment".
    // Like the ablation switches, only for a new run: a resumed run keeps its checkpoint's.
    std::string augment;
    long batch = -1;                 // clips per step and rank (-1 = the config's); also on --resume
    std::string device = "auto";     // auto | cpu | cuda | cuda:N (Device.h)
    // This process's place among data-parallel ranks (distributedFromEnvironment() under
    // torchrun); one process by default. Only rank 0 writes the log and checkpoints.
    DistributedOptions distributed;
    bool syncBatchNorm = true;       // BatchNorm statistics over the global batch (SyncBatchNorm)
};

struct LossPoint {
    long step = 0;
    double epoch = 0;
    double total = 0, reconstruction = 0, l1 = 0;
    double lr = 0;                   // the learning rate this step used
};

struct ValidationPoint {
    long step = 0;
    double epoch = 0;
    double lipMax = 0, lipMean = 0, upperMean = 0, faceMean = 0;
    double loss = 0;                 // reconstruction loss on the validation clips (normalised units)
};

struct TrainEvents {
    std::function<void(const LossPoint&)> onLoss;
    std::function<void(const ValidationPoint&)> onValidation;
    std::function<void(const std::string& checkpointPath)> onCheckpoint;
    // Each problem the dataset reader found (a clip without audio, skipped; a clip whose vertex
    // count disagrees with its template), once, before training: a skipped clip is never silent.
    std::function<void(const std::string& warning)> onWarning;
};

// Blocks until done or cancelled (then saves a checkpoint and returns normally).
// Returns the path of the last checkpoint written.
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
