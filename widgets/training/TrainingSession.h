#pragma once
// A training run from the GUI, on the one job runner (CoreJob): in-process on its worker thread
// (parley::model::train), or with several processes as a local data-parallel job of the
// parley-cli beside the application (TrainingProcesses). Either way the same events come back:
// loss points batched to the job's progress reports (at most ~10 updates a second however fast
// training steps are), validation points, checkpoints, each rank's throughput. On top sits the
// pause/resume state machine: pause and cancel both stop the run cleanly (core saves a
// checkpoint: in-process at the cancel flag, the ranks after the same step on SIGTERM); resume
// starts it again from that checkpoint.
#include <QElapsedTimer>
#include <QMutex>
#include <QObject>
#include <QVector>
#include <atomic>
#include <memory>

#include "parley/model/Trainer.h"

namespace parley::widgets {

class CoreJob;

class TrainingSession : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Running, Pausing, Paused, Cancelling, Finished, Failed };
    Q_ENUM(State)

    explicit TrainingSession(QObject* parent = nullptr);
    ~TrainingSession() override;  // cancels and waits

    State state() const { return state_; }
    bool isActive() const {
        return state_ == State::Running || state_ == State::Pausing || state_ == State::Cancelling;
    }
    QString latestCheckpoint() const { return latestCheckpoint_; }
    const parley::model::TrainOptions& options() const { return options_; }

    // 1: in this process; more: that many ranks of parley-cli (for the next start()).
    void setProcesses(int processes);
    int processes() const { return processes_; }
    // The parley-cli for several processes; by default the one beside the application.
    void setCliProgram(const QString& path) { cli_ = path; }

    void start(const parley::model::TrainOptions& options);
    void pause();
    void resume();
    void cancel();
    bool wait(int timeoutMs = -1);

signals:
    void lossPoints(const QVector<parley::model::LossPoint>& points);
    void validationPoint(const parley::model::ValidationPoint& point);
    void checkpointWritten(const QString& path);
    void progressChanged(double fraction, const QString& message, double etaSeconds);
    void stateChanged(parley::widgets::TrainingSession::State state);
    void failed(const QString& message);
    // The run needs HuBERT weights and none were found (after failed(), with the same message).
    void hubertWeightsMissing(const QString& message);
    // A rank's process began (a single process: this one); its throughput follows every
    // kRankThroughputInterval steps.
    void rankStarted(int rank, qint64 pid);
    void rankThroughput(const parley::model::RankThroughput& throughput);

private:
    void launch();
    void setState(State s);
    void emitPendingLoss();
    void onProgress(double fraction, const QString& message);
    void onStopped(bool failed, const QString& error);

    parley::model::TrainOptions options_;
    int processes_ = 1;
    QString cli_;
    State state_ = State::Idle;
    bool pauseRequested_ = false, cancelRequested_ = false;
    std::atomic<bool> weightsMissing_{false};
    QString latestCheckpoint_;
    QElapsedTimer runClock_;
    double runStartFraction_ = 0, lastFraction_ = -1;

    QMutex mutex_;  // guards the loss points the worker has reported and the GUI not yet shown
    QVector<parley::model::LossPoint> pendingLoss_;
    // Last: destroyed first, so its worker (cancelled and waited for) never outlives the above.
    std::unique_ptr<CoreJob> job_;
};

}  // namespace parley::widgets
