// `parley-cli eval-speech` on the committed LibriVox recording: the real binary aligns it,
// animates it with the bundled model and prints the lip metrics; bad input exits non-zero with
// a message that says what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "CliRunner.h"
#include "ScratchDir.h"
#include "parley/base/Audio.h"

using parley::test::runCliCombined;
using parley::test::ScratchDir;
using parley::test::shellQuote;
using ::testing::HasSubstr;

namespace {

const std::string kWav = std::string(PARLEY_TEST_DATA_DIR) + "/speech/librivox-0930.wav";
const std::string kText = std::string(PARLEY_TEST_DATA_DIR) + "/speech/librivox-0930.txt";

}  // namespace

TEST(EvalSpeechCommand, AlignsAnimatesAndPrintsTheMetrics) {
    ScratchDir dir("cli-eval-speech");
    const std::string json = dir.file("metrics.json");
    const auto r = runCliCombined("eval-speech --audio " + shellQuote(kWav) + " --transcript " + shellQuote(kText) +
                                  " --json " + shellQuote(json));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("8 words"));
    EXPECT_THAT(r.output, HasSubstr("p b m closed"));
    EXPECT_THAT(r.output, HasSubstr("lips shut elsewhere"));
    EXPECT_THAT(r.output, HasSubstr("librivox-0930"));
    EXPECT_THAT(r.output, HasSubstr("/6)"));  // six bilabials: might, been, made, amiable (2), himself
    const std::string written = parley::test::readBytes(json);
    EXPECT_THAT(written, HasSubstr("\"bilabialClosure\""));
    EXPECT_THAT(written, HasSubstr("\"closedElsewhere\""));
    EXPECT_THAT(written, HasSubstr("\"PocketSphinx forced alignment\""));
}

TEST(EvalSpeechCommand, TranscriptAsTextAndWithoutOne) {
    const auto text = runCliCombined("eval-speech --audio " + shellQuote(kWav) +
                                     " --transcript 'He might even have been made amiable himself.'");
    EXPECT_EQ(text.status, 0) << text.output;
    const auto decoded = runCliCombined("eval-speech --audio " + shellQuote(kWav));
    EXPECT_EQ(decoded.status, 0) << decoded.output;
    EXPECT_THAT(decoded.output, HasSubstr("decoded (no transcript)"));
}

TEST(EvalSpeechCommand, WrongTranscriptSaysItDoesNotMatch) {
    const auto r = runCliCombined("eval-speech --audio " + shellQuote(kWav) + " --transcript 'the cat sat on the mat'");
    EXPECT_EQ(r.status, 1);
    EXPECT_THAT(r.output, HasSubstr("librivox-0930.wav: the transcript does not match the audio"));
}

TEST(EvalSpeechCommand, SkipUnalignedScoresTheRestOfABatch) {
    // The same recording twice, the first with a transcript that does not match it.
    const std::string args = "eval-speech --audio " + shellQuote(kWav) +
                             " --transcript 'the cat sat on the mat' --audio " + shellQuote(kWav) + " --transcript " +
                             shellQuote(kText);
    const auto strict = runCliCombined(args);
    EXPECT_EQ(strict.status, 1) << strict.output;
    const auto lenient = runCliCombined(args + " --skip-unaligned");
    ASSERT_EQ(lenient.status, 0) << lenient.output;
    EXPECT_THAT(lenient.output, HasSubstr("skipped: " + kWav + ": the transcript does not match the audio"));
    EXPECT_THAT(lenient.output, HasSubstr("1 of 2 recordings skipped"));
    EXPECT_THAT(lenient.output, HasSubstr("/6)"));  // the matching copy is scored
    const auto none = runCliCombined("eval-speech --audio " + shellQuote(kWav) +
                                     " --transcript 'the cat sat on the mat' --skip-unaligned");
    EXPECT_EQ(none.status, 1);
    EXPECT_THAT(none.output, HasSubstr("no recording could be aligned (1 skipped)"));
}

TEST(EvalSpeechCommand, SilenceAndUnsupportedLanguageAreClearErrors) {
    ScratchDir dir("cli-eval-speech");
    parley::writeWav(dir.file("silence.wav"), std::vector<float>(32000, 0.f), 16000);
    const auto silence =
        runCliCombined("eval-speech --audio " + shellQuote(dir.file("silence.wav")) + " --transcript 'hello'");
    EXPECT_EQ(silence.status, 1);
    EXPECT_THAT(silence.output, HasSubstr("no speech found"));
    const auto german = runCliCombined("eval-speech --audio " + shellQuote(kWav) + " --language de");
    EXPECT_EQ(german.status, 1);
    EXPECT_THAT(german.output, HasSubstr("no PocketSphinx acoustic model for language 'de'"));
    const auto both = runCliCombined("eval-speech --audio " + shellQuote(kWav) + " --data /nonexistent");
    EXPECT_EQ(both.status, 1);
    EXPECT_THAT(both.output, HasSubstr("not both"));
}

TEST(EvalSpeechCommand, MeasuresTheSyntheticTestSplitWithExactTimings) {
    ScratchDir dir("cli-eval-speech");
    const std::string corpus = dir.file("corpus");
    const auto synth = runCliCombined("synth --out " + shellQuote(corpus) + " --speakers 3 --sentences 5 --seed 1");
    ASSERT_EQ(synth.status, 0) << synth.output;
    const auto r = runCliCombined("eval-speech --data " + shellQuote(corpus) + " --split test --markdown");
    ASSERT_EQ(r.status, 0) << r.output;
    // The rig closes the lips on every /p b m/ of the ground truth.
    EXPECT_THAT(r.output, HasSubstr("| ground truth, exact timings (1 clips) | 100% ("));
    EXPECT_THAT(r.output, HasSubstr("| model, exact timings (1 clips) |"));
    const auto notSynthetic = runCliCombined("eval-speech --data " + shellQuote(dir.file("nothing")));
    EXPECT_EQ(notSynthetic.status, 1);
}
