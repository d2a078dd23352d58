#pragma once
// The exact phoneme timings of Parley's synthetic corpus: parley-corpus.json stores, per clip,
// espeak-ng's phoneme events ("phoneme" in IPA, "startSample", "endSample" at "sampleRate").
// They are read here as ARPAbet PhoneSpans (PhoneClass.h's mapping), so the lip metrics measure
// the corpus and PocketSphinx-aligned human speech by the same rule.
#include <map>
#include <string>
#include <vector>

#include "parley/speech/PhoneTiming.h"

namespace parley::speech {

struct CorpusClipPhones {
    std::string text;               // the sentence spoken
    std::vector<PhoneSpan> phones;  // pauses as "sil"; time outside every span is silence too
};

// Keyed "<subject>_<sentence>" (the clip's file stem). Throws parley::Error naming the file when
// the manifest is missing, unreadable, or a clip has no phoneme list (corpora made before the
// timings were stored).
std::map<std::string, CorpusClipPhones> readCorpusPhones(const std::string& corpusDir);

}  // namespace parley::speech
