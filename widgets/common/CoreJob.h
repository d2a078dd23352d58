#pragma once
// The one way the GUI runs a long core job (house style: whisper.cpp's progress + abort callbacks,
// wrapped once in Qt). The work gets a parley::Progress and runs on its own QThread; progress comes
// back by queued calls at most ~10 times a second (and always the last one); cancel() sets the
// atomic flag core polls between chunks. The outcome is exactly one of finished(), cancelled()
// (the work threw parley::Cancelled) or failed(message). Results cross threads by value: the work
// returns a Delivery, run on the GUI thread just before finished(), that hands its result over.
// One job at a time.
#include <QElapsedTimer>
#include <QMutex>
#include <QObject>
#include <QThread>
#include <atomic>
#include <functional>
#include <memory>

#include "parley/base/Progress.h"

namespace parley::widgets {

class CoreJob : public QObject {
    Q_OBJECT
public:
    using Delivery = std::function<void()>;
    using Work = std::function<Delivery(const parley::Progress& progress)>;

    explicit CoreJob(QObject* parent = nullptr);
    ~CoreJob() override;   // cancels and waits; nothing is delivered after that

    bool isRunning() const { return running_; }
    // False, and nothing starts, while a job runs.
    bool start(Work work);
    void cancel();
    // Waits for the worker, then delivers its queued results (tests, closing windows).
    bool wait(int timeoutMs = -1);

signals:
    void progressChanged(double fraction, const QString& message);
    void finished();
    void cancelled();
    void failed(const QString& message);
    void runningChanged(bool running);

private:
    void report(double fraction, const std::string& message);   // worker thread

    std::unique_ptr<QThread> thread_;
    std::atomic<bool> cancel_{false};
    bool running_ = false;
    QMutex mutex_;   // guards sinceReport_
    QElapsedTimer sinceReport_;
};

}  // namespace parley::widgets
