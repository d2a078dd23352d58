// The corpus end to end: layout, dataset reader, audio/motion sync, bilabial closure,
// determinism. One small corpus (2 speakers x 2 sentences) is generated for the suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "LipGap.h"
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
fs::path tempRoot() {
    return fs::path(PARLEY_BINARY_DIR) / "test-tmp" / ("synth-corpus-" + std::to_string(::getpid()));
}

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
        const std::vector<double> gap = test::lipGaps(seq, head);
        // The mouth really opens in between, so "closed" below means something.
        EXPECT_GT(*std::max_element(gap.begin(), gap.end()), 0.006) << stem;
        for (const auto& ph : clip["phonemes"]) {
            if (!isBilabialStop(ph["phoneme"].get<std::string>())) continue;
            ++bilabials;
            const double start = ph["startSample"].get<double>() / 22050 * 30,
                         end = ph["endSample"].get<double>() / 22050 * 30;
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
    EXPECT_FALSE(slurp(dir() / "templates" / "Speaker01.obj") ==
                 slurp(tempRoot() / "c" / "templates" / "Speaker01.obj"));
}

TEST_F(Corpus, SilencePadPutsTheSameSpeechBetweenSilentRestingEnds) {
    CorpusOptions o = smallCorpus(tempRoot() / "padded", 5);
    o.silencePad = {0.3, 0.5};
    generateCorpus(o);
    std::ifstream in(tempRoot() / "padded" / "parley-corpus.json");
    const auto padded = nlohmann::json::parse(in);
    EXPECT_EQ(padded["silencePad"], nlohmann::json::array({0.3, 0.5}));
    const auto plain = description();
    const Dataset d = Dataset::open((tempRoot() / "padded").string());
    const auto& lips = d.masks().at("lips");
    for (std::size_t c = 0; c < plain["clips"].size(); ++c) {
        const auto& p = padded["clips"][c];
        const auto& ph = p["phonemes"];
        const std::string stem = p["subject"].get<std::string>() + "_" + p["sentence"].get<std::string>();
        // A pause at each end, 0.3-0.5 s long; inside, the unpadded clip's phones, shifted.
        ASSERT_GE(ph.size(), 3u);
        EXPECT_EQ(ph.front()["phoneme"], "_");
        EXPECT_EQ(ph.back()["phoneme"], "_");
        const long lead = ph.front()["endSample"].get<long>();
        EXPECT_GE(lead, long(0.3 * 22050) - 1);
        EXPECT_LE(lead, long(0.5 * 22050) + 1);
        const auto& orig = plain["clips"][c]["phonemes"];
        const long shift = ph[1]["startSample"].get<long>() - orig[0]["startSample"].get<long>();
        std::size_t matched = 0;
        for (std::size_t i = 0; i < orig.size(); ++i) {
            if (orig[i]["phoneme"] == "_") continue;  // an engine's own end pause merges with the pad
            const auto& q = ph[i + (orig[0]["phoneme"] == "_" ? 0 : 1)];
            EXPECT_EQ(q["phoneme"], orig[i]["phoneme"]) << stem;
            EXPECT_EQ(q["startSample"].get<long>(), orig[i]["startSample"].get<long>() + shift) << stem;
            ++matched;
        }
        EXPECT_GT(matched, 5u);
        // The lead is digital silence, and the lips rest there: at the template, as in a scan.
        const AudioClip audio = loadAudio((tempRoot() / "padded" / "wav" / (stem + ".wav")).string());
        for (long i = 0; i < lead / 2; ++i) ASSERT_EQ(audio.original[std::size_t(i)], 0.f) << stem << " sample " << i;
        const auto clip = std::find_if(d.clips().begin(), d.clips().end(), [&](const ClipRef& r) {
            return r.subject == p["subject"] && r.sentence == p["sentence"];
        });
        ASSERT_NE(clip, d.clips().end()) << stem;
        const VertexSequence seq = d.loadVertices(*clip);
        const Mesh& templ = d.templateOf(p["subject"].get<std::string>());
        double worst = 0;
        for (std::uint32_t v : lips)
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, double(std::abs(seq.frame(0)[3 * v + k] - templ.positions[3 * v + k])));
        // Within 1 mm of the template (speech opens them 6-12 mm; coarticulation of the first
        // phone may start inside the lead).
        EXPECT_LT(worst, 1e-3) << stem << ": lips off rest in the leading silence";
    }
    o.silencePad = {0.5, 0.3};
    EXPECT_THROW(generateCorpus(o), Error);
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
