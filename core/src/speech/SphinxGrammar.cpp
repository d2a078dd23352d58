#include "SphinxGrammar.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <sstream>

#include <sphinxbase/fsg_model.h>
#include <sphinxbase/logmath.h>

namespace parley::speech::detail {

namespace {

constexpr const char* kPhoneWordPrefix = "ph_";
// Probability of entering a pause at a word boundary. Only relative path scores matter; a pause
// that the audio has wins over the alternative anyway, this just discourages inventing one.
constexpr double kSilenceProbability = 0.1;

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::vector<WordPronunciations> lookUpPronunciations(ps_decoder_t* ps, const std::vector<std::string>& words,
                                                     std::vector<std::string>& missing) {
    std::vector<WordPronunciations> out;
    for (const auto& word : words) {
        WordPronunciations w{word, {}};
        for (int k = 1;; ++k) {
            const std::string key = k == 1 ? word : word + "(" + std::to_string(k) + ")";
            char* pron = ps_lookup_word(ps, key.c_str());
            if (!pron) break;
            std::istringstream in(pron);
            std::free(pron);
            std::vector<std::string> phones;
            for (std::string p; in >> p;) phones.push_back(p);
            if (!phones.empty()) w.variants.push_back(std::move(phones));
        }
        if (w.variants.empty() && std::find(missing.begin(), missing.end(), word) == missing.end())
            missing.push_back(word);
        out.push_back(std::move(w));
    }
    return out;
}

std::string phoneWord(ps_decoder_t* ps, const std::string& phone) {
    std::string word = kPhoneWordPrefix + lower(phone);
    if (char* known = ps_lookup_word(ps, word.c_str())) {
        std::free(known);
        return word;
    }
    // update = 0: no search is rebuilt now; the grammar set afterwards sees the new word.
    ps_add_word(ps, word.c_str(), phone.c_str(), 0);
    return word;
}

bool isPhoneWord(const std::string& word) { return word.rfind(kPhoneWordPrefix, 0) == 0; }

std::string phoneOfWord(const std::string& word) { return word.substr(std::string(kPhoneWordPrefix).size()); }

fsg_model_t* buildAlignmentGrammar(ps_decoder_t* ps, const std::vector<WordPronunciations>& words) {
    logmath_t* lmath = ps_get_logmath(ps);
    int states = int(words.size()) + 1;
    for (const auto& w : words)
        for (const auto& v : w.variants) states += int(v.size()) - 1;
    fsg_model_t* fsg = fsg_model_init("parley-align", lmath, 1.0f, states);
    fsg->start_state = 0;
    fsg->final_state = int(words.size());
    int next = int(words.size()) + 1;  // intermediate states inside multi-phone words
    for (std::size_t i = 0; i < words.size(); ++i) {
        // Pronunciation variants share the word's probability evenly, so none is favoured.
        const int32 enter = logmath_log(lmath, 1.0 / double(words[i].variants.size()));
        for (const auto& variant : words[i].variants) {
            int from = int(i);
            for (std::size_t k = 0; k < variant.size(); ++k) {
                const int to = k + 1 == variant.size() ? int(i) + 1 : next++;
                const int wid = fsg_model_word_add(fsg, phoneWord(ps, variant[k]).c_str());
                fsg_model_trans_add(fsg, from, to, k == 0 ? enter : 0, wid);
                from = to;
            }
        }
    }
    for (int s = 0; s <= int(words.size()); ++s) fsg_model_add_silence(fsg, "<sil>", s, float(kSilenceProbability));
    return fsg;
}

std::vector<int> assignPhonesToWords(const std::vector<std::string>& phones,
                                     const std::vector<WordPronunciations>& words) {
    // Depth-first over (word, position) with a memo of dead ends: variants of different lengths
    // can make a greedy match fail where another choice succeeds.
    std::vector<std::vector<char>> dead(words.size() + 1, std::vector<char>(phones.size() + 1, 0));
    std::vector<int> owner(phones.size(), -1);
    std::function<bool(std::size_t, std::size_t)> match = [&](std::size_t w, std::size_t pos) -> bool {
        if (w == words.size()) return pos == phones.size();
        if (dead[w][pos]) return false;
        for (const auto& variant : words[w].variants) {
            if (pos + variant.size() > phones.size()) continue;
            bool same = true;
            for (std::size_t k = 0; k < variant.size() && same; ++k) same = phones[pos + k] == lower(variant[k]);
            if (!same) continue;
            if (match(w + 1, pos + variant.size())) {
                for (std::size_t k = 0; k < variant.size(); ++k) owner[pos + k] = int(w);
                return true;
            }
        }
        dead[w][pos] = 1;
        return false;
    };
    if (!match(0, 0)) return {};
    return owner;
}

}  // namespace parley::speech::detail
