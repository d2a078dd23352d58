#pragma once
// Which languages PhoneAligner can align: one per PocketSphinx acoustic model installed, found
// by layout, so installing another Debian model package (or unpacking a CMU Sphinx model) adds a
// language without code. A model folder MODELDIR/<name>/ counts when it holds
//   <name>/mdef            the acoustic model (e.g. en-us/en-us/)
//   *.dict                 a pronouncing dictionary (e.g. cmudict-en-us.dict)
// and, for decoding without a transcript, <name>-phone.lm.bin (a phonetic language model).
// MODELDIR is $PARLEY_POCKETSPHINX_MODELS if set, else PocketSphinx's own (pkg-config modeldir,
// /usr/share/pocketsphinx/model on Debian).
#include <string>
#include <vector>

namespace parley::speech {

struct AcousticModel {
    std::string name;         // the folder name, e.g. "en-us"
    std::string language;     // the part before '-': "en"
    std::string acousticDir;  // .../en-us/en-us
    std::string dictionary;   // .../en-us/cmudict-en-us.dict
    std::string phoneLm;      // .../en-us/en-us-phone.lm.bin, empty if missing
};

std::string acousticModelRoot();
std::vector<AcousticModel> installedAcousticModels();
// Language codes with a model ("en"), sorted, without duplicates.
std::vector<std::string> supportedLanguages();
// The model for "en" or "en-us" (a full name wins over a language code). Throws SpeechError
// (UnsupportedLanguage) naming the languages that are installed and where they were looked for.
AcousticModel acousticModelFor(const std::string& language);

}  // namespace parley::speech
