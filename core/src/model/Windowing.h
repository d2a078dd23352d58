#pragma once
// Overlapping windows for long sequences: each window drops `margin` frames at its inner edges
// (where convolutions see the window's zero padding instead of the clip) and crossfades
// linearly over `fade` frames with its neighbour, so windowed output has no seams and matches
// the whole-clip pass, while memory stays bounded by the window length.
#include <cstdint>
#include <vector>

namespace parley::model {

struct Window {
    int64_t begin = 0, end = 0;  // [begin, end) in frames
};

class WindowPlan {
public:
    WindowPlan(int64_t total, int64_t length, int64_t margin, int64_t fade);
    const std::vector<Window>& windows() const { return windows_; }
    // Blend weight of local frame i of window w (0 inside dropped margins, ramps in the fade).
    float weight(std::size_t w, int64_t i) const;

    // The plan's layout without its total, for a stream whose length is not known yet: window k
    // begins at k * step and is `length` long unless the clip ends first; only the last window
    // depends on the total. weightIn() is weight() for any window of a clip `total` frames long.
    static int64_t effectiveLength(int64_t length, int64_t margin, int64_t fade);
    static int64_t step(int64_t length, int64_t margin, int64_t fade);
    static float weightIn(Window win, int64_t i, int64_t total, int64_t margin, int64_t fade);

private:
    int64_t total_, margin_, fade_;
    std::vector<Window> windows_;
};

}  // namespace parley::model
