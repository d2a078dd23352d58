#include "UpperFaceEvents.h"

#include <algorithm>
#include <cmath>

#include "parley/synth/Prosody.h"

namespace parley::synth {

std::vector<Pause> findPauses(const Prosody& prosody, double fps, double minSeconds, double silenceDb) {
    const auto& e = prosody.energyDb;
    const int n = int(e.size()), minFrames = std::max(1, int(std::lround(minSeconds * fps)));
    std::vector<Pause> pauses;
    int f = 0;
    while (f < n && e[f] < silenceDb) ++f;  // leading silence
    while (f < n) {
        while (f < n && e[f] >= silenceDb) ++f;
        const int start = f;
        while (f < n && e[f] < silenceDb) ++f;
        // Stop closures are short silences inside words; only longer runs are phrase pauses.
        // A silence that runs to the end of the clip is the end of the utterance: always a pause.
        if (f > start && (f - start >= minFrames || f == n)) pauses.push_back({start, f});
    }
    return pauses;
}

std::vector<int> findPitchAccents(const std::vector<double>& pitch, const Prosody& prosody, double fps,
                                  double threshold, double minGapSeconds) {
    std::vector<int> peaks;
    for (int f = 1; f + 1 < int(pitch.size()); ++f)
        if (prosody.f0[f] > 0 && pitch[f] > threshold && pitch[f] >= pitch[f - 1] && pitch[f] > pitch[f + 1])
            peaks.push_back(f);
    std::sort(peaks.begin(), peaks.end(),
              [&](int a, int b) { return pitch[a] > pitch[b] || (pitch[a] == pitch[b] && a < b); });
    const int minGap = int(minGapSeconds * fps);
    std::vector<int> kept;
    for (int p : peaks)
        if (std::none_of(kept.begin(), kept.end(), [&](int k) { return std::abs(k - p) < minGap; })) kept.push_back(p);
    std::sort(kept.begin(), kept.end());
    return kept;
}

std::vector<double> findBlinkOnsets(const Prosody& prosody, const std::vector<Pause>& pauses, double fps,
                                    double interval, double latency) {
    const auto& e = prosody.energyDb;
    const int n = int(e.size());
    std::vector<double> onsets;
    int first = 0;
    while (first < n && e[first] < -40.0) ++first;
    double last = first / fps;  // a speaker starts talking with open eyes
    std::size_t next = 0;
    for (int f = first; f < n; ++f) {
        const double t = f / fps;
        if (next < pauses.size() && f == pauses[next].start) {
            onsets.push_back(t + latency);
            last = t + latency;
            f = pauses[next++].end - 1;
            continue;
        }
        // In running speech: once the interval has passed, the next dip of the level (a syllable
        // boundary) takes the blink.
        if (t - last > interval && f > 0 && f + 1 < n && e[f] < e[f - 1] && e[f] <= e[f + 1]) {
            onsets.push_back(t);
            last = t;
        }
    }
    return onsets;
}

}  // namespace parley::synth
