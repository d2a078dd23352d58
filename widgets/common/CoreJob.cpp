#include "common/CoreJob.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QMetaObject>

#include "parley/base/Error.h"

namespace parley::widgets {
namespace {
constexpr qint64 kReportIntervalMs = 100;
}

CoreJob::CoreJob(QObject* parent) : QObject(parent) {}

CoreJob::~CoreJob() {
    cancel_ = true;
    if (thread_) thread_->wait();
}

void CoreJob::report(double fraction, const std::string& message) {
    {
        QMutexLocker lock(&mutex_);
        if (fraction < 1.0 && sinceReport_.isValid() && sinceReport_.elapsed() < kReportIntervalMs) return;
        sinceReport_.restart();
    }
    const QString m = QString::fromStdString(message);
    QMetaObject::invokeMethod(this, [this, fraction, m] { emit progressChanged(fraction, m); }, Qt::QueuedConnection);
}

bool CoreJob::start(Work work) {
    if (running_ || !work) return false;
    if (thread_) thread_->wait();
    cancel_ = false;
    {
        QMutexLocker lock(&mutex_);
        sinceReport_.invalidate();
    }
    running_ = true;
    emit runningChanged(true);
    thread_.reset(QThread::create([this, work = std::move(work)] {
        const parley::Progress progress([this](double f, const std::string& m) { report(f, m); }, &cancel_);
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
        QMetaObject::invokeMethod(this, [this, delivery = std::move(delivery), error, wasCancelled] {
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
        }, Qt::QueuedConnection);
    }));
    thread_->start();
    return true;
}

void CoreJob::cancel() {
    if (running_) cancel_ = true;
}

bool CoreJob::wait(int timeoutMs) {
    if (!thread_) return true;
    const bool done = timeoutMs < 0 ? thread_->wait() : thread_->wait(QDeadlineTimer(timeoutMs));
    QCoreApplication::sendPostedEvents(this);
    return done;
}

}  // namespace parley::widgets
