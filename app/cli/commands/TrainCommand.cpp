// parley-cli train: trains the paper's network on a dataset folder (Trainer.h). Ctrl-C stops
// cleanly: the handler only sets the cancel flag; the trainer saves a checkpoint and throws
// parley::Cancelled, and the command says where the checkpoint is (exit 130).
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include "CommandRegistry.h"
#include "DeviceOption.h"
#include "LocalRanks.h"
#include "PrecisionOption.h"
#include "ProgressJson.h"
#include "parley/hubert/Precision.h"
#include "parley/hubert/WeightsLocation.h"
#include "parley/model/Distributed.h"
#include "parley/model/Trainer.h"
#include "parley/model/TrainingRecords.h"

namespace {

std::atomic<bool> g_cancel{false};

extern "C" void onInterrupt(int) { g_cancel.store(true); }

// --progress-json: a failure as a record too, then as usual on stderr. `rank` -1: the launcher.
[[noreturn]] void reportFailure(int rank, const std::exception& e) {
    nlohmann::json record{{"type", "error"}, {"message", e.what()}};
    if (rank >= 0) record["rank"] = rank;
    if (dynamic_cast<const parley::hubert::WeightsNotFound*>(&e)) record["kind"] = "hubert-weights-missing";
    parley::cli::writeJsonLine(record);
    throw;
}

// The records of --progress-json for one rank's events (rank 0's; the others report only errors).
parley::model::TrainEvents jsonEvents() {
    parley::model::TrainEvents events;
    events.onLoss = [](const parley::model::LossPoint& p) { parley::cli::writeJsonLine(parley::model::lossRecord(p)); };
    events.onValidation = [](const parley::model::ValidationPoint& v) {
        parley::cli::writeJsonLine(parley::model::validationRecord(v));
    };
    events.onCheckpoint = [](const std::string& path) {
        parley::cli::writeJsonLine({{"type", "checkpoint"}, {"path", path}});
    };
    events.onWarning = [](const std::string& w) { parley::cli::writeJsonLine({{"type", "warning"}, {"message", w}}); };
    // As in the training log (the same serialiser): one array per measure, in rank order.
    events.onRankThroughput = [](const parley::model::RankThroughput& t) {
        parley::cli::writeJsonLine(parley::model::rankThroughputRecord(t));
    };
    return events;
}

// This process's rank; -1 when the environment is malformed (the error names the variable).
int rankOrLauncher() {
    try {
        return parley::model::distributedFromEnvironment().rank;
    } catch (const std::exception&) {
        return -1;
    }
}

int train(parley::cli::Arguments& args, bool json);

int runTrain(parley::cli::Arguments& args) {
    // Shipping an existing checkpoint (e.g. the snapshot with the best validation) needs no data.
    if (const auto from = args.option("from")) {
        const std::string to = args.required("ship");
        const std::string templ = args.option("template", "");
        args.finish();
        parley::model::exportCheckpoint(*from, to, true, templ);
        std::cout << "shipped (fp16, inference only): " << to << "\n";
        return 0;
    }
    const long nproc = args.atLeast("nproc", 1, 1);
    const bool json = args.flag("progress-json");
    if (nproc > 1) {
        // The ranks check every other option themselves; this process only starts and watches them.
        // Rank 0 prints where the checkpoint is.
        if (!json) return parley::cli::runLocalRanks("train", args.without("nproc"), int(nproc)).exitCode;
        try {
            return parley::cli::runLocalRanks(
                       "train", args.without("nproc"), int(nproc),
                       [](int rank, int pid) {
                           parley::cli::writeJsonLine({{"type", "rank_started"}, {"rank", rank}, {"pid", pid}});
                       })
                .exitCode;
        } catch (const std::exception& e) {
            reportFailure(-1, e);
        }
    }
    try {
        return train(args, json);
    } catch (const parley::Cancelled&) {
        throw;
    } catch (const std::exception& e) {
        if (json) reportFailure(rankOrLauncher(), e);
        throw;
    }
}

int train(parley::cli::Arguments& args, bool json) {
    parley::model::TrainOptions o;
    o.distributed = parley::model::distributedFromEnvironment();
    o.distributed.timeoutSeconds = args.positive("timeout", o.distributed.timeoutSeconds);
    o.dataDir = args.required("data");
    o.runDir = args.required("out");
    o.config = args.option("config", "default");
    o.epochs = args.atLeast("epochs", -1, 1);
    o.maxSteps = args.atLeast("steps", -1, 1);
    o.resume = args.flag("resume");
    o.noComposite = args.flag("no-composite");
    o.noRegional = args.flag("no-regional");
    o.styleReference = args.option("style-ref", "target");
    o.hubertWeights = args.option("hubert", "");
    o.threads = parley::cli::threadsForRank(args.threads());
    o.batch = args.atLeast("batch", -1, 1);
    o.device = parley::cli::deviceOption(args);
    const std::string norm = args.option("batchnorm", "sync");
    if (norm != "sync" && norm != "local") throw parley::Error("--batchnorm must be sync or local, not '" + norm + "'");
    o.syncBatchNorm = norm == "sync";
    o.seed = unsigned(args.integer("seed", 0));
    o.shipPath = args.option("ship", "");
    o.keepEvery = args.atLeast("keep-every", 0, 0);
    o.augment = args.option("augment", "");
    o.precision = parley::cli::precisionFor(parley::hubert::parsePrecision(args.option("precision", "fp32")), o.device);
    if (o.precision == parley::hubert::Precision::Int8)
        throw parley::Error("--precision int8 is for inference (HuBERT's linear layers); train in fp32 or bf16");
    o.vertexSpaceLoss = args.flag("vertex-loss");
    const bool root = o.distributed.rank == 0;
    // One progress line on the terminal: rank 0's; none with --progress-json.
    const bool quiet = args.flag("quiet") || !root || json;
    args.finish();

    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    // A single process is its own rank 0 (the launcher of --nproc reports its ranks).
    if (json && !o.distributed.active())
        parley::cli::writeJsonLine({{"type", "rank_started"}, {"rank", 0}, {"pid", int(getpid())}});
    // At most a few progress lines a second; the trainer reports every step.
    auto lastPrint = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    const bool jsonProgress = json && root;
    parley::Progress progress(
        [quiet, jsonProgress, &lastPrint](double fraction, const std::string& message) {
            const auto now = std::chrono::steady_clock::now();
            // Up to ten records a second, and always the last.
            if (jsonProgress && (fraction >= 1.0 || now - lastPrint >= std::chrono::milliseconds(100))) {
                lastPrint = now;
                parley::cli::writeJsonLine({{"type", "progress"}, {"fraction", fraction}, {"message", message}});
            }
            if (quiet || message.empty() || now - lastPrint < std::chrono::milliseconds(250)) return;
            lastPrint = now;
            std::cerr << "\r" << message << "\033[K" << std::flush;
        },
        &g_cancel);
    parley::model::TrainEvents events = jsonProgress ? jsonEvents() : parley::model::TrainEvents{};
    if (!jsonProgress)
        events.onValidation = [quiet](const parley::model::ValidationPoint& v) {
            if (quiet) return;
            std::cerr << "\rvalidation at step " << v.step << ": loss " << v.loss << ", lip max " << v.lipMax
                      << ", lip mean " << v.lipMean << ", upper " << v.upperMean << ", face " << v.faceMean
                      << "\033[K\n";
        };
    // Always shown, --quiet or not: a skipped clip changes what the model learns.
    if (!jsonProgress) events.onWarning = [](const std::string& w) { std::cerr << "\rwarning: " << w << "\033[K\n"; };
    std::string checkpoint;
    try {
        checkpoint = parley::model::train(o, events, progress);
    } catch (const parley::Cancelled&) {
        // Stopped by SIGINT/SIGTERM: once steps ran, the checkpoint is written and resumable.
        const std::string written = parley::model::runCheckpointPath(o.runDir);
        if (!std::filesystem::exists(written)) throw;
        checkpoint = written;
    }
    if (!quiet) std::cerr << "\n";
    std::signal(SIGINT, SIG_DFL);
    if (!root) return g_cancel.load() ? 130 : 0;
    if (json) {
        parley::cli::writeJsonLine({{"type", "done"}, {"checkpoint", checkpoint}, {"stopped", g_cancel.load()}});
        return g_cancel.load() ? 130 : 0;
    }
    std::cout << (g_cancel.load() ? "stopped; checkpoint saved: " : "done; checkpoint: ") << checkpoint << "\n";
    if (!o.shipPath.empty() && !g_cancel.load()) std::cout << "shipped (fp16, inference only): " << o.shipPath << "\n";
    return g_cancel.load() ? 130 : 0;
}

const parley::cli::RegisterCommand reg{
    {"train", "train the face-animation network on a dataset",
     "usage: parley-cli train --data DIR --out RUN [options]\n"
     "       parley-cli train --from CKPT --ship FILE [--template MESH]\n"
     "                 (only write CKPT's fp16 shipping copy; --template replaces its default face)\n"
     "\n"
     "Trains the network of Wu et al. (2023) on a dataset folder in the FaceFormer layout (VOCASET,\n"
     "BIWI, Parley's synthetic corpus) or Parley's own layout. RUN receives checkpoint.parleymodel\n"
     "(written atomically at every validation and when stopping), config.json and log.jsonl (one JSON\n"
     "object per line: losses of every step, validation metrics). Ctrl-C saves and stops; --resume\n"
     "continues exactly where the checkpoint left off (optimizer, RNG, epoch and step).\n"
     "\n"
     "options:\n"
     "  --data DIR           dataset folder (required)\n"
     "  --out RUN            run folder (required; created)\n"
     "  --config NAME|FILE   paper | paper-hubert | default | tiny | a JSON config file (default: default);\n"
     "                       paper-hubert = the paper's sizes with HuBERT (needs weights, see --hubert)\n"
     "  --epochs E           number of epochs (default: the config's)\n"
     "  --steps N            stop after N optimizer steps in total\n"
     "  --resume             continue the run in RUN from its checkpoint\n"
     "  --no-composite       ablation: no style modulation (sigma 1, mu 0)\n"
     "  --no-regional        ablation: no L1 on the embedding (beta 0)\n"
     "  --style-ref MODE     target (the clip itself, default) | same-speaker (another clip of the speaker)\n"
     "  --augment PRESET     training-time audio augmentation: off | real-voices (4 seeded copies of\n"
     "                       every training clip: level, noise, room, telephone line, speed, VTLP);\n"
     "                       default: the config's \"augment\" key (off in every preset)\n"
     "  --hubert FILE        HuBERT weights, for configs with \"encoder\": \"hubert\"\n"
     "  --threads N          compute threads (default: all cores; with several ranks on this machine,\n"
     "                       their share)\n"
     "  --batch B            clips per step and rank (default: the config's; also with --resume)\n"
     "  --device D           auto | cpu | cuda | cuda:N (default auto: CUDA when available)\n"
     "  --precision P        fp32 (default) | bf16: the audio encoder's and decoder's convolutions,\n"
     "                       forward and backward, in bf16 (CPU autocast; fp32 master weights, norms,\n"
     "                       W and loss; faster on CPUs with AVX-512 BF16, see parley-cli bench; a CPU\n"
     "                       without bf16 instructions trains in fp32 instead)\n"
     "  --vertex-loss        compute the loss through the predicted vertices, its definition, instead\n"
     "                       of the equal and faster form on the motion features (for comparison)\n"
     "\n"
     "data-parallel training (PyTorch's c10d: TCPStore + Gloo; see README \"Training on several\n"
     "processes or machines\"):\n"
     "  --nproc N            start N ranks on this machine (each with its share of the cores)\n"
     "                       and watch them; or start this command under torchrun, which sets\n"
     "                       RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR, MASTER_PORT\n"
     "  --timeout S          a rank that stops answering for S seconds ends the run (default 300)\n"
     "  --batchnorm MODE     sync (statistics over the global batch, default) | local (per rank)\n"
     "  --seed S             random seed (default 0)\n"
     "  --ship FILE          when done, also write an fp16 inference-only copy to FILE\n"
     "  --keep-every N       also keep an inference-only snapshot every N steps\n"
     "                       (RUN/checkpoint-step<N>.parleymodel)\n"
     "  --quiet              no progress line\n"
     "  --progress-json      progress as JSON lines on stdout instead (rank 0's; every rank's errors):\n"
     "                       rank_started, progress, loss, val, checkpoint, ranks (every rank's\n"
     "                       steps/s, samples/s and time waiting, every 10 steps), warning, error, done\n",
     runTrain}};

}  // namespace
