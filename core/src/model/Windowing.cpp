#include "model/Windowing.h"

#include <algorithm>

namespace parley::model {

WindowPlan::WindowPlan(int64_t total, int64_t length, int64_t margin, int64_t fade)
    : total_(total), margin_(margin), fade_(fade) {
    length = std::max(length, 2 * margin + fade + 1);
    if (total <= length) {
        windows_.push_back({0, total});
        return;
    }
    const int64_t step = length - 2 * margin - fade;
    for (int64_t b = 0;; b += step) {
        const int64_t e = std::min(total, b + length);
        windows_.push_back({b, e});
        if (e == total) break;
    }
}

float WindowPlan::weight(std::size_t w, int64_t i) const {
    const Window& win = windows_[w];
    const int64_t len = win.end - win.begin;
    const int64_t lead = win.begin == 0 ? len : i - margin_;
    const int64_t trail = win.end == total_ ? len : len - 1 - i - margin_;
    const int64_t d = std::min(lead, trail);
    if (d < 0) return 0.f;
    return std::min(1.f, float(d + 1) / float(fade_ + 1));
}

}  // namespace parley::model
