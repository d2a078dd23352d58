#pragma once
// Phone and word timings of one utterance, in seconds from the start of the audio. Phones are
// CMU ARPAbet in lower case without stress ("p", "aa", "uw"); every stretch without speech
// (pauses, breaths, noise) is one "sil" span. Spans are in time order and do not overlap.
#include <cmath>
#include <string>
#include <vector>

namespace parley::speech {

struct PhoneSpan {
    std::string phone;
    double start = 0;  // seconds
    double end = 0;    // seconds, > start
};

struct WordSpan {
    std::string word;  // as it was looked up in the dictionary (lower case)
    double start = 0;
    double end = 0;
};

struct PhoneAlignment {
    std::vector<PhoneSpan> phones;
    std::vector<WordSpan> words;  // empty when the phones were decoded without a transcript
    double duration = 0;          // of the audio, seconds
    bool forced = false;          // true: aligned to a transcript; false: free phone decoding
    // Forced alignment only: the mean acoustic log-likelihood (nats) per 10 ms speech frame,
    // relative to the best-scoring senone of each frame (0 = the best any phone could do).
    // NaN for free decoding.
    double scorePerSpeechFrame = std::nan("");
};

}  // namespace parley::speech
