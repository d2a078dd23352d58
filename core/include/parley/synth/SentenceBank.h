#pragma once
// The sentences the synthetic speakers say: short, everyday sentences written for Parley (no
// third-party text), at least 40 distinct ones per language, rich in bilabials, labiodentals
// and rounded vowels so every viseme occurs often.
#include <string>
#include <vector>

namespace parley::synth {

// Languages with a sentence list (espeak-ng voice names): en, de, fr, es, it, pt, nl.
const std::vector<std::string>& sentenceLanguages();
// Throws parley::Error naming the language if there is no list for it.
const std::vector<std::string>& sentencesFor(const std::string& language);

}  // namespace parley::synth
