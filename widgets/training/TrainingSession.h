#pragma once
// Runs parley::model::train on its own QThread. Loss and validation points, progress and
// checkpoints come back by queued calls, batched so the GUI sees at most ~10 updates a second
// however fast training steps are. Cancel and pause set an atomic flag that core polls per
// batch; train() then saves a checkpoint and returns, and resume continues from it.
#include <QElapsedTimer>
#include <QMutex>
#include <QObject>
#include <QThread>
#include <QVector>
#include <atomic>
#include <memory>

#include "parley/model/Trainer.h"

namespace parley::widgets {

class TrainingSession : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Running, Pausing, Paused, Cancelling, Finished, Failed };
    Q_ENUM(State)

    explicit TrainingSession(QObject* parent = nullptr);
    ~TrainingSession() override;   // cancels and waits

    State state() const { return state_; }
    bool isActive() const { return state_ == State::Running || state_ == State::Pausing || state_ == State::Cancelling; }
    QString latestCheckpoint() const { return latestCheckpoint_; }
    const parley::model::TrainOptions& options() const { return options_; }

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

private:
    void launch();
    void setState(State s);
    void flush(bool force);   // worker thread

    parley::model::TrainOptions options_;
    std::unique_ptr<QThread> thread_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> pauseRequested_{false};
    State state_ = State::Idle;
    QString latestCheckpoint_;

    QMutex mutex_;   // guards the batch below
    QVector<parley::model::LossPoint> pendingLoss_;
    double pendingFraction_ = -1;
    QString pendingMessage_;
    QElapsedTimer sinceFlush_, runClock_;
    double runStartFraction_ = 0;
};

}  // namespace parley::widgets
