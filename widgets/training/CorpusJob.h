#pragma once
// Runs parley::synth::generateCorpus on its own QThread, as TrainingSession does for training:
// progress comes back by queued calls at most ~10 times a second, cancel sets the atomic flag
// core polls between clips. One job at a time; start() while running is ignored.
#include <QElapsedTimer>
#include <QMutex>
#include <QObject>
#include <QThread>
#include <atomic>
#include <memory>

#include "parley/synth/CorpusGenerator.h"

namespace parley::widgets {

class CorpusJob : public QObject {
    Q_OBJECT
public:
    explicit CorpusJob(QObject* parent = nullptr);
    ~CorpusJob() override;   // cancels and waits

    bool isRunning() const { return running_; }
    const parley::synth::CorpusOptions& options() const { return options_; }

    void start(const parley::synth::CorpusOptions& options);
    void cancel();
    bool wait(int timeoutMs = -1);   // then delivers the queued results

signals:
    void progressChanged(double fraction, const QString& message);
    void finished(const QString& folder, const QString& summary);
    void cancelled(const QString& folder);
    void failed(const QString& folder, const QString& message);
    void runningChanged(bool running);

private:
    void report(double fraction, const std::string& message);   // worker thread

    parley::synth::CorpusOptions options_;
    std::unique_ptr<QThread> thread_;
    std::atomic<bool> cancel_{false};
    bool running_ = false;
    QMutex mutex_;   // guards sinceReport_
    QElapsedTimer sinceReport_;
};

}  // namespace parley::widgets
