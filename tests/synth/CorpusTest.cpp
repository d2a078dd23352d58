// The corpus end to end: layout, dataset reader, audio/motion sync, bilabial closure,
// determinism. One small corpus (2 speakers x 2 sentences) is generated for the suite.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "parley/base/Audio.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/base/Npy.h"
#include "parley/synth/CorpusGenerator.h"
#include "parley/synth/ProceduralHead.h"
#include "parley/synth/SentenceComposer.h"
#include "parley/synth/Visemes.h"

using namespace parley;
using namespace parley::synth;
namespace fs = std::filesystem;

namespace {

// Per process: ctest runs each test as its own process, two at a time.
fs::path tempRoot() { return fs::path(PARLEY_BINARY_DIR) / "test-tmp" / ("synth-corpus-" + std::to_string(::getpid())); }

CorpusOptions smallCorpus(const fs::path& dir, std::uint64_t seed) {
    CorpusOptions o;
    o.outDir = dir.string();
    o.speakers = 2;
    o.sentences = 2;
    o.seed = seed;
    o.languages = {"en", "de"};
    o.workers = 2;
    return o;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

class Corpus : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        fs::remove_all(tempRoot());
        generateCorpus(smallCorpus(tempRoot() / "a", 5));
    }
    static fs::path dir() { return tempRoot() / "a"; }
    static nlohmann::json description() {
        std::ifstream in(dir() / "parley-corpus.json");
        return nlohmann::json::parse(in);
    }
};

}  // namespace

TEST_F(Corpus, WritesTheFaceFormerLayoutAndLoadsThroughTheDatasetReader) {
    for (const char* s : {"Speaker01", "Speaker02"}) {
        EXPECT_TRUE(fs::exists(dir() / "templates" / (std::string(s) + ".obj")));
        for (const char* t : {"sentence01", "sentence02"}) {
            EXPECT_TRUE(fs::exists(dir() / "wav" / (std::string(s) + "_" + t + ".wav")));
            EXPECT_TRUE(fs::exists(dir() / "vertices_npy" / (std::string(s) + "_" + t + ".npy")));
        }
    }
    const Dataset d = Dataset::open(dir().string());
    EXPECT_EQ(d.kind(), DatasetKind::Synthetic);
    EXPECT_DOUBLE_EQ(d.fps(), 30.0);
    EXPECT_EQ(d.subjects().size(), 2u);
    EXPECT_EQ(d.clips().size(), 4u);
    EXPECT_EQ(d.vertexCount(), buildHead().rest.size());
    EXPECT_TRUE(d.masks().count("lips"));
    EXPECT_TRUE(d.masks().count("upper"));
    const VertexSequence seq = d.loadVertices(d.clips().front());
    EXPECT_GT(seq.frames, 20u);
    for (float x : seq.data) ASSERT_TRUE(std::isfinite(x));
    const auto j = description();
    EXPECT_EQ(j["generator"], kSynthGeneratorVersion);
    EXPECT_EQ(j["speakers"][0]["language"], "en");
    EXPECT_EQ(j["speakers"][1]["language"], "de");
    EXPECT_TRUE(j["speakers"][0]["style"].contains("mouthAmplitude"));
    EXPECT_TRUE(j["speakers"][0]["identity"].contains("jawWidth"));
}

TEST_F(Corpus, AudioAndMotionHaveTheSameDuration) {
    const auto j = description();
    for (const auto& clip : j["clips"]) {
        const std::string stem = clip["subject"].get<std::string>() + "_" + clip["sentence"].get<std::string>();
        const AudioInfo audio = probeAudio((dir() / "wav" / (stem + ".wav")).string());
        const NpyArray npy = readNpy((dir() / "vertices_npy" / (stem + ".npy")).string());
        ASSERT_EQ(npy.shape.size(), 2u);
        EXPECT_EQ(audio.sampleRate, 22050);
        EXPECT_EQ(npy.shape[0], clip["frames"].get<std::size_t>());
        EXPECT_NEAR(audio.duration(), npy.shape[0] / 30.0, 0.5 / 22050) << stem;
        EXPECT_EQ(std::size_t(audio.frames), clip["samples"].get<std::size_t>());
    }
}

TEST_F(Corpus, LipsCloseWithinTwoFramesOfEveryBilabial) {
    const auto j = description();
    const HeadModel head = buildHead();
    int bilabials = 0;
    for (const auto& clip : j["clips"]) {
        const std::string stem = clip["subject"].get<std::string>() + "_" + clip["sentence"].get<std::string>();
        const VertexSequence seq = readSequenceNpy((dir() / "vertices_npy" / (stem + ".npy")).string(), 30.0);
        std::vector<double> gap(seq.frames);
        for (std::size_t f = 0; f < seq.frames; ++f) {
            const float* p = seq.frame(f);
            const std::size_t u = head.upperLipMid(), l = head.lowerLipMid();
            gap[f] = std::sqrt(std::pow(p[3 * u] - p[3 * l], 2) + std::pow(p[3 * u + 1] - p[3 * l + 1], 2) +
                               std::pow(p[3 * u + 2] - p[3 * l + 2], 2));
        }
        // The mouth really opens in between, so "closed" below means something.
        EXPECT_GT(*std::max_element(gap.begin(), gap.end()), 0.006) << stem;
        for (const auto& ph : clip["phonemes"]) {
            if (!isBilabialStop(ph["phoneme"].get<std::string>())) continue;
            ++bilabials;
            const double start = ph["startSample"].get<double>() / 22050 * 30, end = ph["endSample"].get<double>() / 22050 * 30;
            const long first = std::max(0L, long(std::floor(start)) - 2);
            const long last = std::min(long(seq.frames) - 1, long(std::ceil(end)) + 2);
            double closest = 1e9;
            for (long f = first; f <= last; ++f) closest = std::min(closest, gap[f]);
            EXPECT_LT(closest, 0.0005) << stem << " " << ph["phoneme"] << " at " << ph["startTime"] << " s";
        }
    }
    EXPECT_GE(bilabials, 4);  // the sentences are rich in /p b m/
}

TEST_F(Corpus, SameSeedIsByteIdenticalOtherSeedDiffers) {
    CorpusOptions again = smallCorpus(tempRoot() / "b", 5);
    again.workers = 1;  // the thread count must not change a byte
    generateCorpus(again);
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir())) {
        if (!entry.is_regular_file()) continue;
        const fs::path rel = fs::relative(entry.path(), dir());
        ASSERT_TRUE(fs::exists(tempRoot() / "b" / rel)) << rel;
        EXPECT_TRUE(slurp(entry.path()) == slurp(tempRoot() / "b" / rel)) << rel << " differs";
        ++files;
    }
    EXPECT_GE(files, 15u);
    generateCorpus(smallCorpus(tempRoot() / "c", 6));
    EXPECT_FALSE(slurp(dir() / "vertices_npy" / "Speaker01_sentence01.npy") ==
                 slurp(tempRoot() / "c" / "vertices_npy" / "Speaker01_sentence01.npy"));
    EXPECT_FALSE(slurp(dir() / "templates" / "Speaker01.obj") == slurp(tempRoot() / "c" / "templates" / "Speaker01.obj"));
}

TEST(CorpusOptionsCheck, RejectsBadOptions) {
    CorpusOptions o = smallCorpus(tempRoot() / "bad", 1);
    o.languages = {"xx"};
    EXPECT_THROW(generateCorpus(o), Error);
    o.languages = {"en"};
    o.sentences = 1000;
    EXPECT_THROW(generateCorpus(o), Error);
    o.sentences = 2;
    o.speakers = 0;
    EXPECT_THROW(generateCorpus(o), Error);
    o.speakers = 2;
    o.text = CorpusOptions::Text::Composed;
    o.languages = {"en", "de"};  // the grammar is English
    EXPECT_THROW(generateCorpus(o), Error);
}

TEST(CorpusText, ComposedGivesEveryClipItsOwnSentence) {
    CorpusOptions o = smallCorpus(tempRoot() / "composed", 3);
    o.languages = {"en"};
    o.sentences = 60;  // more than the sentence bank holds
    o.speakers = 1;
    o.text = CorpusOptions::Text::Composed;
    generateCorpus(o);
    std::ifstream in(tempRoot() / "composed" / "parley-corpus.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["text"], "composed");
    std::set<std::string> texts;
    for (const auto& clip : j["clips"]) texts.insert(clip["text"].get<std::string>());
    EXPECT_EQ(texts.size(), 60u);
}

TEST(CorpusText, ComposerIsDeterministicAndVaried) {
    std::set<std::string> seen;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
        const std::string s = composeSentence(seed);
        EXPECT_EQ(s, composeSentence(seed));
        ASSERT_FALSE(s.empty());
        EXPECT_TRUE(s.back() == '.' || s.back() == '?') << s;
        EXPECT_TRUE(s[0] >= 'A' && s[0] <= 'Z') << s;
        seen.insert(s);
    }
    EXPECT_GT(seen.size(), 295u);
}

TEST(CorpusCancel, StopsWhenCancelled) {
    std::atomic<bool> cancel{true};
    EXPECT_THROW(generateCorpus(smallCorpus(tempRoot() / "cancelled", 1), Progress({}, &cancel)), Cancelled);
}
