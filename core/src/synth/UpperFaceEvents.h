#pragma once
// Where the upper face moves in a synthetic utterance, found in its audio the way people time
// it: blinks at the pauses between phrases (and, in long runs of speech, at the next syllable
// boundary once the speaker's blink interval has passed); brow raises on pitch accents. Timing
// follows the audio, so a network can learn it; how much and how often follows the speaker.
#include <vector>

namespace parley::synth {

struct Prosody;

// A run of silence inside or after speech: [start, end) in frames.
struct Pause {
    int start, end;
};

// Pauses of at least minSeconds, after the first speech of the clip (leading silence is the
// speaker waiting, not a phrase boundary). Silence = level below silenceDb.
std::vector<Pause> findPauses(const Prosody& prosody, double fps, double minSeconds = 0.12, double silenceDb = -40.0);

// Frames of pitch accents: local peaks of the standardised, lightly smoothed pitch contour above
// `threshold` deviations, at least minGapSeconds apart (higher peaks win).
std::vector<int> findPitchAccents(const std::vector<double>& standardisedPitch, const Prosody& prosody, double fps,
                                  double threshold = 0.6, double minGapSeconds = 0.5);

// Blink onsets (seconds): one shortly after each pause begins, plus one at the next energy dip
// whenever speech has run longer than `interval` seconds since the last blink.
std::vector<double> findBlinkOnsets(const Prosody& prosody, const std::vector<Pause>& pauses, double fps,
                                    double interval, double latencySeconds);

}  // namespace parley::synth
