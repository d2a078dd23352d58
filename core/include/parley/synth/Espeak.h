#pragma once
// espeak-ng through its library API (speak_lib.h), synchronous mode: audio arrives through the
// synth callback together with phoneme events whose positions are in audio samples. The
// library is one global, not thread-safe state, so there is exactly one EspeakEngine and every
// call into it is serialised. espeak-ng also carries state from one utterance to the next, so
// each sentence is spoken in a short-lived forked child of a process that has only initialised
// the library: the same sentence and voice give the same samples whatever came before.
#include <mutex>
#include <string>
#include <vector>

namespace parley::synth {

struct VoiceSettings {
    std::string language = "en";  // espeak-ng language/voice name: en, de, fr, es, it, ...
    std::string variant;          // a voice variant such as "m3" or "f2" (empty: the default)
    int pitch = 50;               // 0..100, base pitch
    int range = 50;               // 0..100, pitch range (intonation)
    int rate = 165;               // words per minute
    std::string espeakName() const { return variant.empty() ? language : language + "+" + variant; }
};

struct PhonemeEvent {
    std::string phoneme;  // IPA as espeak-ng names it ("p", "aɪ", "iː"); "_" for a pause
    long start = 0;       // first sample
    long end = 0;         // one past the last sample
};

struct Utterance {
    std::vector<float> samples;  // mono, [-1, 1]
    int sampleRate = 22050;
    std::vector<PhonemeEvent> phonemes;
};

class EspeakEngine {
public:
    static EspeakEngine& instance();  // initialises espeak-ng on first use; throws if it cannot

    // Speaks one sentence; throws parley::Error if the voice is unknown or synthesis fails.
    Utterance speak(const std::string& text, const VoiceSettings& voice);
    int sampleRate() const { return sampleRate_; }
    bool hasVoice(const std::string& language);

private:
    EspeakEngine();
    std::mutex mutex_;
    int sampleRate_ = 22050;
};

}  // namespace parley::synth
