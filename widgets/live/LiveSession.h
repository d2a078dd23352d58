#pragma once
// One live performance: audio chunks in (GUI thread), the streaming animator on its own worker
// thread, frames out through a bounded queue the viewport polls. Nothing in between can grow
// without bound: audio the worker cannot keep up with, and frames nobody painted, are dropped
// (oldest first) and counted. The style and gains can change while it runs; while recording,
// the 16 kHz audio is kept so the performance can become a take.
#include <QObject>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "parley/base/BoundedQueue.h"
#include "parley/base/Mesh.h"
#include "parley/base/VertexSequence.h"
#include "parley/model/Animator.h"
#include "parley/model/LiveAnimator.h"

namespace parley::widgets {

struct LiveStatus {
    double lookaheadMs = 0, chunkMs = 0, computeMs = 0;  // compute: 99th percentile of recent chunks
    double levelDb = -120;                               // of the last chunk
    std::size_t frames = 0, droppedFrames = 0, droppedAudioMs = 0;
    double latencyMs() const { return lookaheadMs + chunkMs + computeMs; }
};

class LiveSession : public QObject {
    Q_OBJECT
public:
    // Throws parley::Error when the model cannot stream (LiveAnimator's reasons).
    LiveSession(std::shared_ptr<const parley::model::Animator> animator, const parley::Mesh& templ,
                const parley::model::StyleStats& style, const parley::model::ElementGains& gains,
                const parley::model::LiveOptions& options = {}, QObject* parent = nullptr);
    ~LiveSession() override;  // stops the worker; frames not yet taken are dropped

    void push(const std::vector<float>& mono16k);  // any one thread (the audio input's)
    void setStyle(const parley::model::StyleStats& style, const parley::model::ElementGains& gains);
    void finish();  // the audio has ended: flush the last frames

    // The newest frame made since the last call (older ones are skipped), or null.
    std::shared_ptr<const parley::VertexSequence> takeLatestFrame();
    LiveStatus status() const;

    void setRecording(bool on);
    bool isRecording() const { return recording_; }
    std::vector<float> recorded() const;  // 16 kHz mono, a copy
    double recordedSeconds() const;

signals:
    void failed(const QString& message);  // from the worker, queued to the GUI thread

private:
    void work();
    std::shared_ptr<const parley::model::Animator> animator_;
    parley::Mesh templ_;
    double fps_ = 30;
    std::unique_ptr<parley::model::LiveAnimator> live_;

    mutable std::mutex mutex_;  // guards everything up to frames_
    std::condition_variable wake_;
    std::deque<std::vector<float>> audio_;
    std::size_t pendingSamples_ = 0, droppedSamples_ = 0;
    bool finishing_ = false, stopping_ = false;
    bool styleChanged_ = false;
    parley::model::StyleStats style_;
    parley::model::ElementGains gains_;
    std::vector<double> compute_;  // recent chunk compute times, seconds
    double chunkSeconds_ = 0, levelDb_ = -120;

    parley::BoundedQueue<std::shared_ptr<const parley::VertexSequence>> frames_{8};
    std::atomic<std::size_t> made_{0};
    std::atomic<bool> recording_{false};
    std::vector<float> recorded_;  // guarded by mutex_
    int blasThreads_ = 0;          // to restore
    std::thread worker_;
};

}  // namespace parley::widgets
