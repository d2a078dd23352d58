// `parley-cli features --encoder hubert`: runs the real binary on the torchaudio-made HuBERT
// fixtures (tests/data/hubert) and compares the written .npy with torchaudio's layer outputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "CliRunner.h"
#include "ScratchDir.h"
#include "parley/base/Audio.h"
#include "parley/base/Npy.h"

using parley::test::ScratchDir;
using ::testing::HasSubstr;

namespace {

using Run = parley::test::CliOutput;

Run features(const std::string& arguments, const std::string& environment = {}) {
    return parley::test::runCliCombined("features " + arguments, environment);
}

std::string data(const std::string& name) { return std::string(PARLEY_TEST_DATA_DIR) + "/hubert/" + name; }

// The fixture waveform as a float WAV is not exact (16-bit PCM), so write it as 16-bit and compare
// with a tolerance that covers the quantisation; the tight comparison is in tests/hubert.
std::string writeFixtureWav(const ScratchDir& dir) {
    const auto input = parley::readNpy(data("input.npy"));
    const auto path = dir.file("input.wav");
    parley::writeWav(path, input.data, 16000);
    return path;
}

TEST(FeaturesCommand, WritesTheRequestedLayerAsFramesByChannels) {
    ScratchDir dir("features");
    const auto wav = writeFixtureWav(dir);
    for (const char* model : {"base_like", "large_like"}) {
        const auto out = dir.file(std::string(model) + ".npy");
        const auto run = features("--encoder hubert --weights '" + data(model) + "' --audio '" + wav +
                                  "' --layer 2 --out '" + out + "'");
        ASSERT_EQ(run.status, 0) << run.output;
        EXPECT_THAT(run.output, HasSubstr("layer 2 of 3"));
        const auto got = parley::readNpy(out);
        const auto expected = parley::readNpy(data(std::string(model) + "_layer2.npy"));
        ASSERT_EQ(got.shape, expected.shape);
        double err = 0;
        for (std::size_t i = 0; i < got.data.size(); ++i)
            err = std::max(err, double(std::fabs(got.data[i] - expected.data[i])));
        EXPECT_LT(err, 0.05) << model;  // 16-bit PCM rounding of the input
    }
}

TEST(FeaturesCommand, ErrorsAreClear) {
    ScratchDir dir("features");
    const auto wav = writeFixtureWav(dir);
    const auto out = dir.file("f.npy");
    auto run = features("--encoder hubert --audio '" + wav + "' --out '" + out + "'",
                        "PARLEY_HUBERT_DIR='" + dir.file("none") + "'");
    EXPECT_EQ(run.status, 1);
    EXPECT_THAT(run.output, HasSubstr("facebook/hubert-large-ll60k"));
    EXPECT_THAT(run.output, HasSubstr("model.safetensors"));
    EXPECT_THAT(run.output, HasSubstr(dir.file("none") + "/hubert-large-ll60k"));

    run = features("--encoder hubert --weights '" + data("base_like") + "' --audio '" + wav + "' --layer 7 --out '" +
                   out + "'");
    EXPECT_EQ(run.status, 1);
    EXPECT_THAT(run.output, HasSubstr("layer 7 is out of range"));
    run = features("--encoder mel --weights '" + data("base_like") + "' --audio '" + wav + "' --out '" + out + "'");
    EXPECT_EQ(run.status, 1);
    EXPECT_THAT(run.output, HasSubstr("unknown --encoder 'mel'"));
    run = features("--encoder hubert --weights '" + data("base_like") + "' --audio '" + wav + "' --dtype fp8 --out '" +
                   out + "'");
    EXPECT_EQ(run.status, 1);
    EXPECT_THAT(run.output, HasSubstr("unknown precision 'fp8'"));
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(FeaturesCommand, Bfloat16RunsAndHelpDescribesTheOptions) {
    ScratchDir dir("features");
    const auto wav = writeFixtureWav(dir);
    const auto out = dir.file("bf16.npy");
    const auto run =
        features("--weights '" + data("large_like") + "' --audio '" + wav + "' --dtype bf16 --out '" + out + "'");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_THAT(run.output, HasSubstr("bf16"));
    EXPECT_EQ(parley::readNpy(out).shape, (std::vector<std::size_t>{62, 32}));
    const auto help = features("--help");
    EXPECT_EQ(help.status, 0);
    for (const char* option : {"--weights", "--layer", "--dtype", "--window", "do_normalize"})
        EXPECT_THAT(help.output, HasSubstr(option));
}

// --device as train and animate parse it, the device used printed. Without CUDA (this libtorch,
// or no GPU) an explicit cuda is refused by name before any work; with it, it runs there.
TEST(FeaturesCommand, DeviceOptionPicksTheDeviceAndRefusesMissingCuda) {
    ScratchDir dir("features");
    const auto wav = writeFixtureWav(dir);
    const auto out = dir.file("f.npy");
    const std::string base = "--weights '" + data("base_like") + "' --audio '" + wav + "' --out '" + out + "'";
    auto run = features(base + " --device cuda");
    if (run.status != 0) {
        EXPECT_EQ(run.status, 1);
        EXPECT_THAT(run.output, HasSubstr("--device cuda: CUDA is not available"));
        EXPECT_FALSE(std::filesystem::exists(out));
    } else {
        EXPECT_THAT(run.output, HasSubstr("input, cuda:0)"));
    }
    run = features(base + " --device cpu");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_THAT(run.output, HasSubstr("input, cpu)"));
    run = features(base + " --device gpu");
    EXPECT_EQ(run.status, 1);
    EXPECT_THAT(run.output, HasSubstr("--device gpu: expected auto, cpu, cuda or cuda:N"));
    EXPECT_THAT(features("--help").output, HasSubstr("--device D"));
}

}  // namespace
