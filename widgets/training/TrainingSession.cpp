#include "training/TrainingSession.h"

#include <algorithm>

#include <QCoreApplication>
#include <QFileInfo>
#include <QMetaObject>

#include "parley/base/Error.h"
#include "parley/hubert/WeightsLocation.h"

namespace parley::widgets {
namespace {
constexpr qint64 kFlushIntervalMs = 100;
}

TrainingSession::TrainingSession(QObject* parent) : QObject(parent) {}

TrainingSession::~TrainingSession() {
    cancel_ = true;
    if (thread_) thread_->wait();
}

void TrainingSession::setState(State s) {
    if (s == state_) return;
    state_ = s;
    emit stateChanged(s);
}

void TrainingSession::start(const parley::model::TrainOptions& options) {
    if (isActive()) return;
    options_ = options;
    {
        QMutexLocker lock(&mutex_);
        pendingFraction_ = -1;   // a new run starts at zero, whatever the last one reached
    }
    launch();
}

void TrainingSession::pause() {
    if (state_ != State::Running) return;
    pauseRequested_ = true;
    cancel_ = true;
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
    cancel_ = true;
    setState(State::Cancelling);
}

bool TrainingSession::wait(int timeoutMs) {
    if (!thread_) return true;
    const bool done = timeoutMs < 0 ? thread_->wait() : thread_->wait(QDeadlineTimer(timeoutMs));
    QCoreApplication::sendPostedEvents(this);
    return done;
}

void TrainingSession::flush(bool force) {
    QVector<parley::model::LossPoint> loss;
    double fraction;
    QString message;
    {
        QMutexLocker lock(&mutex_);
        if (!force && sinceFlush_.isValid() && sinceFlush_.elapsed() < kFlushIntervalMs) return;
        sinceFlush_.restart();
        loss.swap(pendingLoss_);
        fraction = pendingFraction_;
        message = pendingMessage_;
    }
    // A resumed run reads its clips again before its first step, and core reports that as the
    // start of the run: the bar stays where the pause left it instead of falling back.
    if (fraction >= 0) fraction = std::max(fraction, runStartFraction_);
    // ETA from this run's pace (a resumed run starts part-way).
    double eta = -1;
    const double done = fraction - runStartFraction_;
    if (fraction >= 0 && done > 1e-4) eta = runClock_.elapsed() / 1000.0 * (1.0 - fraction) / done;
    QMetaObject::invokeMethod(this, [this, loss, fraction, message, eta] {
        if (!loss.isEmpty()) emit lossPoints(loss);
        if (fraction >= 0) emit progressChanged(fraction, message, eta);
    }, Qt::QueuedConnection);
}

void TrainingSession::launch() {
    if (thread_) thread_->wait();
    cancel_ = false;
    pauseRequested_ = false;
    {
        QMutexLocker lock(&mutex_);
        pendingLoss_.clear();
        runStartFraction_ = std::max(0.0, pendingFraction_);
        sinceFlush_.invalidate();
    }
    runClock_.start();
    setState(State::Running);
    const parley::model::TrainOptions options = options_;
    thread_.reset(QThread::create([this, options] {
        parley::model::TrainEvents events;
        events.onLoss = [this](const parley::model::LossPoint& p) {
            {
                QMutexLocker lock(&mutex_);
                pendingLoss_.append(p);
            }
            flush(false);
        };
        events.onValidation = [this](const parley::model::ValidationPoint& p) {
            flush(true);   // keep the loss curve ahead of the validation marker
            QMetaObject::invokeMethod(this, [this, p] { emit validationPoint(p); }, Qt::QueuedConnection);
        };
        events.onCheckpoint = [this](const std::string& path) {
            const QString q = QString::fromStdString(path);
            QMetaObject::invokeMethod(this, [this, q] {
                latestCheckpoint_ = q;
                emit checkpointWritten(q);
            }, Qt::QueuedConnection);
        };
        const parley::Progress progress(
            [this](double f, const std::string& m) {
                {
                    QMutexLocker lock(&mutex_);
                    pendingFraction_ = f;
                    pendingMessage_ = QString::fromStdString(m);
                }
                flush(false);
            },
            &cancel_);
        QString error, last;
        bool noWeights = false;
        try {
            last = QString::fromStdString(parley::model::train(options, events, progress));
        } catch (const parley::Cancelled&) {
        } catch (const parley::hubert::WeightsNotFound& e) {
            error = QString::fromUtf8(e.what());
            noWeights = true;
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        flush(true);
        QMetaObject::invokeMethod(this, [this, error, last, noWeights] {
            if (!last.isEmpty()) latestCheckpoint_ = last;
            if (!error.isEmpty()) {
                setState(State::Failed);
                emit failed(error);
                if (noWeights) emit hubertWeightsMissing(error);
            } else if (pauseRequested_) {
                setState(State::Paused);
            } else if (cancel_) {
                setState(State::Idle);
            } else {
                setState(State::Finished);
            }
        }, Qt::QueuedConnection);
    }));
    thread_->start();
}

}  // namespace parley::widgets
