#pragma once
// flite speaks with the CMU phone set (ARPAbet in lower case: "aa", "b", "ch", "pau"); the rest
// of the synthetic corpus (visemes, coarticulation, the corpus' phoneme timings that eval-speech
// compares with) speaks espeak-ng's IPA. Mapping flite's phones onto the IPA espeak-ng's English
// voices use makes one viseme table serve both engines.
#include <string>

namespace parley::synth {

// "aa" -> "ɑː", "ay" -> "aɪ", "p" -> "p", "pau" -> "_"; stress digits ("aa1") are ignored.
// Unknown phones come back unchanged (visemesOf treats them as "other").
std::string arpabetToIpa(const std::string& phone);

}  // namespace parley::synth
