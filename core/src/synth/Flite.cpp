#include "parley/synth/Flite.h"

#include <flite/flite.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/synth/ArpabetPhones.h"
#include "parley/synth/Random.h"

// Each voice library exports one registration function (flite's own tools declare them the
// same way; no header of flite1-dev does).
extern "C" {
cst_voice* register_cmu_us_slt(const char* voxdir);
cst_voice* register_cmu_us_rms(const char* voxdir);
cst_voice* register_cmu_us_awb(const char* voxdir);
cst_voice* register_cmu_us_kal16(const char* voxdir);
}

namespace parley::synth {

namespace {

struct Registration {
    const char* name;
    cst_voice* (*registerVoice)(const char*);
};

// slt (female, US), rms (male, US), awb (male, Scottish English), kal16 (male, US, diphones):
// three accents and two synthesis methods.
constexpr Registration kVoices[] = {{"cmu_us_slt", register_cmu_us_slt},
                                    {"cmu_us_rms", register_cmu_us_rms},
                                    {"cmu_us_awb", register_cmu_us_awb},
                                    {"cmu_us_kal16", register_cmu_us_kal16}};

struct UtteranceDeleter {
    void operator()(cst_utterance* u) const { delete_utterance(u); }
};

}  // namespace

FliteEngine& FliteEngine::instance() {
    static FliteEngine engine;
    return engine;
}

const std::vector<std::string>& FliteEngine::voiceNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& v : kVoices) n.emplace_back(v.name);
        return n;
    }();
    return names;
}

FliteEngine::FliteEngine() {
    flite_init();
    for (const auto& v : kVoices) {
        cst_voice* voice = v.registerVoice(nullptr);
        if (!voice) throw Error(std::string("flite: cannot register voice ") + v.name);
        voices_.emplace_back(v.name, voice);
    }
}

bool FliteEngine::hasVoice(const std::string& name) const {
    return std::any_of(voices_.begin(), voices_.end(), [&](const auto& v) { return v.first == name; });
}

Utterance FliteEngine::speak(const std::string& text, const std::string& voiceName, double durationStretch,
                             int sampleRate) {
    const auto it = std::find_if(voices_.begin(), voices_.end(), [&](const auto& v) { return v.first == voiceName; });
    if (it == voices_.end()) throw Error("flite: no voice '" + voiceName + "'");
    if (!(durationStretch > 0.2 && durationStretch < 5)) throw Error("flite: duration stretch out of range");
    auto* voice = static_cast<cst_voice*>(it->second);

    std::lock_guard<std::mutex> lock(mutex_);
    feat_set_float(voice->features, "duration_stretch", float(durationStretch));
    // The clustergen voices excite their vocoder with noise from the C library's rand(): seeded
    // from the voice and the text, the same sentence gives the same samples whatever was said
    // before (nothing else in Parley draws from rand(); espeak-ng speaks in a forked child).
    std::srand(unsigned(hashTag(voiceName + "\n" + text) & 0x7fffffffU));
    std::unique_ptr<cst_utterance, UtteranceDeleter> utt(flite_synth_text(text.c_str(), voice));
    const cst_wave* wave = utt ? utt_wave(utt.get()) : nullptr;
    if (!wave || wave->num_samples <= 0 || wave->sample_rate <= 0)
        throw Error("flite: " + voiceName + " produced no audio for \"" + text + "\"");

    std::vector<float> native(std::size_t(wave->num_samples));
    for (std::size_t i = 0; i < native.size(); ++i) native[i] = float(wave->samples[i]) / 32768.f;
    Utterance out;
    out.sampleRate = sampleRate;
    out.samples = resample(native, wave->sample_rate, sampleRate);
    const long total = long(out.samples.size());

    // Segments carry their end time; each starts where the previous one ended. Times are put on
    // the output rate's samples and kept inside the audio (the last pause may end a hair after).
    double previousEnd = 0;
    for (cst_item* s = relation_head(utt_relation(utt.get(), "Segment")); s; s = item_next(s)) {
        const double end = std::max(previousEnd, double(item_feat_float(s, "end")));
        PhonemeEvent e;
        e.phoneme = arpabetToIpa(item_feat_string(s, "name"));
        e.start = std::min(total, long(std::lround(previousEnd * sampleRate)));
        e.end = std::min(total, long(std::lround(end * sampleRate)));
        previousEnd = end;
        if (e.end > e.start) out.phonemes.push_back(std::move(e));
    }
    return out;
}

}  // namespace parley::synth
