#include "training/TrainingSession.h"

#include <algorithm>

#include <QCoreApplication>
#include <QFileInfo>

#include "common/CliProgram.h"
#include "common/CoreJob.h"
#include "parley/base/Error.h"
#include "parley/hubert/WeightsLocation.h"
#include "training/TrainingProcesses.h"

namespace parley::widgets {

TrainingSession::TrainingSession(QObject* parent) : QObject(parent), job_(std::make_unique<CoreJob>()) {
    connect(job_.get(), &CoreJob::progressChanged, this, &TrainingSession::onProgress);
    connect(job_.get(), &CoreJob::finished, this, [this] { onStopped(false, {}); });
    connect(job_.get(), &CoreJob::cancelled, this, [this] { onStopped(false, {}); });
    connect(job_.get(), &CoreJob::failed, this, [this](const QString& m) { onStopped(true, m); });
}

TrainingSession::~TrainingSession() = default;  // job_ goes first: it cancels and waits

void TrainingSession::setState(State s) {
    if (s == state_) return;
    state_ = s;
    emit stateChanged(s);
}

void TrainingSession::setProcesses(int processes) { processes_ = std::max(1, processes); }

void TrainingSession::start(const parley::model::TrainOptions& options) {
    if (isActive()) return;
    options_ = options;
    lastFraction_ = -1;  // a new run starts at zero, whatever the last one reached
    launch();
}

void TrainingSession::pause() {
    if (state_ != State::Running) return;
    pauseRequested_ = true;
    job_->cancel();
    setState(State::Pausing);
}

void TrainingSession::resume() {
    if (state_ != State::Paused) return;
    // Paused before the first step (while the clips were loading) there is no checkpoint yet:
    // the run starts again rather than failing to resume.
    options_.resume = QFileInfo::exists(QString::fromStdString(parley::model::runCheckpointPath(options_.runDir)));
    launch();
}

void TrainingSession::cancel() {
    if (state_ == State::Paused) {
        setState(State::Idle);
        return;
    }
    if (!isActive()) return;
    pauseRequested_ = false;
    cancelRequested_ = true;
    job_->cancel();
    setState(State::Cancelling);
}

bool TrainingSession::wait(int timeoutMs) {
    // Everything the worker sent is queued on the job, in order: its waiting delivers it all.
    return job_->wait(timeoutMs);
}

void TrainingSession::emitPendingLoss() {
    QVector<parley::model::LossPoint> loss;
    {
        QMutexLocker lock(&mutex_);
        loss.swap(pendingLoss_);
    }
    if (!loss.isEmpty()) emit lossPoints(loss);
}

void TrainingSession::onProgress(double fraction, const QString& message) {
    emitPendingLoss();
    // A resumed run reads its clips again before its first step, and core reports that as the
    // start of the run: the bar stays where the pause left it instead of falling back.
    fraction = std::max(fraction, runStartFraction_);
    lastFraction_ = fraction;
    // ETA from this run's pace (a resumed run starts part-way).
    double eta = -1;
    const double done = fraction - runStartFraction_;
    if (done > 1e-4) eta = runClock_.elapsed() / 1000.0 * (1.0 - fraction) / done;
    emit progressChanged(fraction, message, eta);
}

void TrainingSession::onStopped(bool failedRun, const QString& error) {
    emitPendingLoss();
    if (failedRun) {
        setState(State::Failed);
        emit failed(error);
        if (weightsMissing_) emit hubertWeightsMissing(error);
    } else if (pauseRequested_) {
        setState(State::Paused);
    } else if (cancelRequested_) {
        setState(State::Idle);
    } else {
        setState(State::Finished);
    }
}

void TrainingSession::launch() {
    job_->wait();  // the last run's worker has delivered everything (it ended before this)
    pauseRequested_ = cancelRequested_ = false;
    weightsMissing_ = false;
    {
        QMutexLocker lock(&mutex_);
        pendingLoss_.clear();
    }
    runStartFraction_ = std::max(0.0, lastFraction_);
    runClock_.start();

    TrainingProcesses processes;
    if (processes_ > 1) {
        processes.cli = cli_;
        if (processes.cli.isEmpty()) {
            const CliProgram found = findCliProgram();
            if (found.path.isEmpty()) {
                setState(State::Failed);
                emit failed(found.error);
                return;
            }
            processes.cli = found.path;
        }
        processes.options = options_;
        processes.processes = processes_;
    }
    // The worker's events reach the GUI through the job, in order with its progress and before
    // its outcome (and are dropped with it).
    CoreJob* job = job_.get();
    auto post = [job](CoreJob::Delivery f) { job->deliver(std::move(f)); };
    processes.onRankStarted = [this, post](int rank, qint64 pid) {
        post([this, rank, pid] { emit rankStarted(rank, pid); });
    };
    parley::model::TrainEvents events;
    events.onLoss = [this](const parley::model::LossPoint& p) {
        QMutexLocker lock(&mutex_);
        pendingLoss_.append(p);
    };
    events.onValidation = [this, post](const parley::model::ValidationPoint& p) {
        post([this, p] {
            emitPendingLoss();  // keep the loss curve ahead of the validation marker
            emit validationPoint(p);
        });
    };
    events.onCheckpoint = [this, post](const std::string& path) {
        const QString q = QString::fromStdString(path);
        post([this, q] {
            latestCheckpoint_ = q;
            emit checkpointWritten(q);
        });
    };
    events.onRankThroughput = [this, post](const parley::model::RankThroughput& t) {
        post([this, t] { emit rankThroughput(t); });
    };
    const parley::model::TrainOptions options = options_;
    const bool inProcess = processes_ <= 1;
    const bool started = job_->start([this, options, events, processes, inProcess](const parley::Progress& progress) {
        std::string last;
        try {
            last = inProcess ? parley::model::train(options, events, progress)
                             : trainInProcesses(processes, events, progress);
        } catch (const parley::hubert::WeightsNotFound&) {
            weightsMissing_ = true;
            throw;
        }
        return CoreJob::Delivery([this, last] {
            if (!last.empty()) latestCheckpoint_ = QString::fromStdString(last);
        });
    });
    if (!started) return;
    setState(State::Running);
    if (inProcess) emit rankStarted(0, QCoreApplication::applicationPid());
}

}  // namespace parley::widgets
