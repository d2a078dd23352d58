#include "common/CoreJob.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QMetaObject>
#include <utility>

#include "parley/base/Error.h"

namespace parley::widgets {
namespace {
constexpr qint64 kReportIntervalMs = 100;
}

CoreJob::CoreJob(QObject* parent) : QObject(parent) {}

CoreJob::~CoreJob() {
    cancel_ = true;
    waiting_ = nullptr;
    if (thread_) thread_->wait();
}

void CoreJob::report(int generation, double fraction, const std::string& message) {
    {
        QMutexLocker lock(&mutex_);
        if (fraction < 1.0 && sinceReport_.isValid() && sinceReport_.elapsed() < kReportIntervalMs) return;
        sinceReport_.restart();
    }
    const QString m = QString::fromStdString(message);
    QMetaObject::invokeMethod(
        this,
        [this, generation, fraction, m] {
            if (generation == generation_) emit progressChanged(fraction, m);
        },
        Qt::QueuedConnection);
}

bool CoreJob::start(Work work) {
    if (running_ || !work) return false;
    running_ = true;
    emit runningChanged(true);
    if (threadActive_) waiting_ = std::move(work);  // an abandoned job is still stopping
    else launch(std::move(work));
    return true;
}

void CoreJob::supersede(Work work) {
    if (!work) return;
    if (!running_) {
        start(std::move(work));
        return;
    }
    ++generation_;  // the running job's reports no longer count
    cancel_ = true;
    cancelWaiting_ = false;
    if (threadActive_) waiting_ = std::move(work);
    else launch(std::move(work));
}

void CoreJob::launch(Work work) {
    if (thread_) thread_->wait();  // it has ended; join it
    cancel_ = cancelWaiting_;
    cancelWaiting_ = false;
    {
        QMutexLocker lock(&mutex_);
        sinceReport_.invalidate();
    }
    const int generation = ++generation_;
    threadActive_ = true;
    thread_.reset(QThread::create([this, generation, work = std::move(work)] {
        const parley::Progress progress(
            [this, generation](double f, const std::string& m) { report(generation, f, m); }, &cancel_);
        Delivery delivery;
        QString error;
        bool wasCancelled = false;
        try {
            delivery = work(progress);
        } catch (const parley::Cancelled&) {
            wasCancelled = true;
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        // Queued on this object: if it is destroyed first, Qt drops the call.
        QMetaObject::invokeMethod(
            this,
            [this, generation, delivery = std::move(delivery), error, wasCancelled] {
                ended(generation, delivery, error, wasCancelled);
            },
            Qt::QueuedConnection);
    }));
    thread_->start();
}

void CoreJob::ended(int generation, const Delivery& delivery, const QString& error, bool wasCancelled) {
    threadActive_ = false;
    if (generation == generation_) {  // neither superseded nor abandoned
        running_ = false;
        if (!error.isEmpty()) {
            emit failed(error);
        } else if (wasCancelled) {
            emit cancelled();
        } else {
            if (delivery) delivery();
            emit finished();
        }
        emit runningChanged(false);
    }
    if (waiting_) launch(std::exchange(waiting_, nullptr));
}

void CoreJob::cancel() {
    if (!running_) return;
    cancel_ = true;
    if (waiting_) cancelWaiting_ = true;  // it starts cancelled, as if cancelled at once
}

void CoreJob::abandon() {
    if (!running_) return;
    ++generation_;
    cancel_ = true;
    waiting_ = nullptr;
    cancelWaiting_ = false;
    running_ = false;
    emit runningChanged(false);
}

void CoreJob::deliver(Delivery delivery) {
    if (delivery) QMetaObject::invokeMethod(this, std::move(delivery), Qt::QueuedConnection);
}

bool CoreJob::wait(int timeoutMs) {
    const QDeadlineTimer deadline = timeoutMs < 0 ? QDeadlineTimer(QDeadlineTimer::Forever) : QDeadlineTimer(timeoutMs);
    while (threadActive_) {
        if (!thread_->wait(deadline)) return false;
        QCoreApplication::sendPostedEvents(this);  // its end, which may launch the waiting work
    }
    QCoreApplication::sendPostedEvents(this);
    return true;
}

}  // namespace parley::widgets
