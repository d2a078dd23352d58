// flite as the corpus' second speech engine: its phones map onto the IPA the visemes know, its
// segment timings lie inside its audio, a corpus made with both engines records which engine
// and voice spoke each clip, and the lips close on flite's /p b m/ as they do on espeak-ng's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "LipGap.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/Npy.h"
#include "parley/synth/ArpabetPhones.h"
#include "parley/synth/CorpusGenerator.h"
#include "parley/synth/Flite.h"
#include "parley/synth/ProceduralHead.h"
#include "parley/synth/Visemes.h"

using namespace parley;
using namespace parley::synth;
namespace fs = std::filesystem;

namespace {

fs::path tempRoot() { return fs::path(PARLEY_BINARY_DIR) / "test-tmp" / ("synth-flite-" + std::to_string(::getpid())); }

}  // namespace

TEST(FlitePhones, ArpabetMapsToTheIpaOfTheVisemeTable) {
    EXPECT_EQ(arpabetToIpa("pau"), "_");
    EXPECT_EQ(arpabetToIpa("aa1"), "ɑː");
    EXPECT_EQ(arpabetToIpa("ay"), "aɪ");
    EXPECT_EQ(arpabetToIpa("ch"), "tʃ");
    for (const char* p : {"p", "b", "m"}) EXPECT_TRUE(isBilabialStop(arpabetToIpa(p))) << p;
    for (const char* p : {"f", "v", "t", "aa", "uw"}) EXPECT_FALSE(isBilabialStop(arpabetToIpa(p))) << p;
    EXPECT_EQ(visemesOf(arpabetToIpa("f")).front().viseme.name, "labiodental");
    EXPECT_EQ(visemesOf(arpabetToIpa("uw")).front().viseme.name, "rounded-vowel");
    EXPECT_EQ(visemesOf(arpabetToIpa("aa")).front().viseme.name, "open-vowel");
    EXPECT_EQ(visemesOf(arpabetToIpa("pau")).front().viseme.name, "rest");
}

TEST(FliteEngineTest, EveryVoiceSpeaksWithTimingsInsideTheAudioAndRepeatsItself) {
    FliteEngine& flite = FliteEngine::instance();
    ASSERT_EQ(FliteEngine::voiceNames().size(), 4u);
    for (const std::string& voice : FliteEngine::voiceNames()) {
        ASSERT_TRUE(flite.hasVoice(voice));
        const Utterance u = flite.speak("Bob may pay a big bill.", voice, 1.0, 22050);
        EXPECT_EQ(u.sampleRate, 22050);
        ASSERT_GT(u.samples.size(), 22050u / 2) << voice;
        ASSERT_GE(u.phonemes.size(), 10u) << voice;
        int bilabials = 0;
        long previous = 0;
        for (const PhonemeEvent& e : u.phonemes) {
            EXPECT_GE(e.start, previous) << voice;
            EXPECT_GT(e.end, e.start) << voice;
            EXPECT_LE(e.end, long(u.samples.size())) << voice;
            previous = e.end;
            bilabials += isBilabialStop(e.phoneme);
        }
        EXPECT_EQ(bilabials, 6) << voice;  // b, m, p, b, b, b
        const Utterance again = flite.speak("Bob may pay a big bill.", voice, 1.0, 22050);
        EXPECT_EQ(again.samples, u.samples) << voice;
        // A slower speaker: duration_stretch lengthens the utterance.
        EXPECT_GT(flite.speak("Bob may pay a big bill.", voice, 1.3, 22050).samples.size(), u.samples.size() * 11 / 10)
            << voice;
    }
    EXPECT_THROW(flite.speak("hello", "cmu_us_nobody", 1.0, 22050), Error);
}

TEST(FliteCorpus, RecordsEngineAndVoiceAndClosesTheLipsOnBilabials) {
    fs::remove_all(tempRoot());
    CorpusOptions o;
    o.outDir = (tempRoot() / "corpus").string();
    o.speakers = 3;
    o.sentences = 2;
    o.seed = 3;
    o.engines = {"flite", "espeak"};
    generateCorpus(o);
    std::ifstream in(fs::path(o.outDir) / "parley-corpus.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["engines"], nlohmann::json::array({"flite", "espeak-ng"}));
    ASSERT_EQ(j["speakers"].size(), 3u);
    EXPECT_EQ(j["speakers"][0]["engine"], "flite");
    EXPECT_EQ(j["speakers"][0]["voice"]["name"], "cmu_us_slt");
    EXPECT_EQ(j["speakers"][1]["engine"], "espeak-ng");
    EXPECT_EQ(j["speakers"][2]["voice"]["name"], "cmu_us_rms");

    const HeadModel head = buildHead();
    int fliteBilabials = 0;
    for (const auto& clip : j["clips"]) {
        const std::string stem = clip["subject"].get<std::string>() + "_" + clip["sentence"].get<std::string>();
        ASSERT_TRUE(clip.contains("engine") && clip.contains("voice")) << stem;
        if (clip["engine"] != "flite") continue;
        EXPECT_EQ(clip["voice"].get<std::string>().rfind("cmu_us_", 0), 0u) << stem;
        const long samples = clip["samples"].get<long>();
        const AudioInfo audio = probeAudio((fs::path(o.outDir) / "wav" / (stem + ".wav")).string());
        EXPECT_EQ(audio.sampleRate, 22050);
        EXPECT_EQ(audio.frames, samples);
        const VertexSequence seq =
            readSequenceNpy((fs::path(o.outDir) / "vertices_npy" / (stem + ".npy")).string(), 30.0);
        const std::vector<double> gap = test::lipGaps(seq, head);
        EXPECT_GT(*std::max_element(gap.begin(), gap.end()), 0.006) << stem;  // the mouth opens in between
        for (const auto& ph : clip["phonemes"]) {
            const long start = ph["startSample"].get<long>(), end = ph["endSample"].get<long>();
            EXPECT_GE(start, 0);
            EXPECT_LE(end, samples) << stem;
            if (!isBilabialStop(ph["phoneme"].get<std::string>())) continue;
            ++fliteBilabials;
            const long first = std::max(0L, long(std::floor(start / 22050.0 * 30)) - 2);
            const long last = std::min(long(seq.frames) - 1, long(std::ceil(end / 22050.0 * 30)) + 2);
            double closest = 1e9;
            for (long f = first; f <= last; ++f) closest = std::min(closest, gap[std::size_t(f)]);
            EXPECT_LT(closest, 0.0005) << stem << " " << ph["phoneme"] << " at " << ph["startTime"] << " s";
        }
    }
    EXPECT_GE(fliteBilabials, 4);
    // Regenerated, flite's clips are byte-identical (its vocoder noise is seeded per sentence).
    CorpusOptions again = o;
    again.outDir = (tempRoot() / "again").string();
    generateCorpus(again);
    auto slurp = [](const fs::path& p) {
        std::ifstream f(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    for (const char* stem : {"Speaker01_sentence01", "Speaker03_sentence02"})
        EXPECT_EQ(slurp(fs::path(o.outDir) / "wav" / (std::string(stem) + ".wav")),
                  slurp(fs::path(again.outDir) / "wav" / (std::string(stem) + ".wav")))
            << stem;
    o.engines = {"mbrola"};
    EXPECT_THROW(generateCorpus(o), Error);
    fs::remove_all(tempRoot());
}
