// Blend shapes from the command line, as a user runs them: animate straight to .glb and to a
// weights table, the table back into a vertex cache that matches the direct animation, and a
// clip projected onto W.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "CliRunner.h"
#include "ScratchDir.h"
#include "parley/base/SequenceIO.h"

namespace parley::test {
namespace {

const char* kAudio = PARLEY_RESOURCE_DIR "/samples/hello.wav";

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(BlendShapeCommand, AnimateToGlbAndBackThroughAWeightsTable) {
    ScratchDir dir("cli-blendshape");
    const auto glb =
        runCli(dir, {"animate", "--audio", kAudio, "--out", dir.file("face.glb"), "--keep-silence-motion"});
    ASSERT_EQ(glb.status, 0) << glb.err;
    const std::string bytes = bytesOf(dir.file("face.glb"));
    ASSERT_GT(bytes.size(), 12u);
    EXPECT_EQ(bytes.substr(0, 4), "glTF");  // binary glTF magic
    EXPECT_NE(bytes.find("\"targetNames\""), std::string::npos);
    EXPECT_NE(bytes.find("\"weights\""), std::string::npos);

    ASSERT_EQ(
        runCli(dir, {"animate", "--audio", kAudio, "--out", dir.file("face.csv"), "--keep-silence-motion"}).status, 0);
    ASSERT_EQ(
        runCli(dir, {"animate", "--audio", kAudio, "--out", dir.file("direct.npy"), "--keep-silence-motion"}).status,
        0);
    const auto back = runCli(dir, {"convert", dir.file("face.csv"), dir.file("back.npy")});
    ASSERT_EQ(back.status, 0) << back.err;
    const VertexSequence direct = readSequence(dir.file("direct.npy"));
    const VertexSequence fromTable = readSequence(dir.file("back.npy"));
    ASSERT_EQ(fromTable.frames, direct.frames);
    ASSERT_EQ(fromTable.data.size(), direct.data.size());
    double worst = 0;
    for (std::size_t i = 0; i < direct.data.size(); ++i)
        worst = std::max(worst, double(std::abs(direct.data[i] - fromTable.data[i])));
    EXPECT_LT(worst, 1e-4);  // metres; the table's text precision
}

TEST(BlendShapeCommand, ProjectingAModelClipOntoWReportsASmallResidual) {
    ScratchDir dir("cli-blendshape");
    ASSERT_EQ(
        runCli(dir, {"animate", "--audio", kAudio, "--out", dir.file("clip.npy"), "--keep-silence-motion"}).status, 0);
    const auto projected = runCli(dir, {"convert", dir.file("clip.npy"), dir.file("clip.glb")});
    ASSERT_EQ(projected.status, 0) << projected.err;
    EXPECT_NE((projected.out + projected.err).find("residual"), std::string::npos) << projected.out << projected.err;
    EXPECT_EQ(bytesOf(dir.file("clip.glb")).substr(0, 4), "glTF");
}

}  // namespace
}  // namespace parley::test
