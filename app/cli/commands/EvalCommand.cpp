// parley-cli eval: the paper's Table 1 (plus LVE/FDD) for one or more checkpoints on a dataset
// split, with the static-template and no-audio baselines in the same table.
#include <iostream>

#include "CommandRegistry.h"
#include "DeviceOption.h"
#include "parley/base/Error.h"
#include "parley/model/Evaluation.h"

namespace {

int runEval(parley::cli::Arguments& args) {
    parley::model::EvalOptions o;
    o.models = args.repeated("model");
    o.dataDir = args.required("data");
    const std::string split = args.option("split", "test");
    o.styleReference = args.option("style-ref", "other");
    o.baselines = !args.flag("no-baselines");
    o.threads = args.threads();
    o.hubertWeights = args.option("hubert", "");
    o.device = parley::cli::deviceOption(args);
    const bool markdown = args.flag("markdown");
    for (const auto& p : args.positionals()) o.models.push_back(p);  // after every option is taken
    args.finish();
    if (split == "test") o.split = parley::Split::Test;
    else if (split == "val") o.split = parley::Split::Val;
    else if (split == "train") o.split = parley::Split::Train;
    else throw parley::Error("--split must be test, val or train, not '" + split + "'");

    parley::Progress progress(
        [](double f, const std::string& m) {
            std::cerr << "\r" << int(f * 100) << "% " << m << "\033[K" << std::flush;
        },
        nullptr);
    const auto report = parley::model::evaluate(o, progress);
    std::cerr << "\r\033[K";
    std::cout << report.splitName << " split: " << report.clips << " clips; style reference: "
              << (o.styleReference == "other" ? "another clip of the same speaker (training split first)"
                                              : "the target clip itself")
              << "\n";
    std::cout << parley::model::formatEvalTable(report, markdown);
    if (!report.notes.empty()) std::cout << "note: " << report.notes << "\n";
    return 0;
}

const parley::cli::RegisterCommand reg{
    {"eval", "evaluate models on a dataset split (paper Table 1 + LVE/FDD)",
     "usage: parley-cli eval --model CKPT [--model CKPT ...] --data DIR [options]\n"
     "       parley-cli eval --data DIR [options] CKPT [CKPT ...]\n"
     "\n"
     "Prints one row per model: L_max^lip, L_mean^lip, L_mean^upper, L_mean^face, F-DTW (correct DTW\n"
     "recursion), and the FaceFormer-convention LVE and FDD, in the data's units (lower is better).\n"
     "Two baselines follow in the same table: the static template (no motion), and the first model fed\n"
     "the features of silence of the same length with the same style reference (the network without\n"
     "audio: whatever it gets from the style alone).\n"
     "\n"
     "options:\n"
     "  --model CKPT         a checkpoint (repeatable; also accepted as positionals)\n"
     "  --data DIR           dataset folder (required)\n"
     "  --split S            test (default) | val | train\n"
     "  --style-ref MODE     other (default): another clip of the same speaker, from the training split\n"
     "                       when the speaker has one there, never the evaluated clip itself (the\n"
     "                       paper's protocol for unseen audio) | target: the evaluated clip itself\n"
     "  --no-baselines       only the models\n"
     "  --markdown           print the table as Markdown\n"
     "  --threads N          compute threads (default: all cores)\n"
     "  --device D           auto | cpu | cuda | cuda:N (default auto: CUDA when libtorch has it)\n"
     "  --hubert DIR|FILE    HuBERT weights, for checkpoints with the hubert audio encoder\n",
     runEval}};

}  // namespace
