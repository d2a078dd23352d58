// Parley's NaN/Inf policy (issue 15): a non-finite number is refused where it enters, with the
// file and the first bad index, for every reader of user numbers (npy, PC2, MDD, OBJ sequences,
// float WAVs); and metrics never score NaN predictions as a perfect 0.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>

#include "ErrorOf.h"
#include "ScratchDir.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Metrics.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceIO.h"

using namespace parley;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::HasSubstr;

namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

using parley::test::errorOf;

VertexSequence sequenceWith(float bad, std::size_t at) {
    VertexSequence s(4, 5, 30.0);
    for (std::size_t i = 0; i < s.data.size(); ++i) s.data[i] = 0.01f * float(i);
    s.data[at] = bad;
    return s;
}

void put32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
}

// A mono float32 WAV by hand (writeWav writes 16-bit PCM, which cannot hold a NaN).
std::string floatWav(const std::vector<float>& samples, std::uint32_t declaredDataBytes = 0) {
    std::string b = "RIFF";
    const std::uint32_t data = std::uint32_t(samples.size() * 4);
    put32(b, 36 + data);
    b += "WAVEfmt ";
    put32(b, 16);
    b += std::string("\x03\x00\x01\x00", 4);  // IEEE float, mono
    put32(b, 16000);
    put32(b, 16000 * 4);
    b += std::string("\x04\x00\x20\x00", 4);  // block align 4, 32 bits
    b += "data";
    put32(b, declaredDataBytes ? declaredDataBytes : data);
    b.append(reinterpret_cast<const char*>(samples.data()), samples.size() * 4);
    return b;
}

}  // namespace

TEST(FiniteCheck, NamesTheFileAndTheFirstBadIndex) {
    const std::vector<float> v = {1.f, 2.f, kInf, kNan};
    EXPECT_EQ(firstNonFinite(v.data(), v.size()), 2u);
    EXPECT_EQ(firstNonFinite(v.data(), 2), 2u);
    const std::string m = errorOf([&] { requireFinite("g.txt", v.data(), v.size(), "gains"); });
    EXPECT_THAT(m, HasSubstr("g.txt: gains hold a non-finite value (inf) at index 2"));
    const std::string s = errorOf([] { requireFinite("clip.npy", sequenceWith(kNan, 2 * 15 + 3 * 3 + 1)); });
    EXPECT_THAT(s, HasSubstr("clip.npy: vertex data hold a non-finite value (nan) at index 40 (frame 2, vertex 3, y)"));
}

TEST(NonFiniteInput, EverySequenceFormatRefusesNanAndInfAtLoad) {
    ScratchDir dir("nonfinite");
    for (const char* name : {"clip.npy", "clip.pc2", "clip.mdd"}) {
        const std::string path = dir.file(name);
        writeSequence(path, sequenceWith(kNan, 7));
        EXPECT_THAT(errorOf([&] { readSequence(path); }),
                    HasSubstr(path + ": vertex data hold a non-finite value (nan) at index 7"))
            << name;
        writeSequence(path, sequenceWith(-kInf, 0));
        EXPECT_THAT(errorOf([&] { readSequence(path); }), HasSubstr("(-inf) at index 0")) << name;
    }
}

TEST(NonFiniteInput, ObjFramesRefuseNanNamingTheFrameFile) {
    ScratchDir dir("nonfinite-obj");
    const std::string frame = dir.file("f_0001.obj");
    writeBytes(frame, "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_THAT(errorOf([&] { readObjSequence(frame); }),
                HasSubstr(frame + ": vertex coordinates hold a non-finite value"));
}

// Templates too, in every reader: "inf" and "nan" parse as numbers in OBJ (strtof).
TEST(NonFiniteInput, MeshesRefuseInfAndNanNamingTheFile) {
    ScratchDir dir("nonfinite-mesh");
    const std::vector<std::pair<std::string, std::string>> files = {
        {"t.obj", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n"},
        {"t.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n"},
        {"t.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 -inf\n3 0 1 2\n"}};
    for (const auto& [name, text] : files) {
        const std::string path = dir.file(name);
        writeBytes(path, text);
        // OBJ by the finite check; OFF and PLY already by their structure checks.
        EXPECT_THAT(errorOf([&] { readMesh(path); }),
                    ::testing::AllOf(HasSubstr(path + ": "),
                                     ::testing::AnyOf(HasSubstr("vertex positions hold a non-finite value"),
                                                      HasSubstr("is not a number"))))
            << name;
    }
}

TEST(NonFiniteInput, FloatWavWithNanIsRefusedWithTheSample) {
    ScratchDir dir("nonfinite-wav");
    std::vector<float> samples(8000, 0.1f);
    samples[4000] = kNan;
    const std::string path = dir.file("speech.wav");
    writeBytes(path, floatWav(samples));
    EXPECT_THAT(errorOf([&] { loadAudio(path); }),
                HasSubstr(path + ": audio sample 4000 (channel 0, at 0.250 s) is not a finite number"));
    samples[4000] = 0.f;
    writeBytes(path, floatWav(samples));
    EXPECT_NO_THROW(loadAudio(path));
}

TEST(TruncatedAudio, WavWhoseDataChunkRunsPastTheEndIsRefused) {
    ScratchDir dir("truncated-wav");
    const std::vector<float> samples(8000, 0.1f);  // 0.5 s present
    const std::string path = dir.file("cut.wav");
    writeBytes(path, floatWav(samples, 16000 * 4));  // the header promises 1 s
    EXPECT_THAT(errorOf([&] { loadAudio(path); }),
                HasSubstr(path + ": truncated WAV: the header promises 1.000 s of audio, the file holds 0.500 s"));
    // Streaming recorders leave 0xFFFFFFFF: not a truncation.
    writeBytes(path, floatWav(samples, 0xFFFFFFFFu));
    EXPECT_THAT(errorOf([&] { loadAudio(path); }), ::testing::Not(HasSubstr("truncated")));
}

TEST(NonFiniteInput, MetricsNeverScoreNanPredictionsAsPerfect) {
    VertexSequence truth(3, 4, 30.0), prediction(3, 4, 30.0);
    for (float& v : prediction.data) v = kNan;
    RegionSet regions;
    regions.lips = {0, 1};
    regions.upper = {2, 3};
    MetricAccumulator acc(regions);
    acc.add(prediction, truth, std::vector<float>(12, 0.f));
    EXPECT_FALSE(acc.result().lipMax == 0.0);
    EXPECT_TRUE(std::isnan(acc.result().lipMax));
}
