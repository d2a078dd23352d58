#pragma once
// Evaluation on a dataset split: the paper's Table 1 metrics plus LVE/FDD for each model, and
// two baselines in the same table: the static template, and the first model without audio
// (the features of silence of the same length, with the same style reference).
#include <string>
#include <vector>

#include "parley/base/Dataset.h"
#include "parley/base/Metrics.h"
#include "parley/base/Progress.h"

namespace parley::model {

struct EvalOptions {
    std::string dataDir;
    std::vector<std::string> models;
    Split split = Split::Test;
    // "other": another clip of the same speaker (training split first, then the evaluated split),
    // never the clip itself — the paper's protocol for unseen audio. "target": the clip itself.
    std::string styleReference = "other";
    bool baselines = true;
    int threads = 0;
    std::string hubertWeights;    // for hubert-encoder checkpoints (empty: the default place)
    std::string device = "auto";  // auto | cpu | cuda[:N]
};

struct EvalRow {
    std::string name;  // model file name, or "static template" / "no audio (<model>)"
    MetricRow metrics;
};

struct EvalReport {
    std::vector<EvalRow> rows;
    std::size_t clips = 0;
    std::string splitName;
    std::string notes;  // e.g. masks missing, fallback style references
};

EvalReport evaluate(const EvalOptions& options, const Progress& progress = {});

// The table as aligned text (and as Markdown for docs).
std::string formatEvalTable(const EvalReport& report, bool markdown);

}  // namespace parley::model
