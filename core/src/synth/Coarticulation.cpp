#include "parley/synth/Coarticulation.h"

#include <algorithm>
#include <cmath>

namespace parley::synth {

namespace {

struct Segment {
    Viseme viseme;
    double start, end;  // seconds
};

// Decay rates (1/s) of the dominance before and after a segment. Lip contact is sharper than
// the slow jaw and rounding gestures, which spread far into neighbouring segments.
constexpr std::array<double, kMouthChannels> kAnticipation{11, 9, 12, 30, 26, 14};
constexpr std::array<double, kMouthChannels> kCarryOver{14, 11, 14, 34, 30, 16};
constexpr double kRestDominance = 0.015;  // a faint pull to neutral everywhere

}  // namespace

std::vector<MouthFrame> coarticulate(const std::vector<PhonemeEvent>& phonemes, int sampleRate, double fps,
                                     std::size_t frames, double sharpness) {
    std::vector<Segment> segments;
    for (const PhonemeEvent& e : phonemes) {
        const double start = double(e.start) / sampleRate, end = double(e.end) / sampleRate;
        double t = start;
        for (const VisemePart& part : visemesOf(e.phoneme)) {
            const double len = (end - start) * part.share;
            segments.push_back({part.viseme, t, t + len});
            t += len;
        }
    }
    std::vector<MouthFrame> out(frames);
    for (std::size_t f = 0; f < frames; ++f) {
        const double time = f / fps;
        MouthFrame num{}, den{};
        den.fill(kRestDominance);
        // Segments further than ~0.6 s contribute nothing measurable; skip them cheaply.
        for (const Segment& s : segments) {
            if (s.end < time - 0.6 || s.start > time + 0.6) continue;
            // Distance to the segment's core (its middle 40%): inside it the dominance is flat.
            const double mid = 0.5 * (s.start + s.end), half = 0.2 * (s.end - s.start);
            const double before = mid - half - time, after = time - (mid + half);
            for (int c = 0; c < kMouthChannels; ++c) {
                double dist = 0, rate = 0;
                if (before > 0) dist = before, rate = kAnticipation[c];
                else if (after > 0) dist = after, rate = kCarryOver[c];
                const double d = s.viseme.dominance[c] * std::exp(-rate * sharpness * dist);
                num[c] += d * s.viseme.target[c];
                den[c] += d;
            }
        }
        for (int c = 0; c < kMouthChannels; ++c) out[f][c] = num[c] / den[c];
    }
    return out;
}

}  // namespace parley::synth
