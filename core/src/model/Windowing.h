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

private:
    int64_t total_, margin_, fade_;
    std::vector<Window> windows_;
};

}  // namespace parley::model
