// The command line against hostile input (issue 15): nonsense counts and rates are refused with a
// message instead of being replaced by defaults, --threads is capped at the hardware, NaN at any
// door (gains, style clips, predictions) is refused naming the file, and damaged model files and
// faceless templates are reported against the file at fault.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "CliRunner.h"
#include "ScratchDir.h"
#include "parley/base/Audio.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceIO.h"

using namespace parley;
using parley::test::CliResult;
using parley::test::runCli;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::HasSubstr;

namespace {

std::string speech(const ScratchDir& dir) {
    std::vector<float> s(16000);
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i] = 0.3f * float(std::sin(0.05 * double(i)) * std::sin(0.0004 * double(i)));
    const std::string path = dir.file("speech.wav");
    writeWav(path, s, 16000);
    return path;
}

void expectRefused(const CliResult& r, const std::string& fragment) {
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_THAT(r.err, HasSubstr(fragment));
}

// One animation with the default model; tests that need a clip of its vertex count reuse it.
const std::string& defaultAnimation(const ScratchDir& dir) {
    static std::string path;
    path = dir.file("face.npy");
    if (!std::filesystem::exists(path)) {
        const CliResult r = runCli(dir, {"animate", "--audio", speech(dir), "--out", path, "--threads", "100000"});
        EXPECT_EQ(r.status, 0) << r.err;
        // Capped with a note, never 100000 threads.
        EXPECT_THAT(r.err, HasSubstr("note: --threads 100000 is more than this machine's"));
    }
    return path;
}

}  // namespace

TEST(HostileCli, Int8WhereItMeansNothingIsRefused) {
    // int8 quantises HuBERT's linear layers: training and the bundled mel model have none.
    ScratchDir dir("hostile-cli");
    expectRefused(runCli(dir, {"train", "--data", dir.file("none"), "--out", dir.file("run"), "--precision", "int8"}),
                  "--precision int8 is for inference");
    expectRefused(runCli(dir, {"animate", "--audio", speech(dir), "--out", dir.file("o.npy"), "--precision", "int8"}),
                  "default.parleymodel: has the mel audio encoder; int8 quantises HuBERT's linear layers");
    expectRefused(runCli(dir, {"animate", "--audio", speech(dir), "--out", dir.file("o.npy"), "--precision", "fp16"}),
                  "unknown precision 'fp16' (expected fp32, bf16 or int8)");
}

TEST(HostileCli, NonsenseCountsAndRatesAreRefusedNotDefaulted) {
    ScratchDir dir("hostile-cli");
    const std::string wav = speech(dir);
    for (const char* n : {"0", "-1"})
        expectRefused(runCli(dir, {"animate", "--audio", wav, "--out", dir.file("o.npy"), "--threads", n}),
                      std::string("option --threads must be at least 1, got ") + n);
    expectRefused(runCli(dir, {"train", "--data", dir.file("none"), "--out", dir.file("run"), "--epochs", "-1"}),
                  "option --epochs must be at least 1, got -1");
    expectRefused(runCli(dir, {"train", "--data", dir.file("none"), "--out", dir.file("run"), "--steps", "-5"}),
                  "option --steps must be at least 1, got -5");
    expectRefused(runCli(dir, {"convert", dir.file("a.npy"), dir.file("b.pc2"), "--fps", "0"}),
                  "option --fps must be greater than 0, got 0");
    expectRefused(runCli(dir, {"convert", dir.file("a.npy"), dir.file("b.pc2"), "--fps", "nan"}),
                  "option --fps expects a finite number");
}

TEST(HostileCli, FrameRangePastTheEndSaysSo) {
    ScratchDir dir("hostile-frames");
    VertexSequence s(10, 2, 30.0);
    writeSequence(dir.file("a.npy"), s);
    expectRefused(runCli(dir, {"convert", dir.file("a.npy"), dir.file("b.pc2"), "--frames", "0:100000"}),
                  "option --frames 0:100000 reaches past the end: the input has 10 frames (0 to 9");
}

TEST(HostileCli, NanGainsStyleClipsAndPredictionsAreRefusedNamingTheFile) {
    ScratchDir dir("hostile-nan");
    const std::string wav = speech(dir);
    const std::string face = defaultAnimation(dir);

    const std::string gains = dir.file("gains.txt");
    writeBytes(gains, "1 nan 1\n");
    expectRefused(runCli(dir, {"animate", "--audio", wav, "--out", dir.file("o.npy"), "--gains", gains}),
                  gains + ": gains hold a non-finite value (nan) at index 1");

    NpyArray clip = readNpy(face);
    clip.data[5] = std::numeric_limits<float>::quiet_NaN();
    const std::string style = dir.file("style.npy");
    writeNpy(style, clip.data.data(), clip.shape);
    expectRefused(runCli(dir, {"animate", "--audio", wav, "--out", dir.file("o.npy"), "--style", style}),
                  style + ": vertex data hold a non-finite value (nan) at index 5");

    writeBytes(dir.file("lips.txt"), "0, 1\n");
    writeBytes(dir.file("upper.txt"), "2\n");
    expectRefused(runCli(dir, {"metrics", "--pred", style, "--gt", face, "--lip", dir.file("lips.txt"), "--upper",
                               dir.file("upper.txt")}),
                  style + ": vertex data hold a non-finite value");
}

TEST(HostileCli, ModelWhoseZipDirectoryClaimsTerabytesIsRefused) {
    ScratchDir dir("hostile-zip");
    // One stored record "archive/data.pkl" whose directory entry claims 2^40 bytes (zip64).
    std::string z;
    auto le = [&z](std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) z.push_back(char((v >> (8 * i)) & 0xff));
    };
    const std::string name = "archive/data.pkl";
    le(0x04034b50, 4), le(20, 2), le(0, 2), le(0, 2), le(0, 4), le(0, 4), le(4, 4), le(4, 4), le(name.size(), 2),
        le(0, 2);
    z += name + "abcd";
    const std::uint64_t directory = z.size();
    le(0x02014b50, 4), le(45, 2), le(45, 2), le(0, 2), le(0, 2), le(0, 4), le(0, 4), le(4, 4), le(0xffffffff, 4);
    le(name.size(), 2), le(12, 2), le(0, 2), le(0, 2), le(0, 2), le(0, 4), le(0, 4);
    z += name;
    le(1, 2), le(8, 2), le(std::uint64_t(1) << 40, 8);
    const std::uint64_t directorySize = z.size() - directory;
    le(0x06054b50, 4), le(0, 2), le(0, 2), le(1, 2), le(1, 2), le(directorySize, 4), le(directory, 4), le(0, 2);
    const std::string model = dir.file("bomb.parleymodel");
    writeBytes(model, z);
    expectRefused(runCli(dir, {"animate", "--audio", speech(dir), "--out", dir.file("o.npy"), "--model", model}),
                  model + ": corrupt zip archive: record 'archive/data.pkl' claims 1099511627776 bytes");
}

TEST(HostileCli, FacelessTemplateIsRefusedWhereFacesAreNeeded) {
    ScratchDir dir("hostile-faceless");
    const std::string cloud = dir.file("cloud.obj");
    writeBytes(cloud, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expectRefused(runCli(dir, {"animate", "--audio", speech(dir), "--out", dir.file("o.npy"), "--template", cloud}),
                  cloud + ": has no faces");
    VertexSequence s(3, 3, 30.0);
    writeSequence(dir.file("a.npy"), s);
    expectRefused(runCli(dir, {"convert", dir.file("a.npy"), dir.file("frames/"), "--template", cloud}),
                  cloud + ": has no faces");
}
