#pragma once
// The one way the GUI runs a long core job (house style: whisper.cpp's progress + abort callbacks,
// wrapped once in Qt). The work gets a parley::Progress and runs on the job's own QThread; progress
// comes back by queued calls at most ~10 times a second (and always the last one); cancel() sets
// the atomic flag core polls between chunks. The outcome is exactly one of finished(), cancelled()
// (the work threw parley::Cancelled) or failed(message). Results cross threads by value: the work
// returns a Delivery, run on the GUI thread just before finished(), that hands its result over;
// deliver() hands over partial results while it runs. One job at a time: start() refuses while one
// runs, supersede() replaces it (where only the newest request counts), abandon() forgets it.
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
    ~CoreJob() override;  // cancels and waits; nothing is delivered after that

    // True from start() (or supersede()) until the outcome is reported, or abandon().
    bool isRunning() const { return running_; }
    // False, and nothing starts, while a job runs.
    bool start(Work work);
    // Runs `work` in place of the running job: that one is cancelled and reports nothing more (no
    // progress, no outcome, its returned Delivery dropped; what it deliver()ed stays delivered), and
    // `work` starts as soon as its thread has stopped. isRunning() stays true throughout. A work
    // still waiting to start is replaced. Without a running job this is start().
    void supersede(Work work);
    void cancel();
    // Cancels the running job and forgets it: isRunning() turns false at once and nothing more of
    // it is reported. For a result nobody wants any more; a new start() waits for its thread.
    void abandon();
    // From the work, on its thread: runs `delivery` on the GUI thread, in order with progress and
    // before the outcome, even if the job is later cancelled, superseded or abandoned (it hands
    // over a result the work has finished). Dropped only when the job object is destroyed.
    void deliver(Delivery delivery);
    // Waits until no thread runs and no work waits, delivering the queued results on the way
    // (tests, closing windows). False on timeout.
    bool wait(int timeoutMs = -1);

signals:
    void progressChanged(double fraction, const QString& message);
    void finished();
    void cancelled();
    void failed(const QString& message);
    void runningChanged(bool running);

private:
    void launch(Work work);  // no thread active
    void ended(int generation, const Delivery& delivery, const QString& error, bool wasCancelled);
    void report(int generation, double fraction, const std::string& message);  // worker thread

    std::unique_ptr<QThread> thread_;
    bool threadActive_ = false;   // thread_ runs, or its end has not been handled yet
    Work waiting_;                // starts when thread_ has ended
    bool cancelWaiting_ = false;  // cancel() came while waiting_ waited
    int generation_ = 0;          // of the job whose reports count; bumped to forget one
    std::atomic<bool> cancel_{false};
    bool running_ = false;
    QMutex mutex_;  // guards sinceReport_
    QElapsedTimer sinceReport_;
};

}  // namespace parley::widgets
