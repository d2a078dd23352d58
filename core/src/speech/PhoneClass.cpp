#include "parley/speech/PhoneClass.h"

#include <map>

namespace parley::speech {

namespace {

std::vector<char32_t> codePoints(const std::string& s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        char32_t cp;
        int len;
        if (c < 0x80) cp = c, len = 1;
        else if ((c >> 5) == 6) cp = c & 0x1F, len = 2;
        else if ((c >> 4) == 14) cp = c & 0x0F, len = 3;
        else cp = c & 0x07, len = 4;
        for (int k = 1; k < len && i + k < s.size(); ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        i += len;
        out.push_back(cp);
    }
    return out;
}

// Length, stress, secondary articulation and syllabicity marks: they change no phone class.
bool isModifier(char32_t c) {
    return c == U'ː' || c == U'ˑ' || c == U'ʰ' || c == U'ʲ' || c == U'ʷ' || c == U'ˠ' || c == U'ˤ' || c == U'\'' ||
           c == U'ˈ' || c == U'ˌ' || c == U'-' || c == U'#' || c == U'^' || c == U',' || (c >= 0x0300 && c <= 0x036F);
}

// Multi-letter phonemes English treats as one phone (or, for triphthongs, a diphthong and a schwa).
// clang-format off
const std::map<std::u32string, std::vector<ArpabetPart>>& wholePhonemes() {
    static const std::map<std::u32string, std::vector<ArpabetPart>> table = {
        {U"aɪ", {{"ay", 1}}}, {U"ɑɪ", {{"ay", 1}}}, {U"aʊ", {{"aw", 1}}}, {U"ɑʊ", {{"aw", 1}}},
        {U"eɪ", {{"ey", 1}}}, {U"oʊ", {{"ow", 1}}}, {U"əʊ", {{"ow", 1}}}, {U"ɔɪ", {{"oy", 1}}},
        {U"tʃ", {{"ch", 1}}}, {U"dʒ", {{"jh", 1}}}, {U"ɪə", {{"ih", 1}}}, {U"iə", {{"ih", 1}}},
        {U"eə", {{"eh", 1}}}, {U"ɛə", {{"eh", 1}}}, {U"ʊə", {{"uh", 1}}},
        {U"aɪə", {{"ay", 0.65}, {"ah", 0.35}}}, {U"aʊə", {{"aw", 0.65}, {"ah", 0.35}}}};
    return table;
}
// clang-format on

// clang-format off
const char* arpabetOfLetter(char32_t c) {
    switch (c) {
        case U'p': return "p";
        case U'b': case U'ɓ': case U'β': return "b";
        case U'm': return "m";
        case U'f': case U'ɸ': return "f";
        case U'v': case U'ʋ': case U'ɱ': return "v";
        case U'w': case U'ʍ': case U'ɥ': return "w";
        case U'θ': return "th";
        case U'ð': return "dh";
        case U't': case U'ʈ': case U'ɾ': case U'ʔ': case U'c': return "t";
        case U'd': case U'ɖ': case U'ɟ': return "d";
        case U'n': case U'ɳ': case U'ɲ': case U'ɴ': return "n";
        case U'ŋ': return "ng";
        case U's': case U'ɕ': case U'ʂ': return "s";
        case U'z': case U'ʑ': case U'ʐ': return "z";
        case U'ʃ': return "sh";
        case U'ʒ': return "zh";
        case U'l': case U'ɫ': case U'ɭ': case U'ʎ': case U'ɬ': case U'ɮ': return "l";
        case U'r': case U'ɹ': case U'ɻ': case U'ʁ': case U'ʀ': case U'ɽ': return "r";
        case U'j': case U'ç': case U'ʝ': return "y";
        case U'k': case U'x': case U'q': case U'χ': return "k";
        case U'g': case U'ɡ': case U'ɣ': case U'ɢ': return "g";
        case U'h': case U'ɦ': case U'ħ': case U'ʕ': return "hh";
        case U'a': case U'æ': case U'ä': case U'ɶ': return "ae";
        case U'ɑ': case U'ɒ': return "aa";
        case U'ɐ': case U'ʌ': case U'ə': case U'ɘ': case U'ɵ': return "ah";
        case U'ɜ': case U'ɚ': case U'ɝ': return "er";
        case U'ɛ': case U'e': case U'œ': case U'ɞ': return "eh";
        case U'ɪ': case U'ɨ': case U'ᵻ': case U'ʏ': return "ih";
        case U'i': case U'y': case U'ɯ': return "iy";
        case U'ʊ': return "uh";
        case U'u': case U'ʉ': return "uw";
        case U'o': case U'ø': return "ow";
        case U'ɔ': case U'ɤ': return "ao";
        default: return "spn";
    }
}
// clang-format on

}  // namespace

PhoneClass phoneClassOf(const std::string& arpabet) {
    const std::string& p = arpabet;
    if (p == "sil" || p.empty()) return PhoneClass::Silence;
    if (p == "p" || p == "b" || p == "m") return PhoneClass::Bilabial;
    if (p == "f" || p == "v") return PhoneClass::Labiodental;
    if (p == "uw" || p == "w" || p == "ow") return PhoneClass::Rounded;
    if (p == "aa" || p == "ae" || p == "ao" || p == "aw" || p == "ay") return PhoneClass::OpenVowel;
    return PhoneClass::Other;
}

const char* phoneClassName(PhoneClass c) {
    switch (c) {
        case PhoneClass::Silence: return "silence";
        case PhoneClass::Bilabial: return "bilabial";
        case PhoneClass::Labiodental: return "labiodental";
        case PhoneClass::Rounded: return "rounded";
        case PhoneClass::OpenVowel: return "open-vowel";
        case PhoneClass::Other: break;
    }
    return "other";
}

std::vector<ArpabetPart> arpabetOfIpa(const std::string& ipa) {
    std::u32string letters;
    for (char32_t c : codePoints(ipa))
        if (!isModifier(c)) letters.push_back(c);
    if (ipa == "_" || letters.empty() || letters == U"_") return {{"sil", 1.0}};
    const auto& whole = wholePhonemes();
    if (const auto it = whole.find(letters); it != whole.end()) return it->second;
    std::vector<ArpabetPart> out;
    // Shares as synth::visemesOf() gives them: a two-part phoneme's first part a little longer.
    for (std::size_t i = 0; i < letters.size(); ++i) {
        const double share = letters.size() == 2 ? (i == 0 ? 0.55 : 0.45) : 1.0 / double(letters.size());
        out.push_back({arpabetOfLetter(letters[i]), share});
    }
    return out;
}

}  // namespace parley::speech
