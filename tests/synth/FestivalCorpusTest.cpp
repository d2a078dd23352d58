// Festival as the corpus' third speech engine: its segment files parse (and bad ones are named
// errors), every installed voice speaks with timings inside its audio and repeats itself, and a
// corpus made with it records engine and voice and closes the lips on its /p b m/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "LipGap.h"
#include "parley/base/Error.h"
#include "parley/base/Npy.h"
#include "parley/synth/CorpusGenerator.h"
#include "parley/synth/Festival.h"
#include "parley/synth/ProceduralHead.h"
#include "parley/synth/Visemes.h"

using namespace parley;
using namespace parley::synth;
namespace fs = std::filesystem;

namespace {

fs::path tempRoot() {
    return fs::path(PARLEY_BINARY_DIR) / "test-tmp" / ("synth-festival-" + std::to_string(::getpid()));
}

// CI installs festival with two voices (packaging/install-deps.sh); a developer machine may not.
#define REQUIRE_FESTIVAL() \
    if (FestivalEngine::voiceNames().empty()) GTEST_SKIP() << FestivalEngine::missingReason()

}  // namespace

TEST(FestivalSegments, ParseIntoPhonemesOnTheOutputRate) {
    const std::string segs = "separator ;\nnfields 1\n#\n0.2200 100 pau\n0.2569 100 b\n0.3008 100 aa\n\n1.0 100 m\n";
    const auto ph = parseFestivalSegments(segs, 10000, 9000, "x.segs");
    ASSERT_EQ(ph.size(), 4u);
    EXPECT_EQ(ph[0].phoneme, "_");
    EXPECT_EQ(ph[0].start, 0);
    EXPECT_EQ(ph[0].end, 2200);
    EXPECT_EQ(ph[1].phoneme, "b");
    EXPECT_EQ(ph[1].start, 2200);
    EXPECT_EQ(ph[1].end, 2569);
    EXPECT_EQ(ph[2].phoneme, "ɑː");
    EXPECT_EQ(ph[3].end, 9000);  // clipped to the audio
}

TEST(FestivalSegments, BadFilesAreNamedErrors) {
    auto message = [](const std::string& text) {
        try {
            parseFestivalSegments(text, 16000, 100000, "/tmp/speech.segs");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("0.1 100 pau\n").find("/tmp/speech.segs"), std::string::npos);  // no header
    EXPECT_NE(message("#\n0.5 100 b\n0.2 100 m\n").find("backwards"), std::string::npos);
    EXPECT_NE(message("#\n0.5 100\n").find("line 2"), std::string::npos);
    EXPECT_NE(message("#\nnan 100 b\n").find("not a segment"), std::string::npos);
    EXPECT_NE(message("#\nSIOD ERROR\n").find("not a segment"), std::string::npos);
}

TEST(FestivalEngineTest, EveryVoiceSpeaksWithTimingsInsideTheAudioAndRepeatsItself) {
    REQUIRE_FESTIVAL();
    for (const std::string& voice : FestivalEngine::voiceNames()) {
        const Utterance u = FestivalEngine::speak("Bob may pay a big \"bill\".", voice, 1.0, 22050);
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
        EXPECT_EQ(FestivalEngine::speak("Bob may pay a big \"bill\".", voice, 1.0, 22050).samples, u.samples) << voice;
        EXPECT_GT(FestivalEngine::speak("Bob may pay a big bill.", voice, 1.3, 22050).samples.size(),
                  u.samples.size() * 11 / 10)
            << voice;
    }
    EXPECT_THROW(FestivalEngine::speak("hello", "nobody_diphone", 1.0, 22050), Error);
}

TEST(FestivalCorpus, RecordsEngineAndVoiceAndClosesTheLipsOnBilabials) {
    REQUIRE_FESTIVAL();
    fs::remove_all(tempRoot());
    CorpusOptions o;
    o.outDir = (tempRoot() / "corpus").string();
    o.speakers = 2;
    o.sentences = 2;
    o.seed = 5;
    o.engines = {"festival", "espeak"};
    generateCorpus(o);
    std::ifstream in(fs::path(o.outDir) / "parley-corpus.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["engines"], nlohmann::json::array({"festival", "espeak-ng"}));
    EXPECT_EQ(j["speakers"][0]["engine"], "festival");
    EXPECT_EQ(j["speakers"][0]["voice"]["name"], FestivalEngine::voiceNames().front());
    EXPECT_EQ(j["speakers"][1]["engine"], "espeak-ng");

    const HeadModel head = buildHead();
    int bilabials = 0;
    for (const auto& clip : j["clips"]) {
        if (clip["engine"] != "festival") continue;
        EXPECT_EQ(clip["voice"], FestivalEngine::voiceNames().front());
        const std::string stem = clip["subject"].get<std::string>() + "_" + clip["sentence"].get<std::string>();
        const long samples = clip["samples"].get<long>();
        const VertexSequence seq =
            readSequenceNpy((fs::path(o.outDir) / "vertices_npy" / (stem + ".npy")).string(), 30.0);
        const std::vector<double> gap = test::lipGaps(seq, head);
        for (const auto& ph : clip["phonemes"]) {
            EXPECT_LE(ph["endSample"].get<long>(), samples) << stem;
            if (!isBilabialStop(ph["phoneme"].get<std::string>())) continue;
            ++bilabials;
            const long first = std::max(0L, long(std::floor(ph["startSample"].get<long>() / 22050.0 * 30)) - 2);
            const long last =
                std::min(long(seq.frames) - 1, long(std::ceil(ph["endSample"].get<long>() / 22050.0 * 30)) + 2);
            double closest = 1e9;
            for (long f = first; f <= last; ++f) closest = std::min(closest, gap[std::size_t(f)]);
            EXPECT_LT(closest, 0.0005) << stem << " " << ph["phoneme"] << " at " << ph["startTime"] << " s";
        }
    }
    EXPECT_GE(bilabials, 1);
    fs::remove_all(tempRoot());
}

TEST(FestivalCorpus, AnUnknownEngineNamesTheChoices) {
    CorpusOptions o;
    o.outDir = (tempRoot() / "never").string();
    o.engines = {"mbrola"};
    try {
        generateCorpus(o);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("festival"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(o.outDir));
}
