// `parley-cli info`: runs the real binary on files made here and checks what it prints and
// its exit status; errors must name the file and exit non-zero.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "CliRunner.h"
#include "ScratchDir.h"
#include "parley/base/Audio.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceIO.h"

using namespace parley;
using parley::test::ScratchDir;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

namespace {

using CliResult = parley::test::CliOutput;

CliResult info(const std::string& arguments) { return parley::test::runCliCombined("info " + arguments); }

std::string quoted(const std::string& path) { return "'" + path + "'"; }

Mesh quadMesh() {
    Mesh m;
    m.positions = {0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0.5f};
    m.addFace({0, 1, 2, 3});
    m.addFace({0, 2, 3});
    return m;
}

VertexSequence ramp(std::size_t frames, std::size_t vertices, double fps) {
    VertexSequence s(frames, vertices, fps);
    for (std::size_t i = 0; i < s.data.size(); ++i) s.data[i] = float(i) * 0.5f;
    return s;
}

}  // namespace

TEST(InfoCommand, DescribesAudio) {
    ScratchDir dir("cli-info");
    writeWav(dir.file("speech.wav"), std::vector<float>(24000, 0.25f), 16000);
    const CliResult r = info(quoted(dir.file("speech.wav")));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("type:        audio"));
    EXPECT_THAT(r.output, HasSubstr("format:      WAV PCM 16-bit"));
    EXPECT_THAT(r.output, HasSubstr("sample rate: 16000 Hz"));
    EXPECT_THAT(r.output, HasSubstr("channels:    1"));
    EXPECT_THAT(r.output, HasSubstr("duration:    1.500 s"));
}

// Several paths in one call (each CLI start loads libtorch, so the test keeps them few).
TEST(InfoCommand, DescribesMeshNpyAndPointCache) {
    ScratchDir dir("cli-info");
    writeMesh(dir.file("face.obj"), quadMesh());
    writeSequenceNpy(dir.file("clip.npy"), ramp(12, 4, 30));
    writePc2(dir.file("clip.pc2"), ramp(5, 3, 25));
    const CliResult r = info(quoted(dir.file("face.obj")) + " " + quoted(dir.file("clip.npy")) + " " +
                             quoted(dir.file("clip.pc2")) + " --fps 24");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("type:        mesh\nvertices:    4\n"
                                    "faces:       2 (1 triangles, 1 quads, 0 other)\nuvs:         no\n"));
    EXPECT_THAT(r.output, HasSubstr("bbox size:   2 1 0.5"));
    EXPECT_THAT(r.output, HasSubstr("shape:       (12, 12)\ndtype:       <f4\nnpy version: 1.0\n"
                                    "frames:      12\nvertices:    4\nduration:    0.500 s at 24 fps"));
    EXPECT_THAT(
        r.output,
        HasSubstr("type:        point cache (PC2)\nframes:      5\nvertices:    3\nfps:         24 (assumed: --fps)"));
}

TEST(InfoCommand, DescribesPicklesAndDatasets) {
    const std::string pickles = std::string(PARLEY_TEST_DATA_DIR) + "/pickle/";
    CliResult r = info(quoted(pickles + "templates_p2.pkl") + " " + quoted(pickles + "flame_masks_p4.pkl"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("type:        templates pickle\nsubjects:    2\nvertices:    5\n"));
    EXPECT_THAT(r.output, HasSubstr("masks:       eye_region (3), face (12), forehead (3), lips (3), upper (5)"));

    ScratchDir dir("cli-info");
    const fs::path root = dir.path() / "biwi";
    fs::create_directories(root / "wav");
    fs::create_directories(root / "vertices_npy");
    fs::create_directories(root / "templates");
    for (const char* subject : {"F2", "F1"}) {
        writeMesh((root / "templates" / (std::string(subject) + ".obj")).string(), quadMesh());
        for (const char* sentence : {"e01", "e33", "e37"}) {
            const std::string stem = std::string(subject) + "_" + sentence;
            writeWav((root / "wav" / (stem + ".wav")).string(), std::vector<float>(3200, 0.f), 16000);
            writeSequenceNpy((root / "vertices_npy" / (stem + ".npy")).string(), ramp(5, 4, 25));
        }
    }
    writeSequenceNpy((root / "vertices_npy" / "F2_e02.npy").string(), ramp(5, 4, 25));
    r = info(quoted(root.string()));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("type:        dataset"));
    EXPECT_THAT(r.output, HasSubstr("kind:        BIWI"));
    EXPECT_THAT(r.output, HasSubstr("subjects:    2"));
    EXPECT_THAT(r.output, HasSubstr("clips:       6"));
    EXPECT_THAT(r.output, HasSubstr("fps:         25"));
    EXPECT_THAT(r.output, HasSubstr("train:       1 clips"));
    EXPECT_THAT(r.output, HasSubstr("val:         1 clips"));
    EXPECT_THAT(r.output, HasSubstr("test:        1 clips"));
    EXPECT_THAT(r.output, HasSubstr("test unseen: 1 clips"));
    EXPECT_THAT(r.output, HasSubstr("warnings:    1"));
    EXPECT_THAT(r.output, HasSubstr("F2_e02.npy: no matching audio"));
}

TEST(InfoCommand, ErrorsNameTheFileAndExitNonZero) {
    ScratchDir dir("cli-info");
    CliResult r = info(quoted(dir.file("missing.wav")));
    EXPECT_EQ(r.status, 1);
    EXPECT_THAT(r.output, HasSubstr("missing.wav: no such file"));

    r = info(quoted(std::string(PARLEY_TEST_DATA_DIR) + "/pickle/truncated.pkl"));
    EXPECT_EQ(r.status, 1);
    EXPECT_THAT(r.output, HasSubstr("truncated.pkl: truncated pickle"));
    EXPECT_THAT(r.output, Not(HasSubstr("path:")));  // nothing half-printed before the error

    parley::test::writeBytes(dir.file("noise.bin"), "definitely not audio");
    r = info(quoted(dir.file("noise.bin")));
    EXPECT_EQ(r.status, 1);
    EXPECT_THAT(r.output, HasSubstr("noise.bin: not a readable audio file"));

    fs::create_directories(dir.path() / "empty");
    r = info(quoted((dir.path() / "empty").string()));
    EXPECT_EQ(r.status, 1);
    EXPECT_THAT(r.output, HasSubstr("not a dataset"));

    r = info("--bogus " + quoted(dir.file("x")));
    EXPECT_NE(r.status, 0);
    EXPECT_THAT(r.output, HasSubstr("--bogus"));
}

TEST(InfoCommand, DescribesAModelAndHowLocalItsElementsAre) {
    const std::string model = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";
    const CliResult r = info(quoted(model) + " --elements");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("type:        Parley model (.parleymodel)"));
    EXPECT_THAT(r.output, HasSubstr("elements:    64 (rows of W)"));
    EXPECT_THAT(r.output, HasSubstr("W locality:  a median element holds 90% of its magnitude on "));
    EXPECT_THAT(r.output, HasSubstr("% of W's magnitude lies outside the face mask"));
    EXPECT_THAT(r.output, HasSubstr("element 63:"));
    // The procedural head's rig measured the same way, for comparison.
    EXPECT_THAT(r.output, HasSubstr("rig reference: the corpus' rig controls, measured the same way: median "));
    // Heat maps of the used elements, largest first, each 1 at its peak.
    ScratchDir heat("info-heat");
    const CliResult h = info(quoted(model) + " --element-heat " + quoted(heat.file("maps")));
    ASSERT_EQ(h.status, 0) << h.output;
    EXPECT_THAT(h.output, HasSubstr("element heat:"));
    std::vector<std::string> maps;
    for (const auto& e : fs::directory_iterator(heat.file("maps"))) maps.push_back(e.path().filename().string());
    std::sort(maps.begin(), maps.end());
    ASSERT_GE(maps.size(), 8u);
    EXPECT_EQ(maps.front().rfind("element_00_e", 0), 0u) << maps.front();
    const parley::NpyArray first = parley::readNpy(heat.file("maps") + "/" + maps.front());
    ASSERT_EQ(first.shape.size(), 1u);
    EXPECT_EQ(first.shape[0], 5336u);
    EXPECT_FLOAT_EQ(*std::max_element(first.data.begin(), first.data.end()), 1.f);
    // A model file that is not one names itself.
    ScratchDir dir("info-model");
    const std::string bad = dir.file("broken.parleymodel");
    std::FILE* f = std::fopen(bad.c_str(), "wb");
    std::fputs("not a model", f);
    std::fclose(f);
    const CliResult e = info(quoted(bad));
    EXPECT_NE(e.status, 0);
    EXPECT_THAT(e.output, HasSubstr(bad));
}

TEST(InfoCommand, HelpDescribesEveryKind) {
    const CliResult r = info("--help");
    EXPECT_EQ(r.status, 0);
    EXPECT_THAT(r.output, HasSubstr("usage: parley-cli info FILE|DIR"));
    EXPECT_THAT(r.output, HasSubstr("dataset folder"));
    EXPECT_THAT(r.output, Not(HasSubstr("error")));
}
