#pragma once
// Phonemes (espeak-ng's IPA names) to visemes: articulation targets for the mouth channels of
// the rig, with a dominance per channel saying how strongly the phoneme insists on it (for the
// coarticulation blend). Diphthongs and affricates split into their parts ("aɪ" -> a then ɪ,
// "pf" -> p then f), so every language espeak-ng speaks maps without a per-language table.
#include <array>
#include <string>
#include <vector>

namespace parley::synth {

enum MouthChannel { kJaw, kRound, kStretch, kPress, kTuck, kUpperRaise, kMouthChannels };

struct Viseme {
    std::string name;  // class: "bilabial", "labiodental", "open-vowel", "rest", ...
    std::array<double, kMouthChannels> target{};
    std::array<double, kMouthChannels> dominance{};
};

struct VisemePart {
    Viseme viseme;
    double share = 1.0;  // fraction of the phoneme's duration
};

// The visemes of one phoneme in order; "_" (a pause) gives the rest viseme.
std::vector<VisemePart> visemesOf(const std::string& ipaPhoneme);
// True for /p b m/ (and their variants): the phonemes that must close the lips.
bool isBilabialStop(const std::string& ipaPhoneme);

}  // namespace parley::synth
