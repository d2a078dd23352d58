#pragma once
// Whether the viewport's picture is in motion: playback, scrubbing, a camera drag, a live stream.
// Changes that follow each other within `gap` make a stream; settle() (the viewport calls it once
// no change has come for a while) makes the picture still again. The first change after a still is
// not yet motion, so a single step (an arrow key, one wheel notch, a re-decoded animation) is
// drawn in full detail at once. Times are milliseconds on any steady clock.
#include <cstdint>
#include <limits>

namespace parley::widgets {

class MotionStream {
public:
    explicit MotionStream(std::int64_t gapMs = 150) : gap_(gapMs) {}
    void setGap(std::int64_t gapMs) { gap_ = gapMs; }

    void change(std::int64_t nowMs) {
        moving_ = last_ != kNever && nowMs - last_ < gap_;
        last_ = nowMs;
    }
    void settle() {
        moving_ = false;
        last_ = kNever;
    }
    bool moving() const { return moving_; }

private:
    static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::min();
    std::int64_t gap_;
    std::int64_t last_ = kNever;
    bool moving_ = false;
};

}  // namespace parley::widgets
