#include "parley/synth/ArpabetPhones.h"

#include <cctype>
#include <map>

namespace parley::synth {

std::string arpabetToIpa(const std::string& phone) {
    // The IPA espeak-ng's "en" voice prints for the same sounds, so a flite clip's phoneme list
    // reads like an espeak-ng one (diphthongs as two symbols, long vowels with ː).
    static const std::map<std::string, std::string> table{
        {"pau", "_"}, {"h#", "_"},  {"sil", "_"}, {"aa", "ɑː"}, {"ae", "æ"},  {"ah", "ʌ"},  {"ao", "ɔː"},
        {"aw", "aʊ"}, {"ax", "ə"},  {"axr", "ɚ"}, {"ay", "aɪ"}, {"eh", "ɛ"},  {"er", "ɜː"}, {"ey", "eɪ"},
        {"ih", "ɪ"},  {"ix", "ɪ"},  {"iy", "iː"}, {"ow", "oʊ"}, {"oy", "ɔɪ"}, {"uh", "ʊ"},  {"uw", "uː"},
        {"b", "b"},   {"ch", "tʃ"}, {"d", "d"},   {"dh", "ð"},  {"dx", "ɾ"},  {"f", "f"},   {"g", "ɡ"},
        {"hh", "h"},  {"jh", "dʒ"}, {"k", "k"},   {"l", "l"},   {"el", "əl"}, {"m", "m"},   {"em", "əm"},
        {"n", "n"},   {"en", "ən"}, {"ng", "ŋ"},  {"p", "p"},   {"r", "ɹ"},   {"s", "s"},   {"sh", "ʃ"},
        {"t", "t"},   {"th", "θ"},  {"v", "v"},   {"w", "w"},   {"y", "j"},   {"z", "z"},   {"zh", "ʒ"}};
    std::string key;
    for (char c : phone)
        if (!std::isdigit(static_cast<unsigned char>(c)))
            key.push_back(char(std::tolower(static_cast<unsigned char>(c))));
    const auto it = table.find(key);
    return it == table.end() ? phone : it->second;
}

}  // namespace parley::synth
