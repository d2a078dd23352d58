// PhoneAligner on a committed LibriVox recording (tests/data/speech) and on bad input: the word
// order, monotonic phone boundaries inside the audio, where known words are, and a typed
// SpeechError for silence, a wrong transcript, unknown words and an unsupported language.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "parley/base/Audio.h"
#include "parley/speech/AcousticModels.h"
#include "parley/speech/PhoneAligner.h"
#include "parley/speech/PhoneClass.h"

using namespace parley;
using namespace parley::speech;

namespace {

const std::string kWav = std::string(PARLEY_TEST_DATA_DIR) + "/speech/librivox-0930.wav";

std::string transcript() {
    std::ifstream in(std::string(PARLEY_TEST_DATA_DIR) + "/speech/librivox-0930.txt");
    std::string text;
    std::getline(in, text);
    return text;
}

const AudioClip& recording() {
    static const AudioClip clip = loadAudio(kWav);
    return clip;
}

const WordSpan& word(const PhoneAlignment& a, const std::string& w) {
    for (const auto& s : a.words)
        if (s.word == w) return s;
    throw std::runtime_error("no word " + w);
}

SpeechError::Reason reasonOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const SpeechError& e) {
        return e.reason();
    }
    ADD_FAILURE() << "no SpeechError thrown";
    return SpeechError::Reason::DecoderFailure;
}

void expectWellFormed(const PhoneAlignment& a) {
    ASSERT_FALSE(a.phones.empty());
    EXPECT_NEAR(a.duration, recording().mono16k.size() / 16000.0, 1e-9);
    double previousEnd = 0;
    for (const auto& p : a.phones) {
        EXPECT_GE(p.start, previousEnd - 1e-9) << p.phone;  // in order, no overlap
        EXPECT_GT(p.end, p.start) << p.phone;
        EXPECT_LE(p.end, a.duration + 1e-9) << p.phone;
        previousEnd = p.end;
    }
}

}  // namespace

TEST(PhoneAligner, EnglishIsSupportedByTheInstalledModel) {
    const auto languages = supportedLanguages();
    EXPECT_NE(std::find(languages.begin(), languages.end(), "en"), languages.end());
    EXPECT_EQ(acousticModelFor("en").name, "en-us");
    EXPECT_FALSE(acousticModelFor("en-us").phoneLm.empty());
}

TEST(PhoneAligner, AlignsTheRecordingWordByWordInOrder) {
    PhoneAligner aligner("en");
    const PhoneAlignment a = aligner.align(recording().mono16k, transcript(), kWav);
    EXPECT_TRUE(a.forced);
    expectWellFormed(a);
    const std::vector<std::string> expected = {"he", "might", "even", "have", "been", "made", "amiable", "himself"};
    ASSERT_EQ(a.words.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(a.words[i].word, expected[i]);
        if (i) {
            EXPECT_GE(a.words[i].start, a.words[i - 1].end - 1e-9);
        }
    }
    EXPECT_GE(a.scorePerSpeechFrame, kMinAlignmentScore);
    // Where an independent search puts these words: PocketSphinx's large-vocabulary recogniser
    // (en-us.lm.bin, no transcript) hears "he" from 0.21 s, "made" from 1.33 s, "amiable" up to
    // 2.27 s and "himself" up to 2.94 s, and the waveform's energy rises at 0.22-0.29 s and falls
    // at 2.9 s. Boundaries within 60 ms (two animation frames) of those.
    EXPECT_EQ(a.phones.front().phone, "sil");
    EXPECT_NEAR(word(a, "he").start, 0.22, 0.06);
    EXPECT_NEAR(word(a, "made").start, 1.31, 0.06);
    EXPECT_NEAR(word(a, "amiable").end, 2.26, 0.06);
    EXPECT_NEAR(word(a, "himself").end, 2.94, 0.06);
}

TEST(PhoneAligner, SilenceBeforeTheSpeechShiftsEveryWordByItsLength) {
    // PocketSphinx's voice-activity detector, when it is left on, drops silent frames before
    // decoding and so moved every word of a padded recording earlier by the silence removed.
    const std::vector<float>& speech = recording().mono16k;
    std::mt19937 rng(5);
    std::normal_distribution<float> floor(0.f, 0.001f);  // a -60 dBFS noise floor
    for (bool digital : {true, false}) {
        std::vector<float> padded(16000, 0.f);
        if (!digital)
            for (float& x : padded) x = floor(rng);
        padded.insert(padded.end(), speech.begin(), speech.end());
        padded.resize(padded.size() + 8000, 0.f);
        PhoneAligner aligner;
        const PhoneAlignment plain = aligner.align(speech, transcript(), kWav);
        const PhoneAlignment a = aligner.align(padded, transcript(), kWav);
        ASSERT_EQ(a.words.size(), plain.words.size());
        for (std::size_t i = 0; i < a.words.size(); ++i) {
            // Within 0.1 s (three animation frames; the bug moved them by 0.7 s).
            EXPECT_NEAR(a.words[i].start, plain.words[i].start + 1.0, 0.1)
                << a.words[i].word << (digital ? " (digital silence)" : " (noise floor)");
            EXPECT_NEAR(a.words[i].end, plain.words[i].end + 1.0, 0.1) << a.words[i].word;
        }
        EXPECT_EQ(a.phones.back().phone, "sil");
        EXPECT_NEAR(a.phones.back().end, padded.size() / 16000.0, 0.02);  // to the last whole 10 ms frame
    }
}

TEST(PhoneAligner, BilabialsFallInsideTheirWords) {
    PhoneAligner aligner;
    const PhoneAlignment a = aligner.align(recording().mono16k, transcript(), kWav);
    int bilabials = 0;
    for (const auto& p : a.phones) {
        if (phoneClassOf(p.phone) != PhoneClass::Bilabial) continue;
        ++bilabials;
        bool inside = false;
        for (const auto& w : a.words) inside = inside || (p.start >= w.start - 1e-9 && p.end <= w.end + 1e-9);
        EXPECT_TRUE(inside) << p.phone << " at " << p.start;
    }
    // m in might, b in been, m in made, m and b in amiable, m in himself.
    EXPECT_EQ(bilabials, 6);
}

TEST(PhoneAligner, DecodesPhonesWithoutATranscript) {
    PhoneAligner aligner;
    const PhoneAlignment a = aligner.decode(recording().mono16k, kWav);
    EXPECT_FALSE(a.forced);
    EXPECT_TRUE(a.words.empty());
    expectWellFormed(a);
    std::size_t speech = 0;
    for (const auto& p : a.phones) speech += p.phone != "sil";
    EXPECT_GE(speech, 20u);
    EXPECT_EQ(a.phones.front().phone, "sil");
}

TEST(PhoneAligner, ReadsSphinxTranscriptionLines) {
    EXPECT_EQ(PhoneAligner::transcriptWords("<s> He was NOT, an ill-disposed man </s> (clip-0880)"),
              (std::vector<std::string>{"he", "was", "not", "an", "ill", "disposed", "man"}));
    EXPECT_EQ(PhoneAligner::transcriptWords("'Don't,' she said."), (std::vector<std::string>{"don't", "she", "said"}));
}

TEST(PhoneAligner, WrongTranscriptIsAMismatch) {
    PhoneAligner aligner;
    EXPECT_EQ(reasonOf([&] { aligner.align(recording().mono16k, "the cat sat on the mat", kWav); }),
              SpeechError::Reason::TranscriptMismatch);
    EXPECT_EQ(reasonOf([&] {
                  aligner.align(recording().mono16k, "the quick brown fox jumps over the lazy dog again", kWav);
              }),
              SpeechError::Reason::TranscriptMismatch);
    // A transcript far longer than what was said cannot fit either.
    EXPECT_EQ(reasonOf([&] {
                  aligner.align(recording().mono16k,
                                transcript() + " " + transcript() + " " + transcript() + " " + transcript(), kWav);
              }),
              SpeechError::Reason::TranscriptMismatch);
}

TEST(PhoneAligner, SilenceHasNoSpeech) {
    PhoneAligner aligner;
    const std::vector<float> silence(32000, 0.f);
    EXPECT_EQ(reasonOf([&] { aligner.align(silence, transcript()); }), SpeechError::Reason::NoSpeech);
    EXPECT_EQ(reasonOf([&] { aligner.decode(silence); }), SpeechError::Reason::NoSpeech);
    // A faint noise floor (-66 dBFS RMS) is no speech either.
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0.f, 0.0005f);
    std::vector<float> floor(32000);
    for (float& s : floor) s = noise(rng);
    EXPECT_EQ(reasonOf([&] { aligner.align(floor, transcript()); }), SpeechError::Reason::NoSpeech);
}

TEST(PhoneAligner, UnknownWordsAreNamed) {
    PhoneAligner aligner;
    try {
        aligner.align(recording().mono16k, "he might even have been made flurbishable himself zorptang", kWav);
        FAIL() << "no error";
    } catch (const SpeechError& e) {
        EXPECT_EQ(e.reason(), SpeechError::Reason::UnknownWords);
        EXPECT_NE(std::string(e.what()).find("flurbishable, zorptang"), std::string::npos) << e.what();
    }
}

TEST(PhoneAligner, UnsupportedLanguageSaysWhatIsInstalled) {
    try {
        PhoneAligner aligner("xx");
        FAIL() << "no error";
    } catch (const SpeechError& e) {
        EXPECT_EQ(e.reason(), SpeechError::Reason::UnsupportedLanguage);
        EXPECT_NE(std::string(e.what()).find("'xx'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("en (en-us)"), std::string::npos) << e.what();
    }
}
