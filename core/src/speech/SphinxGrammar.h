#pragma once
// The forced-alignment grammar: a transcript as a finite-state grammar whose arcs are single
// phones. Each phone is a dictionary "word" of its own ("ph_aa" pronounced AA), so the decoder's
// segmentation is the phone segmentation; words are recovered by matching the decoded phones
// against the transcript's pronunciations.
//
//   state 0 --word 1 (each pronunciation a parallel chain of phone arcs)--> state 1 --word 2--> ...
//   <sil> loops on every word-boundary state (0..W), so pauses are optional and only between words.
#include <string>
#include <vector>

#include <pocketsphinx.h>

namespace parley::speech::detail {

struct WordPronunciations {
    std::string word;
    std::vector<std::vector<std::string>> variants;  // phones as in the dictionary ("AA", "B")
};

// Looks every word up with all its variants ("word", "word(2)", ...); words the dictionary lacks
// are appended to `missing` (each once, in transcript order).
std::vector<WordPronunciations> lookUpPronunciations(ps_decoder_t* ps, const std::vector<std::string>& words,
                                                     std::vector<std::string>& missing);

// The dictionary word that stands for one phone, added to the decoder's dictionary on first use.
std::string phoneWord(ps_decoder_t* ps, const std::string& phone);
bool isPhoneWord(const std::string& word);
std::string phoneOfWord(const std::string& word);  // "ph_aa" -> "aa"

// The grammar for `words`; the caller hands it to ps_set_fsg and frees its own reference.
fsg_model_t* buildAlignmentGrammar(ps_decoder_t* ps, const std::vector<WordPronunciations>& words);

// For decoded phones (lower case, no silences): the index of the word each belongs to, or an
// empty vector when they are not exactly the words' pronunciations in order.
std::vector<int> assignPhonesToWords(const std::vector<std::string>& phones,
                                     const std::vector<WordPronunciations>& words);

}  // namespace parley::speech::detail
