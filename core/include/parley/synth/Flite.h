#pragma once
// flite (CMU's small synthesis engine, Debian's flite1-dev) through its C API: a second engine
// beside espeak-ng whose voices are built from recordings of real speakers (clustergen voices
// slt, rms, awb; the diphone voice kal), so the corpus hears more than one formant synthesiser.
// Segment timings come from the utterance's Segment relation (each segment's "end" in seconds);
// phones are mapped to espeak-ng's IPA (ArpabetPhones.h) so the visemes need no second table.
// flite keeps voices as process-wide state: calls are serialised by the engine's mutex. The same
// text and voice give the same samples (its noise source, rand(), is seeded per sentence).
#include <mutex>
#include <string>
#include <vector>

#include "parley/synth/Espeak.h"

namespace parley::synth {

class FliteEngine {
public:
    static FliteEngine& instance();  // registers the voices on first use

    // The voices this build has, in the order speakers take them.
    static const std::vector<std::string>& voiceNames();  // cmu_us_slt, cmu_us_rms, cmu_us_awb, cmu_us_kal16
    bool hasVoice(const std::string& name) const;

    // Speaks one English sentence. `durationStretch` > 1 speaks slower (flite's duration_stretch);
    // the audio is resampled to `sampleRate` and the phoneme positions are in its samples.
    // Throws parley::Error for an unknown voice or a failed synthesis.
    Utterance speak(const std::string& text, const std::string& voice, double durationStretch, int sampleRate);

private:
    FliteEngine();
    std::vector<std::pair<std::string, void*>> voices_;  // name, cst_voice*
    std::mutex mutex_;
};

}  // namespace parley::synth
