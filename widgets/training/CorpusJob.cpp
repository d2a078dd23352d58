#include "training/CorpusJob.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QMetaObject>

#include "parley/base/Error.h"

namespace parley::widgets {
namespace {
constexpr qint64 kReportIntervalMs = 100;
}

CorpusJob::CorpusJob(QObject* parent) : QObject(parent) {}

CorpusJob::~CorpusJob() {
    cancel_ = true;
    if (thread_) thread_->wait();
}

void CorpusJob::report(double fraction, const std::string& message) {
    {
        QMutexLocker lock(&mutex_);
        if (fraction < 1.0 && sinceReport_.isValid() && sinceReport_.elapsed() < kReportIntervalMs) return;
        sinceReport_.restart();
    }
    const QString m = QString::fromStdString(message);
    QMetaObject::invokeMethod(this, [this, fraction, m] { emit progressChanged(fraction, m); }, Qt::QueuedConnection);
}

void CorpusJob::start(const parley::synth::CorpusOptions& options) {
    if (running_) return;
    if (thread_) thread_->wait();
    options_ = options;
    cancel_ = false;
    {
        QMutexLocker lock(&mutex_);
        sinceReport_.invalidate();
    }
    running_ = true;
    emit runningChanged(true);
    const parley::synth::CorpusOptions o = options_;
    thread_.reset(QThread::create([this, o] {
        const parley::Progress progress([this](double f, const std::string& m) { report(f, m); }, &cancel_);
        QString error, summary;
        bool wasCancelled = false;
        try {
            const parley::synth::CorpusSummary s = parley::synth::generateCorpus(o, progress);
            summary = tr("%1 clips, %2 frames, %3 s of audio, %4 vertices")
                          .arg(s.clips)
                          .arg(s.frames)
                          .arg(s.audioSeconds, 0, 'f', 1)
                          .arg(s.vertexCount);
        } catch (const parley::Cancelled&) {
            wasCancelled = true;
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        const QString folder = QString::fromStdString(o.outDir);
        QMetaObject::invokeMethod(this, [this, folder, error, summary, wasCancelled] {
            running_ = false;
            emit runningChanged(false);
            if (!error.isEmpty()) emit failed(folder, error);
            else if (wasCancelled) emit cancelled(folder);
            else emit finished(folder, summary);
        }, Qt::QueuedConnection);
    }));
    thread_->start();
}

void CorpusJob::cancel() {
    if (running_) cancel_ = true;
}

bool CorpusJob::wait(int timeoutMs) {
    if (!thread_) return true;
    const bool done = timeoutMs < 0 ? thread_->wait() : thread_->wait(QDeadlineTimer(timeoutMs));
    QCoreApplication::sendPostedEvents(this);
    return done;
}

}  // namespace parley::widgets
