// ARPAbet and espeak-ng IPA land in the same classes, and the corpus' stored phoneme timings
// read back as ARPAbet spans in seconds.
#include <gtest/gtest.h>

#include <fstream>

#include "ScratchDir.h"
#include "parley/base/Error.h"
#include "parley/speech/CorpusPhones.h"
#include "parley/speech/PhoneClass.h"

using namespace parley;
using namespace parley::speech;

namespace {

std::string arpabet(const std::string& ipa) {
    std::string out;
    for (const auto& p : arpabetOfIpa(ipa)) out += (out.empty() ? "" : " ") + p.phone;
    return out;
}

}  // namespace

TEST(PhoneClass, ArpabetClasses) {
    for (const char* p : {"p", "b", "m"}) EXPECT_EQ(phoneClassOf(p), PhoneClass::Bilabial) << p;
    for (const char* p : {"f", "v"}) EXPECT_EQ(phoneClassOf(p), PhoneClass::Labiodental) << p;
    for (const char* p : {"uw", "w", "ow"}) EXPECT_EQ(phoneClassOf(p), PhoneClass::Rounded) << p;
    for (const char* p : {"aa", "ae", "ao", "aw", "ay"}) EXPECT_EQ(phoneClassOf(p), PhoneClass::OpenVowel) << p;
    for (const char* p : {"t", "iy", "uh", "sh", "ah"}) EXPECT_EQ(phoneClassOf(p), PhoneClass::Other) << p;
    EXPECT_EQ(phoneClassOf("sil"), PhoneClass::Silence);
}

TEST(PhoneClass, EspeakIpaMapsToArpabet) {
    EXPECT_EQ(arpabet("p"), "p");
    EXPECT_EQ(arpabet("_"), "sil");
    EXPECT_EQ(arpabet("aɪ"), "ay");
    EXPECT_EQ(arpabet("əʊ"), "ow");
    EXPECT_EQ(arpabet("uː"), "uw");
    EXPECT_EQ(arpabet("ɑː"), "aa");
    EXPECT_EQ(arpabet("ɜː"), "er");
    EXPECT_EQ(arpabet("dʒ"), "jh");
    EXPECT_EQ(arpabet("ɡ"), "g");
    EXPECT_EQ(arpabet("ˈæ"), "ae");
    EXPECT_EQ(arpabet("aɪə"), "ay ah");
    EXPECT_EQ(arpabet("əl"), "ah l");  // split as the synthetic face animates it
    const auto parts = arpabetOfIpa("əl");
    EXPECT_DOUBLE_EQ(parts[0].share + parts[1].share, 1.0);
}

TEST(CorpusPhones, ReadsStoredTimingsAsArpabetSeconds) {
    test::ScratchDir dir("corpus-phones");
    std::ofstream(dir.file("parley-corpus.json")) << R"({"sampleRate": 1000, "clips": [
        {"subject": "Speaker01", "sentence": "sentence01", "text": "my bow",
         "phonemes": [{"phoneme": "m", "startSample": 100, "endSample": 200},
                      {"phoneme": "aɪ", "startSample": 200, "endSample": 400},
                      {"phoneme": "_", "startSample": 400, "endSample": 450},
                      {"phoneme": "b", "startSample": 450, "endSample": 500},
                      {"phoneme": "aɪə", "startSample": 500, "endSample": 700}]}]})";
    const auto clips = readCorpusPhones(dir.path().string());
    ASSERT_EQ(clips.count("Speaker01_sentence01"), 1u);
    const auto& c = clips.at("Speaker01_sentence01");
    EXPECT_EQ(c.text, "my bow");
    ASSERT_EQ(c.phones.size(), 6u);
    EXPECT_EQ(c.phones[0].phone, "m");
    EXPECT_DOUBLE_EQ(c.phones[0].start, 0.1);
    EXPECT_DOUBLE_EQ(c.phones[1].end, 0.4);
    EXPECT_EQ(c.phones[2].phone, "sil");
    EXPECT_EQ(c.phones[4].phone, "ay");
    EXPECT_NEAR(c.phones[4].end, 0.5 + 0.65 * 0.2, 1e-12);
    EXPECT_EQ(c.phones[5].phone, "ah");
}

TEST(CorpusPhones, MissingManifestOrTimingsIsAnError) {
    test::ScratchDir dir("corpus-phones");
    EXPECT_THROW(readCorpusPhones(dir.path().string()), Error);
    std::ofstream(dir.file("parley-corpus.json"))
        << R"({"sampleRate": 1000, "clips": [{"subject": "A", "sentence": "s1"}]})";
    EXPECT_THROW(readCorpusPhones(dir.path().string()), Error);
}
