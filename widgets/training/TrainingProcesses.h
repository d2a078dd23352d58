#pragma once
// Data-parallel training on this machine, for the training monitor: runs
// `parley-cli train --nproc N --progress-json ...` and turns its JSON lines (rank 0's progress,
// losses, validations, checkpoints and every rank's throughput; each rank's errors) into the same
// events and progress parley::model::train gives in-process. Blocks: run it on a CoreJob. The
// cancel flag of `progress` stops the job cleanly: SIGTERM to the launcher, which passes it on;
// the ranks stop after the same step and rank 0 saves.
#include <QString>
#include <QStringList>
#include <functional>
#include <string>

#include "parley/base/Progress.h"
#include "parley/model/Trainer.h"

namespace parley::widgets {

struct TrainingProcesses {
    QString cli;                          // the parley-cli to run
    parley::model::TrainOptions options;  // the run (distributed is the launcher's business)
    int processes = 2;
    std::function<void(int rank, qint64 pid)> onRankStarted;
};

// parley-cli's arguments for `options` on `processes` ranks.
QStringList trainCommandArguments(const parley::model::TrainOptions& options, int processes);

// Returns the checkpoint of a run that ended; a stopped run throws parley::Cancelled (its
// checkpoint, if any, came through the events first), as core's train() does. Throws parley::Error
// with the job's failure (the launcher's "rank 1 (pid N) was killed by signal 9", and the
// failing rank's own message), parley::hubert::WeightsNotFound when the weights were missing.
std::string trainInProcesses(const TrainingProcesses& run, const parley::model::TrainEvents& events,
                             const parley::Progress& progress);

}  // namespace parley::widgets
