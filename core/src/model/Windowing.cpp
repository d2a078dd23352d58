#include "model/Windowing.h"

#include <algorithm>

namespace parley::model {

WindowPlan::WindowPlan(int64_t total, int64_t length, int64_t margin, int64_t fade)
    : total_(total), margin_(margin), fade_(fade) {
    length = effectiveLength(length, margin, fade);
    if (total <= length) {
        windows_.push_back({0, total});
        return;
    }
    const int64_t stride = step(length, margin, fade);
    for (int64_t b = 0;; b += stride) {
        const int64_t e = std::min(total, b + length);
        windows_.push_back({b, e});
        if (e == total) break;
    }
}

float WindowPlan::weight(std::size_t w, int64_t i) const { return weightIn(windows_[w], i, total_, margin_, fade_); }

int64_t WindowPlan::effectiveLength(int64_t length, int64_t margin, int64_t fade) {
    return std::max(length, 2 * margin + fade + 1);
}

int64_t WindowPlan::step(int64_t length, int64_t margin, int64_t fade) {
    return effectiveLength(length, margin, fade) - 2 * margin - fade;
}

float WindowPlan::weightIn(Window win, int64_t i, int64_t total, int64_t margin, int64_t fade) {
    const int64_t len = win.end - win.begin;
    const int64_t lead = win.begin == 0 ? len : i - margin;
    const int64_t trail = win.end == total ? len : len - 1 - i - margin;
    const int64_t d = std::min(lead, trail);
    if (d < 0) return 0.f;
    return std::min(1.f, float(d + 1) / float(fade + 1));
}

}  // namespace parley::model
