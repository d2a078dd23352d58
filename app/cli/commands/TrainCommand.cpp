// parley-cli train: trains the paper's network on a dataset folder (Trainer.h). Ctrl-C stops
// cleanly: the handler only sets the cancel flag; the trainer saves a checkpoint and returns.
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>

#include "CommandRegistry.h"
#include "parley/model/Trainer.h"

namespace {

std::atomic<bool> g_cancel{false};

extern "C" void onInterrupt(int) { g_cancel.store(true); }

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
    parley::model::TrainOptions o;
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
    o.threads = args.threads();
    o.seed = unsigned(args.integer("seed", 0));
    o.shipPath = args.option("ship", "");
    o.keepEvery = args.atLeast("keep-every", 0, 0);
    o.augment = args.option("augment", "");
    const bool quiet = args.flag("quiet");
    args.finish();

    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    // At most a few progress lines a second; the trainer reports every step.
    auto lastPrint = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    parley::Progress progress(
        [quiet, &lastPrint](double, const std::string& message) {
            const auto now = std::chrono::steady_clock::now();
            if (quiet || message.empty() || now - lastPrint < std::chrono::milliseconds(250)) return;
            lastPrint = now;
            std::cerr << "\r" << message << "\033[K" << std::flush;
        },
        &g_cancel);
    parley::model::TrainEvents events;
    events.onValidation = [quiet](const parley::model::ValidationPoint& v) {
        if (quiet) return;
        std::cerr << "\rvalidation at step " << v.step << ": loss " << v.loss << ", lip max " << v.lipMax
                  << ", lip mean " << v.lipMean << ", upper " << v.upperMean << ", face " << v.faceMean
                  << "\033[K\n";
    };
    // Always shown, --quiet or not: a skipped clip changes what the model learns.
    events.onWarning = [](const std::string& w) { std::cerr << "\rwarning: " << w << "\033[K\n"; };
    const std::string checkpoint = parley::model::train(o, events, progress);
    std::cerr << "\n";
    std::signal(SIGINT, SIG_DFL);
    std::cout << (g_cancel.load() ? "stopped; checkpoint saved: " : "done; checkpoint: ") << checkpoint << "\n";
    if (!o.shipPath.empty() && !g_cancel.load()) std::cout << "shipped (fp16, inference only): " << o.shipPath << "\n";
    return g_cancel.load() ? 130 : 0;
}

const parley::cli::RegisterCommand reg{{
    "train",
    "train the face-animation network on a dataset",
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
    "  --threads N          compute threads (default: all cores)\n"
    "  --seed S             random seed (default 0)\n"
    "  --ship FILE          when done, also write an fp16 inference-only copy to FILE\n"
    "  --keep-every N       also keep an inference-only snapshot every N steps\n"
    "                       (RUN/checkpoint-step<N>.parleymodel)\n"
    "  --quiet              no progress line\n",
    runTrain}};

}  // namespace
