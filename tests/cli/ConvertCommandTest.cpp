// `parley-cli convert`, run as a user would: every format pair, template checks, frame ranges,
// and failures that leave no output behind.
#include <gtest/gtest.h>

#include <filesystem>

#include "CliRunner.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceIO.h"

namespace fs = std::filesystem;
using namespace parley;
using namespace parley::test;

namespace {

VertexSequence sample(std::size_t frames, std::size_t vertices) {
    VertexSequence s(frames, vertices, 30.0);
    for (std::size_t i = 0; i < s.data.size(); ++i) s.data[i] = float(i) * 0.5f - 3.f;
    return s;
}

// A square of two triangles: 4 vertices, as a user's template mesh file.
void writeTemplate(const std::string& path) {
    writeBytes(path,
               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
}

}  // namespace

TEST(ConvertCommand, ChainsThroughEveryFormatLosslessly) {
    ScratchDir dir("convert");
    const auto s = sample(6, 4);
    writeSequenceNpy(dir.file("in.npy"), s);
    writeTemplate(dir.file("neutral.obj"));
    const std::vector<std::pair<std::string, std::string>> steps = {
        {"in.npy", "a.pc2"}, {"a.pc2", "b.mdd"}, {"b.mdd", "frames/face_####.obj"}, {"frames", "out.npy"}};
    for (const auto& [from, to] : steps) {
        SCOPED_TRACE(from + " -> " + to);
        const auto r = runCli(dir, {"convert", dir.file(from), dir.file(to), "--template", dir.file("neutral.obj")});
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("wrote " + dir.file(to)), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("6 frames x 4 vertices"), std::string::npos) << r.out;
    }
    EXPECT_EQ(readSequenceNpy(dir.file("out.npy"), 30.0).data, s.data);
    EXPECT_EQ(readBytes(dir.file("out.npy")), readBytes(dir.file("in.npy")));  // byte-identical npy
    EXPECT_EQ(dir.names("frames").size(), 6u);
    const std::string frame = readBytes(dir.path() / "frames" / "face_0001.obj");
    EXPECT_NE(frame.find("\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n"), std::string::npos) << frame;
}

TEST(ConvertCommand, FrameRangeAndRate) {
    ScratchDir dir("convert");
    writeSequenceNpy(dir.file("in.npy"), sample(10, 2));
    auto r = runCli(dir, {"convert", dir.file("in.npy"), dir.file("part.mdd"), "--frames", "2:5", "--fps", "50"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto mdd = readSequence(dir.file("part.mdd"));
    EXPECT_EQ(mdd.frames, 3u);
    EXPECT_EQ(mdd.fps, 50.0);
    const auto s = sample(10, 2);
    EXPECT_EQ(mdd.data, std::vector<float>(s.frame(2), s.frame(5)));
    r = runCli(dir, {"convert", dir.file("in.npy"), dir.file("tail.npy"), "--frames", "7:"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readSequence(dir.file("tail.npy")).frames, 3u);
    r = runCli(dir, {"convert", dir.file("in.npy"), dir.file("bad.npy"), "--frames", "5:5"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("selects no frames"), std::string::npos) << r.err;
    r = runCli(dir, {"convert", dir.file("in.npy"), dir.file("bad.npy"), "--frames", "x"});
    EXPECT_EQ(r.status, 1);
    EXPECT_FALSE(fs::exists(dir.file("bad.npy")));
}

TEST(ConvertCommand, ObjOutputNeedsAMatchingTemplate) {
    ScratchDir dir("convert");
    writeSequenceNpy(dir.file("in.npy"), sample(3, 5));
    auto r = runCli(dir, {"convert", dir.file("in.npy"), dir.file("objs")});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("--template"), std::string::npos) << r.err;
    writeTemplate(dir.file("neutral.obj"));
    r = runCli(dir, {"convert", dir.file("in.npy"), dir.file("objs"), "--template", dir.file("neutral.obj")});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(dir.file("in.npy")), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("has 5 vertices per frame, the template has 4"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.file("objs")));
    EXPECT_EQ(dir.names(), (std::vector<std::string>{"in.npy", "neutral.obj"}));
}

TEST(ConvertCommand, BrokenInputLeavesTheExistingOutputUntouched) {
    ScratchDir dir("convert");
    writeSequenceNpy(dir.file("good.npy"), sample(2, 2));
    const std::string whole = readBytes(dir.file("good.npy"));
    writeBytes(dir.file("broken.npy"), whole.substr(0, whole.size() - 8));
    writeBytes(dir.file("out.pc2"), "previous export");
    const auto r = runCli(dir, {"convert", dir.file("broken.npy"), dir.file("out.pc2")});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(dir.file("broken.npy") + ": truncated data"), std::string::npos) << r.err;
    EXPECT_EQ(readBytes(dir.file("out.pc2")), "previous export");
    EXPECT_EQ(dir.names(), (std::vector<std::string>{"broken.npy", "good.npy", "out.pc2"}));
    const auto missing = runCli(dir, {"convert", dir.file("nope.pc2"), dir.file("x.npy")});
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find(dir.file("nope.pc2")), std::string::npos) << missing.err;
}

TEST(ConvertCommand, UsageErrorsAndHelp) {
    ScratchDir dir("convert");
    auto r = runCli(dir, {"convert", "--help"});
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("usage: parley-cli convert IN OUT"), std::string::npos);
    EXPECT_NE(r.out.find("--template MESH"), std::string::npos);
    r = runCli(dir, {"convert", dir.file("only.npy")});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("needs an input and an output"), std::string::npos) << r.err;
    r = runCli(dir, {"convert", "a.npy", "b.npy", "--bogus"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
}
