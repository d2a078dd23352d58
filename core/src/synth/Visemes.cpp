#include "parley/synth/Visemes.h"

#include <cstdint>

namespace parley::synth {

namespace {

std::vector<char32_t> codePoints(const std::string& s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = s[i];
        char32_t cp;
        int len;
        if (c < 0x80) cp = c, len = 1;
        else if ((c >> 5) == 6) cp = c & 0x1F, len = 2;
        else if ((c >> 4) == 14) cp = c & 0x0F, len = 3;
        else cp = c & 0x07, len = 4;
        for (int k = 1; k < len && i + k < s.size(); ++k) cp = (cp << 6) | (s[i + k] & 0x3F);
        i += len;
        out.push_back(cp);
    }
    return out;
}

bool isModifier(char32_t c) {
    return c == U'ː' || c == U'ˑ' || c == U'ʰ' || c == U'ʲ' || c == U'ʷ' || c == U'ˠ' || c == U'ˤ' || c == U'\'' ||
           c == U'ˈ' || c == U'ˌ' || c == U'-' || c == U'#' || c == U'^' || (c >= 0x0300 && c <= 0x036F);
}

// Targets: jaw, round, stretch, press, tuck, upper-lip raise. Dominances in the same order.
Viseme make(const char* name, std::array<double, kMouthChannels> t, std::array<double, kMouthChannels> d) {
    return Viseme{name, t, d};
}

Viseme vowel(const char* name, double jaw, double round, double stretch, double raise = 0.0) {
    return make(name, {jaw, round, stretch, 0, 0, raise}, {0.8, round > 0.3 ? 0.9 : 0.5, 0.6, 0.25, 0.25, 0.3});
}

Viseme rest() { return make("rest", {0, 0, 0, 0, 0, 0}, {0.8, 0.4, 0.4, 0.2, 0.5, 0.5}); }

// clang-format off
Viseme visemeOf(char32_t c) {
    switch (c) {
        case U'p': case U'b': case U'm': case U'ɓ': case U'ʙ':
            return make("bilabial", {0.08, 0, 0, 1, 0, 0}, {0.45, 0.05, 0.05, 1.0, 0.6, 0.4});
        case U'ɸ': case U'β':
            return make("bilabial-fricative", {0.1, 0.3, 0, 0.6, 0, 0}, {0.45, 0.4, 0.1, 0.8, 0.6, 0.4});
        case U'f': case U'v': case U'ɱ':
            return make("labiodental", {0.18, 0, 0, 0, 1, 0.35}, {0.5, 0.1, 0.1, 0.8, 1.0, 0.6});
        case U'ʋ':
            return make("labiodental", {0.2, 0.1, 0, 0, 0.5, 0.2}, {0.4, 0.2, 0.1, 0.6, 0.7, 0.4});
        case U'w': case U'ɥ': case U'ʍ':
            return make("rounded-glide", {0.15, 0.95, 0, 0, 0, 0}, {0.5, 1.0, 0.6, 0.4, 0.3, 0.3});
        case U'ʃ': case U'ʒ': case U'ɕ': case U'ʑ': case U'ʂ': case U'ʐ':
            return make("postalveolar", {0.15, 0.55, 0, 0, 0, 0.1}, {0.4, 0.7, 0.3, 0.4, 0.3, 0.3});
        case U'θ': case U'ð':
            return make("dental", {0.15, 0, 0.1, 0, 0, 0.05}, {0.4, 0.1, 0.2, 0.4, 0.3, 0.2});
        case U'j': case U'ʎ': case U'ɲ': case U'ç': case U'ʝ':
            return make("palatal", {0.15, 0, 0.5, 0, 0, 0}, {0.35, 0.1, 0.5, 0.3, 0.3, 0.2});
        case U'k': case U'g': case U'ɡ': case U'ŋ': case U'x': case U'ɣ': case U'χ': case U'ʁ': case U'q':
        case U'h': case U'ɦ': case U'ʔ': case U'ħ': case U'ʕ': case U'ɴ': case U'ɢ':
            return make("velar", {0.3, 0, 0, 0, 0, 0}, {0.3, 0.05, 0.05, 0.25, 0.2, 0.1});
        case U't': case U'd': case U'n': case U'l': case U's': case U'z': case U'r': case U'ɹ': case U'ɾ':
        case U'ɽ': case U'ɻ': case U'ɬ': case U'ɮ': case U'ʈ': case U'ɖ': case U'ɳ': case U'ɭ': case U'ʀ':
        case U'c': case U'ɟ': case U'ɫ':
            return make("alveolar", {0.18, 0, 0.05, 0, 0, 0}, {0.35, 0.05, 0.1, 0.3, 0.3, 0.1});
        case U'a': case U'ä': return vowel("open-vowel", 0.85, 0, 0.15, 0.15);
        case U'ɑ': return vowel("open-vowel", 0.8, 0.05, 0.05, 0.12);
        case U'æ': return vowel("open-vowel", 0.75, 0, 0.4, 0.15);
        case U'ɐ': case U'ʌ': return vowel("mid-vowel", 0.6, 0, 0.1, 0.08);
        case U'ɛ': return vowel("mid-vowel", 0.55, 0, 0.35, 0.05);
        case U'e': return vowel("mid-vowel", 0.4, 0, 0.55);
        case U'ə': case U'ɜ': case U'ɘ': case U'ɚ': case U'ɝ': return vowel("mid-vowel", 0.4, 0, 0.1);
        case U'ɤ': return vowel("mid-vowel", 0.4, 0, 0.2);
        case U'ɪ': case U'ɨ': return vowel("close-vowel", 0.28, 0, 0.55);
        case U'i': return vowel("close-vowel", 0.2, 0, 0.85);
        case U'ɯ': return vowel("close-vowel", 0.22, 0, 0.4);
        case U'u': return vowel("rounded-vowel", 0.22, 1.0, 0);
        case U'ʉ': return vowel("rounded-vowel", 0.22, 0.9, 0);
        case U'ʊ': return vowel("rounded-vowel", 0.3, 0.7, 0);
        case U'o': return vowel("rounded-vowel", 0.4, 0.85, 0);
        case U'ɔ': return vowel("rounded-vowel", 0.6, 0.6, 0);
        case U'ɒ': return vowel("rounded-vowel", 0.7, 0.45, 0);
        case U'y': return vowel("rounded-vowel", 0.2, 0.95, 0);
        case U'ʏ': return vowel("rounded-vowel", 0.26, 0.7, 0);
        case U'ø': return vowel("rounded-vowel", 0.35, 0.85, 0);
        case U'ɵ': return vowel("rounded-vowel", 0.35, 0.6, 0);
        case U'œ': case U'ɞ': return vowel("rounded-vowel", 0.5, 0.6, 0);
        case U'ɶ': return vowel("rounded-vowel", 0.7, 0.4, 0);
        default: return make("other", {0.2, 0, 0, 0, 0, 0}, {0.2, 0.05, 0.05, 0.2, 0.2, 0.1});
    }
}
// clang-format on

}  // namespace

std::vector<VisemePart> visemesOf(const std::string& ipa) {
    std::vector<char32_t> parts;
    for (char32_t c : codePoints(ipa))
        if (!isModifier(c)) parts.push_back(c);
    if (parts.empty() || ipa == "_") return {{rest(), 1.0}};
    // Affricates ("tʃ", "ts", "dʒ") look like their fricative; everything else splits evenly,
    // a diphthong's first part a little longer.
    if (parts.size() == 2 && (parts[0] == U't' || parts[0] == U'd') &&
        (parts[1] == U'ʃ' || parts[1] == U'ʒ' || parts[1] == U's' || parts[1] == U'z' || parts[1] == U'ɕ' ||
         parts[1] == U'ʑ'))
        return {{visemeOf(parts[1]), 1.0}};
    std::vector<VisemePart> out;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const double share = parts.size() == 2 ? (i == 0 ? 0.55 : 0.45) : 1.0 / parts.size();
        out.push_back({visemeOf(parts[i]), share});
    }
    return out;
}

bool isBilabialStop(const std::string& ipa) {
    for (char32_t c : codePoints(ipa)) {
        if (isModifier(c)) continue;
        return c == U'p' || c == U'b' || c == U'm' || c == U'ɓ';
    }
    return false;
}

}  // namespace parley::synth
