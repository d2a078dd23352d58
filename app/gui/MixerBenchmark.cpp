#include "MixerBenchmark.h"

#include <QApplication>
#include <QTimer>
#include <algorithm>
#include <cstdio>

#include "MainWindow.h"
#include "engine/AnimationEngine.h"

namespace parley::gui {

MixerBenchmark::MixerBenchmark(MainWindow* window, int steps) : QObject(window), window_(window), steps_(steps) {}

void MixerBenchmark::start() {
    connect(window_->engine(), &widgets::AnimationEngine::animationChanged, this, [this](double ms) {
        if (!waiting_ || !window_->engine()->animation()) return;
        waiting_ = false;
        if (done_ >= 0) latencies_.push_back(ms);
        ++done_;
        QTimer::singleShot(50, this, &MixerBenchmark::next);
    });
    // The first animation (model load + audio encode) is not a slider move: wait for it.
    auto* poll = new QTimer(this);
    connect(poll, &QTimer::timeout, this, [this, poll] {
        if (window_->engine()->isBusy() || !window_->engine()->animation()) return;
        if (window_->document()->state().styleMix.isEmpty()) {
            // --dataset/--mix fill the mix once the library has scanned the folder: give it 30 s.
            if (++idlePolls_ < 150) return;
            std::fprintf(stderr, "parley: --bench-mixer needs clips in the mix (use --dataset and --mix)\n");
            QApplication::exit(2);
            return;
        }
        poll->stop();
        done_ = 0;
        next();
    });
    poll->start(200);
}

void MixerBenchmark::next() {
    if (done_ >= steps_) {
        std::vector<double> v = latencies_;
        std::sort(v.begin(), v.end());
        std::printf(
            "parley: mixer latency over %zu weight changes: median %.1f ms, min %.1f ms, max %.1f ms (%zu frames)\n",
            v.size(), v[v.size() / 2], v.front(), v.back(), window_->engine()->animation()->frames);
        std::fflush(stdout);
        QApplication::exit(0);
        return;
    }
    waiting_ = true;
    const double w = 0.2 + 0.8 * double(done_ % 5) / 4.0 + 0.01 * done_;  // always a new value
    window_->document()->setStyleWeight(0, w);
}

}  // namespace parley::gui
