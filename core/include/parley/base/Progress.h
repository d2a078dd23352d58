#pragma once
// Core never starts threads of its own. Long jobs take a Progress: a sink for
// (fraction, message) reports and a cancel flag they poll once per chunk/batch. The GUI's
// adapter runs the job on a worker thread and sets the flag directly.
#include <atomic>
#include <functional>
#include <string>

#include "parley/base/Error.h"

namespace parley {

class Progress {
public:
    using Sink = std::function<void(double fraction, const std::string& message)>;

    Progress() = default;
    Progress(Sink sink, const std::atomic<bool>* cancel) : sink_(std::move(sink)), cancel_(cancel) {}

    void report(double fraction, const std::string& message = {}) const {
        if (sink_) sink_(fraction, message);
    }
    bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
    // Throws parley::Cancelled when the flag is set; call at chunk boundaries.
    void checkCancelled() const {
        if (cancelled()) throw Cancelled();
    }
    // A child view that maps [0,1] onto [begin,end] of this one, for nested jobs.
    Progress sub(double begin, double end) const {
        if (!sink_) return Progress(Sink{}, cancel_);
        Sink parent = sink_;
        return Progress([parent, begin, end](double f, const std::string& m) { parent(begin + (end - begin) * f, m); },
                        cancel_);
    }

private:
    Sink sink_;
    const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace parley
