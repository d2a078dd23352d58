#include "live/LiveSession.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/RankPercentile.h"
#include "parley/model/BlasThreads.h"

namespace parley::widgets {

namespace {
// More audio than this waiting for the worker means it cannot keep up: the oldest goes.
constexpr std::size_t kMaxPendingSamples = 2 * parley::kModelSampleRate;
constexpr std::size_t kComputeWindow = 200;
}  // namespace

LiveSession::LiveSession(std::shared_ptr<const parley::model::Animator> animator, const parley::Mesh& templ,
                         const parley::model::StyleStats& style, const parley::model::ElementGains& gains,
                         const parley::model::LiveOptions& options, QObject* parent)
    : QObject(parent), animator_(std::move(animator)), templ_(templ), fps_(animator_->info().fps), style_(style),
      gains_(gains) {
    live_ = std::make_unique<parley::model::LiveAnimator>(*animator_, templ_, style, options);
    // OpenBLAS's spare threads would spin between the stream's small products, a core's worth.
    blasThreads_ = parley::model::setBlasThreads(1);
    live_->setGains(gains);
    worker_ = std::thread([this] { work(); });
}

LiveSession::~LiveSession() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    if (worker_.joinable()) worker_.join();
    if (blasThreads_ > 0) parley::model::setBlasThreads(blasThreads_);
}

void LiveSession::push(const std::vector<float>& mono16k) {
    double sum = 0;
    for (float s : mono16k) sum += double(s) * s;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (finishing_) return;
        if (recording_) recorded_.insert(recorded_.end(), mono16k.begin(), mono16k.end());
        levelDb_ = mono16k.empty() || sum <= 0 ? -120.0 : 10 * std::log10(sum / double(mono16k.size()));
        chunkSeconds_ = double(mono16k.size()) / parley::kModelSampleRate;
        audio_.push_back(mono16k);
        pendingSamples_ += mono16k.size();
        while (pendingSamples_ > kMaxPendingSamples && audio_.size() > 1) {
            pendingSamples_ -= audio_.front().size();
            droppedSamples_ += audio_.front().size();
            audio_.pop_front();
        }
    }
    wake_.notify_one();
}

void LiveSession::setStyle(const parley::model::StyleStats& style, const parley::model::ElementGains& gains) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        style_ = style;
        gains_ = gains;
        styleChanged_ = true;
    }
    wake_.notify_one();
}

void LiveSession::finish() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        finishing_ = true;
    }
    wake_.notify_one();
}

void LiveSession::setRecording(bool on) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (on && !recording_) recorded_.clear();
    recording_ = on;
}

std::vector<float> LiveSession::recorded() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return recorded_;
}

double LiveSession::recordedSeconds() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return double(recorded_.size()) / parley::kModelSampleRate;
}

std::shared_ptr<const parley::VertexSequence> LiveSession::takeLatestFrame() {
    std::shared_ptr<const parley::VertexSequence> latest;
    while (auto f = frames_.pop()) latest = *f;
    return latest;
}

LiveStatus LiveSession::status() const {
    LiveStatus s;
    s.lookaheadMs = 1000 * live_->lookaheadSeconds();
    std::lock_guard<std::mutex> lock(mutex_);
    s.chunkMs = 1000 * chunkSeconds_;
    s.computeMs = 1000 * parley::rankPercentile(compute_, 0.99);
    s.levelDb = levelDb_;
    s.frames = made_;
    s.droppedFrames = frames_.dropped();
    s.droppedAudioMs = droppedSamples_ * 1000 / parley::kModelSampleRate;
    return s;
}

void LiveSession::work() {
    parley::model::setComputeThreadsOfThisThread(1);
    const std::size_t width = templ_.positions.size();
    auto sink = [&](const float* rows, std::size_t first, std::size_t count) {
        // Every frame is queued (the viewport shows the newest); a stalled GUI drops old ones.
        for (std::size_t i = 0; i < count; ++i) {
            auto frame = std::make_shared<parley::VertexSequence>(1, templ_.vertexCount(), fps_);
            std::copy(rows + i * width, rows + (i + 1) * width, frame->data.begin());
            frames_.push(std::move(frame));
        }
        made_ = first + count;
    };
    try {
        for (;;) {
            std::vector<float> chunk;
            bool finish = false;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return stopping_ || finishing_ || styleChanged_ || !audio_.empty(); });
                if (stopping_) return;
                if (styleChanged_) {
                    live_->setStyle(style_);
                    live_->setGains(gains_);
                    styleChanged_ = false;
                }
                if (!audio_.empty()) {
                    chunk = std::move(audio_.front());
                    audio_.pop_front();
                    pendingSamples_ -= chunk.size();
                } else if (finishing_) {
                    finish = true;
                }
            }
            if (finish) {
                live_->finish(sink);
                return;
            }
            if (chunk.empty()) continue;
            const auto start = std::chrono::steady_clock::now();
            live_->push(chunk.data(), chunk.size(), sink);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::lock_guard<std::mutex> lock(mutex_);
            compute_.push_back(seconds);
            if (compute_.size() > kComputeWindow) compute_.erase(compute_.begin());
        }
    } catch (const std::exception& e) {
        QMetaObject::invokeMethod(
            this, [this, what = QString::fromStdString(e.what())] { emit failed(what); }, Qt::QueuedConnection);
    }
}

}  // namespace parley::widgets
