#include "timeline/WaveformSummary.h"

#include <algorithm>
#include <cmath>

namespace parley::widgets {

WaveformSummary::WaveformSummary(std::vector<float> samples, int sampleRate, int baseBucket)
    : samples_(std::move(samples)), rate_(sampleRate), base_(std::max(1, baseBucket)) {
    if (samples_.empty()) return;
    std::vector<Span> level((samples_.size() + base_ - 1) / base_);
    for (std::size_t b = 0; b < level.size(); ++b) {
        const auto first = samples_.begin() + long(b * base_);
        const auto last = samples_.begin() + long(std::min(samples_.size(), (b + 1) * base_));
        const auto [lo, hi] = std::minmax_element(first, last);
        level[b] = {*lo, *hi};
    }
    levels_.push_back(std::move(level));
    while (levels_.back().size() > 1) {
        const std::vector<Span>& prev = levels_.back();
        std::vector<Span> next((prev.size() + 1) / 2);
        for (std::size_t b = 0; b < next.size(); ++b) {
            const Span& a = prev[2 * b];
            const Span& c = 2 * b + 1 < prev.size() ? prev[2 * b + 1] : a;
            next[b] = {std::min(a.lo, c.lo), std::max(a.hi, c.hi)};
        }
        levels_.push_back(std::move(next));
    }
}

int WaveformSummary::levelFor(double samplesPerColumn) const {
    int best = -1;
    for (std::size_t l = 0; l < levels_.size(); ++l)
        if (double(bucketSize(l)) <= samplesPerColumn) best = int(l);
    return best;
}

std::vector<WaveformSummary::Span> WaveformSummary::columns(double t0, double t1, int count) const {
    std::vector<Span> out(std::size_t(std::max(0, count)), Span{1.f, -1.f});  // lo > hi: nothing there
    if (samples_.empty() || count <= 0 || t1 <= t0) return out;
    const double samplesPerColumn = (t1 - t0) * rate_ / count;
    const int l = levelFor(samplesPerColumn);
    const double unit = l < 0 ? 1.0 : double(bucketSize(std::size_t(l)));
    const long long total = l < 0 ? (long long)samples_.size() : (long long)levels_[std::size_t(l)].size();
    for (int c = 0; c < count; ++c) {
        const double s0 = (t0 + (t1 - t0) * c / count) * rate_ / unit;
        const double s1 = (t0 + (t1 - t0) * (c + 1) / count) * rate_ / unit;
        long long b0 = (long long)std::floor(s0), b1 = std::max(b0 + 1, (long long)std::ceil(s1));
        b0 = std::max(0LL, b0);
        b1 = std::min(total, b1);
        if (b0 >= b1) continue;
        Span span{1.f, -1.f};
        for (long long b = b0; b < b1; ++b) {
            const Span v = l < 0 ? Span{samples_[std::size_t(b)], samples_[std::size_t(b)]}
                                 : levels_[std::size_t(l)][std::size_t(b)];
            span.lo = std::min(span.lo, v.lo);
            span.hi = std::max(span.hi, v.hi);
        }
        out[std::size_t(c)] = span;
    }
    return out;
}

}  // namespace parley::widgets
