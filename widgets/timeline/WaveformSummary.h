#pragma once
// Min/max summaries of a waveform at several zoom levels (a mip pyramid): level 0 holds the
// extremes of every `baseBucket` samples, each further level those of twice as many. Drawing a
// column then reads a few buckets of the coarsest level that still resolves it, so zooming
// a long recording costs the same as a short one.
#include <cstddef>
#include <vector>

namespace parley::widgets {

class WaveformSummary {
public:
    struct Span {
        float lo = 0.f, hi = 0.f;
    };

    WaveformSummary() = default;
    WaveformSummary(std::vector<float> samples, int sampleRate, int baseBucket = 32);

    bool isEmpty() const { return samples_.empty(); }
    int sampleRate() const { return rate_; }
    double duration() const { return rate_ > 0 ? double(samples_.size()) / rate_ : 0.0; }
    std::size_t levelCount() const { return levels_.size(); }
    std::size_t bucketSize(std::size_t level) const { return std::size_t(base_) << level; }
    const std::vector<Span>& level(std::size_t l) const { return levels_[l]; }
    // The level whose bucket is the largest not exceeding samplesPerColumn; -1 = use raw samples.
    int levelFor(double samplesPerColumn) const;

    // Extremes for `columns` equal columns covering [t0, t1) seconds; columns outside the audio
    // are empty (lo > hi).
    std::vector<Span> columns(double t0, double t1, int columns) const;

private:
    std::vector<float> samples_;
    int rate_ = 0;
    int base_ = 32;
    std::vector<std::vector<Span>> levels_;
};

}  // namespace parley::widgets
