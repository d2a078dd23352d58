#pragma once
// parley::synth::generateCorpus on the GUI's job runner (CoreJob): its progress, and outcomes that
// name the corpus folder, with a one-line summary of what was made. Cancel stops after the clip in
// progress. One job at a time; start() while running is ignored.
#include <QObject>

#include "parley/synth/CorpusGenerator.h"

namespace parley::widgets {

class CoreJob;

class CorpusJob : public QObject {
    Q_OBJECT
public:
    explicit CorpusJob(QObject* parent = nullptr);
    ~CorpusJob() override;  // cancels and waits

    bool isRunning() const;
    const parley::synth::CorpusOptions& options() const { return options_; }

    void start(const parley::synth::CorpusOptions& options);
    void cancel();
    bool wait(int timeoutMs = -1);  // then delivers the queued results

signals:
    void progressChanged(double fraction, const QString& message);
    void finished(const QString& folder, const QString& summary);
    void cancelled(const QString& folder);
    void failed(const QString& folder, const QString& message);
    void runningChanged(bool running);

private:
    QString folder() const { return QString::fromStdString(options_.outDir); }

    parley::synth::CorpusOptions options_;
    CoreJob* job_;
    QString summary_;  // of the last corpus made
};

}  // namespace parley::widgets
