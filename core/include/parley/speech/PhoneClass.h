#pragma once
// The phone classes the lip metrics look at, for ARPAbet phones (PocketSphinx, CMUdict) and for
// espeak-ng's IPA phonemes (Parley's synthetic corpus), so both kinds of timings are measured by
// one rule.
#include <string>
#include <vector>

namespace parley::speech {

enum class PhoneClass {
    Silence,      // sil (pauses, fillers, noise)
    Bilabial,     // p b m: the lips must close
    Labiodental,  // f v: the lower lip meets the upper teeth
    Rounded,      // uw w ow: the lips round, the mouth narrows
    OpenVowel,    // aa ae ao aw ay: the mouth opens. Not ah: without stress marks (this
                  // CMUdict has none) ah is also the schwa of "the", "a", "about", which
                  // barely opens; on the synthetic corpus' ground truth the aperture test
                  // fires on 37% of schwas against 89-100% of /a aɪ aʊ/.
    Other
};

PhoneClass phoneClassOf(const std::string& arpabet);
const char* phoneClassName(PhoneClass c);

struct ArpabetPart {
    std::string phone;   // ARPAbet, lower case; "sil" for a pause
    double share = 1.0;  // fraction of the IPA phoneme's duration
};

// espeak-ng IPA ("p", "aɪ", "iː", "_") to ARPAbet. Length and stress marks are ignored;
// diphthongs and affricates English has map whole (aɪ -> ay, oʊ/əʊ -> ow, tʃ -> ch); any other
// multi-letter phoneme splits evenly into its letters, as the synthetic face animates it.
// Letters without an English counterpart map to the nearest ARPAbet phone by place and
// rounding; unknown ones to "spn" (CMU's name for unidentifiable speech, class Other).
std::vector<ArpabetPart> arpabetOfIpa(const std::string& ipa);

}  // namespace parley::speech
