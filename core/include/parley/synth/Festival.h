#pragma once
// Festival (Debian's festival with festvox voices) as the corpus' third speech engine: a
// diphone voice cut from a real speaker's recordings (ked, kal) and an HTS voice trained on
// one (cmu_us_slt_arctic_hts), so the corpus hears more real vocal tracts than flite's.
// Festival is a Scheme interpreter with global state and no stable C++ API in Debian, so each
// sentence is spoken by its own `festival --batch` process: the same text and voice give the
// same samples whatever was spoken before, and a stuck process is killed after a timeout.
// Segment timings come from the utterance's Segment relation (utt.save.segs: end times in
// seconds); phones are Festival's radio set (ARPAbet), mapped to espeak-ng's IPA.
#include <string>
#include <vector>

#include "parley/synth/Espeak.h"

namespace parley::synth {

class FestivalEngine {
public:
    // The English voices this machine has installed, in the order speakers take them; empty
    // when festival or its voices are missing (see missingReason()).
    static const std::vector<std::string>& voiceNames();
    // Why voiceNames() is empty, as a message that names the Debian packages to install.
    static std::string missingReason();

    // Speaks one English sentence. `durationStretch` > 1 speaks slower (Duration_Stretch); the
    // audio is resampled to `sampleRate` and the phoneme positions are in its samples.
    // Throws parley::Error for an unknown voice, a failed or timed-out synthesis.
    static Utterance speak(const std::string& text, const std::string& voice, double durationStretch, int sampleRate);
};

// Parses the text of an utt.save.segs file (a header, "#", then "END_SECONDS 100 PHONE" lines)
// into phonemes on `sampleRate` samples, clipped to `totalSamples`. Throws parley::Error naming
// `source` for a line that is not a segment or times that go backwards.
std::vector<PhonemeEvent> parseFestivalSegments(const std::string& text, int sampleRate, long totalSamples,
                                                const std::string& source);

}  // namespace parley::synth
