#include "training/CorpusJob.h"

#include "common/CoreJob.h"

namespace parley::widgets {

CorpusJob::CorpusJob(QObject* parent) : QObject(parent), job_(new CoreJob(this)) {
    connect(job_, &CoreJob::progressChanged, this, &CorpusJob::progressChanged);
    connect(job_, &CoreJob::finished, this, [this] { emit finished(folder(), summary_); });
    connect(job_, &CoreJob::cancelled, this, [this] { emit cancelled(folder()); });
    connect(job_, &CoreJob::failed, this, [this](const QString& message) { emit failed(folder(), message); });
    connect(job_, &CoreJob::runningChanged, this, &CorpusJob::runningChanged);
}

CorpusJob::~CorpusJob() {
    delete job_;  // cancels and waits for the worker
}

bool CorpusJob::isRunning() const { return job_->isRunning(); }

void CorpusJob::start(const parley::synth::CorpusOptions& options) {
    if (job_->isRunning()) return;
    options_ = options;
    job_->start([this, o = options](const parley::Progress& progress) -> CoreJob::Delivery {
        const parley::synth::CorpusSummary s = parley::synth::generateCorpus(o, progress);
        const QString summary = tr("%1 clips, %2 frames, %3 s of audio, %4 vertices")
                                    .arg(s.clips)
                                    .arg(s.frames)
                                    .arg(s.audioSeconds, 0, 'f', 1)
                                    .arg(s.vertexCount);
        return [this, summary] { summary_ = summary; };
    });
}

void CorpusJob::cancel() { job_->cancel(); }

bool CorpusJob::wait(int timeoutMs) { return job_->wait(timeoutMs); }

}  // namespace parley::widgets
