// Dataset folders: both layouts, kind detection (VOCASET / BIWI / synthetic / custom), the
// standard splits, frame stride, masks, clips with a missing half, and clear errors.
#include "parley/base/Dataset.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "ScratchDir.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"

using namespace parley;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kVertices = 4;

Mesh tetrahedron(float offset = 0.f) {
    Mesh m;
    m.positions = {offset, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    m.addFace({0, 1, 2});
    m.addFace({0, 1, 3});
    m.addFace({1, 2, 3});
    m.addFace({0, 2, 3});
    return m;
}

// Frame t, vertex v, coordinate c = 100 t + 10 v + c, so the stride can be checked exactly.
void writeClipVertices(const fs::path& path, std::size_t frames, std::size_t vertices = kVertices) {
    VertexSequence s(frames, vertices, 30.0);
    for (std::size_t t = 0; t < frames; ++t)
        for (std::size_t v = 0; v < vertices; ++v)
            for (int c = 0; c < 3; ++c) s.frame(t)[3 * v + c] = float(100 * t + 10 * v + c);
    writeSequenceNpy(path.string(), s);
}

void writeClipAudio(const fs::path& path) { writeWav(path.string(), std::vector<float>(1600, 0.1f), 16000); }

// A FaceFormer-layout folder with per-subject template meshes in templates/.
void makeFaceFormer(const fs::path& root, const std::vector<std::string>& subjects,
                    const std::vector<std::string>& sentences, std::size_t frames = 7) {
    fs::create_directories(root / "wav");
    fs::create_directories(root / "vertices_npy");
    fs::create_directories(root / "templates");
    for (const auto& s : subjects) {
        writeMesh((root / "templates" / (s + ".obj")).string(), tetrahedron());
        for (const auto& sentence : sentences) {
            writeClipAudio(root / "wav" / (s + "_" + sentence + ".wav"));
            writeClipVertices(root / "vertices_npy" / (s + "_" + sentence + ".npy"), frames);
        }
    }
}

std::set<std::string> names(const std::vector<ClipRef>& clips) {
    std::set<std::string> out;
    for (const auto& c : clips) out.insert(c.subject + "/" + c.sentence);
    return out;
}

std::string openError(const fs::path& root) {
    try {
        Dataset::open(root.string());
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(Dataset, VocasetLayoutStandardSplitsAndStride) {
    ScratchDir dir("dataset");
    const std::vector<std::string> subjects = {"FaceTalk_170728_03272_TA", "FaceTalk_170811_03275_TA",
                                               "FaceTalk_170809_00138_TA"};
    makeFaceFormer(dir.path(), subjects, {"sentence01", "sentence21", "sentence40"});
    const Dataset d = Dataset::open(dir.path().string());
    EXPECT_EQ(d.kind(), DatasetKind::Vocaset);
    EXPECT_EQ(d.kindName(), "VOCASET");
    EXPECT_EQ(d.layout(), DatasetLayout::FaceFormer);
    EXPECT_DOUBLE_EQ(d.fps(), 30.0);
    EXPECT_EQ(d.frameStride(), 2);
    EXPECT_DOUBLE_EQ(d.sourceFps(), 60.0);
    EXPECT_EQ(d.vertexCount(), kVertices);
    EXPECT_EQ(d.subjects().size(), 3u);
    EXPECT_EQ(d.clips().size(), 9u);
    EXPECT_TRUE(d.warnings().empty());
    // Subject names with underscores split correctly from the sentence.
    EXPECT_EQ(d.clips().front().subject, "FaceTalk_170728_03272_TA");
    EXPECT_EQ(d.clips().front().sentence, "sentence01");
    EXPECT_EQ(names(d.splits().train),
              (std::set<std::string>{"FaceTalk_170728_03272_TA/sentence01", "FaceTalk_170728_03272_TA/sentence21",
                                     "FaceTalk_170728_03272_TA/sentence40"}));
    EXPECT_EQ(names(d.splits().val),
              (std::set<std::string>{"FaceTalk_170811_03275_TA/sentence21", "FaceTalk_170811_03275_TA/sentence40"}));
    EXPECT_EQ(names(d.splits().test),
              (std::set<std::string>{"FaceTalk_170809_00138_TA/sentence21", "FaceTalk_170809_00138_TA/sentence40"}));
    EXPECT_THAT(d.splits().rule, HasSubstr("VOCASET"));

    // 7 frames at 60 fps -> frames 0, 2, 4, 6 at 30 fps.
    const VertexSequence s = d.loadVertices(d.clips().front());
    EXPECT_EQ(s.frames, 4u);
    EXPECT_DOUBLE_EQ(s.fps, 30.0);
    for (std::size_t t = 0; t < 4; ++t) EXPECT_EQ(s.frame(t)[3 * 2 + 1], float(100 * (2 * t) + 21));
    EXPECT_EQ(d.templateOf("FaceTalk_170811_03275_TA").faceCount(), 4u);
    EXPECT_THROW(d.templateOf("nobody"), Error);
}

TEST(Dataset, BiwiSplitsIncludingTheUnseenSubjectTest) {
    ScratchDir dir("dataset");
    makeFaceFormer(dir.path(), {"F2", "M3", "F1"}, {"e01", "e32", "e33", "e37", "e40"});
    const Dataset d = Dataset::open(dir.path().string());
    EXPECT_EQ(d.kind(), DatasetKind::Biwi);
    EXPECT_DOUBLE_EQ(d.fps(), 25.0);
    EXPECT_EQ(d.frameStride(), 1);
    EXPECT_EQ(names(d.splits().train), (std::set<std::string>{"F2/e01", "F2/e32", "M3/e01", "M3/e32"}));
    EXPECT_EQ(names(d.splits().val), (std::set<std::string>{"F2/e33", "M3/e33"}));
    EXPECT_EQ(names(d.splits().test), (std::set<std::string>{"F2/e37", "F2/e40", "M3/e37", "M3/e40"}));
    EXPECT_EQ(names(d.splits().testUnseen), (std::set<std::string>{"F1/e37", "F1/e40"}));
    EXPECT_EQ(d.loadVertices(d.clips().front()).frames, 7u);  // no stride at 25 fps

    DatasetOptions options;
    options.biwiUnseenTest = true;
    const Dataset unseen = Dataset::open(dir.path().string(), options);
    EXPECT_EQ(names(unseen.splits().test), (std::set<std::string>{"F1/e37", "F1/e40"}));
    EXPECT_EQ(unseen.splits().testUnseen.size(), 4u);
    EXPECT_THAT(unseen.splits().rule, HasSubstr("unseen"));
}

TEST(Dataset, TemplatesPickleWithTopologyFromASampleMesh) {
    ScratchDir dir("dataset");
    const fs::path root = dir.path();
    fs::create_directories(root / "wav");
    fs::create_directories(root / "vertices_npy");
    fs::copy_file(fs::path(PARLEY_TEST_DATA_DIR) / "pickle" / "templates_p2_py2.pkl", root / "templates.pkl");
    Mesh sample;  // 5 vertices, like the pickle's templates
    sample.positions.assign(15, 0.f);
    sample.addFace({0, 1, 2, 3});
    sample.addFace({2, 3, 4});
    writeMesh((root / "sample.ply").string(), sample);
    writeClipAudio(root / "wav" / "subjA_take1.wav");
    writeClipVertices(root / "vertices_npy" / "subjA_take1.npy", 3, 5);
    writeClipAudio(root / "wav" / "FaceTalk_170728_03272_TA_sentence02.wav");
    writeClipVertices(root / "vertices_npy" / "FaceTalk_170728_03272_TA_sentence02.npy", 3, 5);
    const Dataset d = Dataset::open(root.string());
    EXPECT_EQ(d.kind(), DatasetKind::Custom);  // not every subject is FaceTalk_*
    EXPECT_EQ(d.vertexCount(), 5u);
    EXPECT_THAT(d.templateSource(), HasSubstr("templates.pkl (faces from sample.ply)"));
    const Mesh& t = d.templateOf("subjA");
    EXPECT_EQ(t.faceCount(), 2u);
    EXPECT_FLOAT_EQ(t.positions[3 * 4 + 2], 10.f + 4 * 1.5f + 0.5f - 1.f);
    EXPECT_EQ(d.loadVertices(d.clips().back()).vertices, 5u);
}

TEST(Dataset, MissingHalvesAreSkippedWithWarnings) {
    ScratchDir dir("dataset");
    makeFaceFormer(dir.path(), {"F2"}, {"e01", "e02"});
    writeClipAudio(dir.path() / "wav" / "F2_e03.wav");                 // no vertices
    writeClipVertices(dir.path() / "vertices_npy" / "F2_e04.npy", 3);  // no audio
    writeClipAudio(dir.path() / "wav" / "Z9_e01.wav");                 // no such subject
    writeClipVertices(dir.path() / "vertices_npy" / "Z9_e01.npy", 3);
    writeBytes((dir.path() / "wav" / "notes.txt").string(), "ignored");
    const Dataset d = Dataset::open(dir.path().string());
    EXPECT_EQ(names(d.clips()), (std::set<std::string>{"F2/e01", "F2/e02"}));
    ASSERT_EQ(d.warnings().size(), 3u);
    EXPECT_THAT(d.warnings()[0], HasSubstr("wav/F2_e03.wav: no matching vertices in vertices_npy/"));
    EXPECT_THAT(d.warnings()[1], HasSubstr("vertices_npy/F2_e04.npy: no matching audio in wav/"));
    EXPECT_THAT(d.warnings()[2], HasSubstr("Z9_e01.wav: no template for its subject"));
}

TEST(Dataset, VertexCountDisagreeingWithTheTemplateNamesFileAndCounts) {
    ScratchDir dir("dataset");
    makeFaceFormer(dir.path(), {"F3"}, {"e01", "e02"});
    writeClipVertices(dir.path() / "vertices_npy" / "F3_e01.npy", 5, kVertices + 2);
    const Dataset d = Dataset::open(dir.path().string());
    // Found at open from the npy header (issue 15: `info` said "warnings: 0"), and skipped.
    EXPECT_EQ(names(d.clips()), (std::set<std::string>{"F3/e02"}));
    ASSERT_EQ(d.warnings().size(), 1u);
    EXPECT_THAT(d.warnings()[0], HasSubstr("F3_e01.npy: 6 vertices per frame, but the template of F3 has 4; skipped"));
    const ClipRef bad{"F3", "e01", (dir.path() / "wav" / "F3_e01.wav").string(),
                      (dir.path() / "vertices_npy" / "F3_e01.npy").string()};
    try {
        d.loadVertices(bad);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("F3_e01.npy: 6 vertices per frame, but the template of F3 has 4"));
    }
}

TEST(Dataset, PerSubjectLayoutWithTailSplitsAndManifestFps) {
    ScratchDir dir("dataset");
    const fs::path alice = dir.path() / "alice";
    fs::create_directories(alice);
    writeMesh((alice / "template.obj").string(), tetrahedron());
    writeMesh((alice / "other.ply").string(), tetrahedron(1));  // template.* wins over other meshes
    for (int i = 0; i < 10; ++i) {
        const std::string clip = "clip" + std::to_string(i);
        writeClipAudio(alice / (clip + ".wav"));
        writeClipVertices(alice / (clip + ".npy"), 4);
    }
    writeClipVertices(alice / "orphan.npy", 4);
    const fs::path bob = dir.path() / "bob";
    fs::create_directories(bob);
    writeMesh((bob / "bob_neutral.obj").string(), tetrahedron(2));  // the only mesh: the template
    writeClipAudio(bob / "hello.wav");
    writeClipVertices(bob / "hello.npy", 4);
    fs::create_directories(dir.path() / "masks");
    writeBytes((dir.path() / "masks" / "lips.txt").string(), "0, 1\n");
    writeBytes((dir.path() / "parley-dataset.json").string(), R"({"fps": 25, "captured_by": "ignored"})");

    const Dataset d = Dataset::open(dir.path().string());
    EXPECT_EQ(d.layout(), DatasetLayout::PerSubject);
    EXPECT_EQ(d.kind(), DatasetKind::Custom);
    EXPECT_EQ(d.subjects(), (std::vector<std::string>{"alice", "bob"}));
    EXPECT_EQ(d.clips().size(), 11u);
    EXPECT_DOUBLE_EQ(d.fps(), 25.0);
    EXPECT_FLOAT_EQ(d.templateOf("bob").positions[0], 2.f);
    EXPECT_FLOAT_EQ(d.templateOf("alice").positions[0], 0.f);
    ASSERT_EQ(d.warnings().size(), 1u);
    EXPECT_THAT(d.warnings()[0], HasSubstr("alice/orphan.npy: no matching audio file"));
    // alice: clip9 test, clip8 val, 8 train; bob has a single clip: train.
    EXPECT_EQ(names(d.splits().test), (std::set<std::string>{"alice/clip9"}));
    EXPECT_EQ(names(d.splits().val), (std::set<std::string>{"alice/clip8"}));
    EXPECT_EQ(d.splits().train.size(), 9u);
    EXPECT_THAT(d.masks().at("lips"), ElementsAre(0, 1));
    EXPECT_EQ(d.loadVertices(d.clips().front()).fps, 25.0);
}

TEST(Dataset, SyntheticCorpusManifestSplits) {
    ScratchDir dir("dataset");
    makeFaceFormer(dir.path(), {"spk00", "spk01"}, {"s001", "s002", "s003"});
    writeBytes((dir.path() / "parley-corpus.json").string(), R"({
        "generator": "parley-cli synth", "seed": 7, "fps": 30,
        "speakers": [{"name": "spk00", "style": {"amplitude": 1.2}}],
        "splits": {"train": ["spk00"],
                   "val": [{"subject": "spk01", "sentences": [1, 1]}],
                   "test": {"subjects": ["spk01"], "sentences": [2, 3]}}})");
    const Dataset d = Dataset::open(dir.path().string());
    EXPECT_EQ(d.kind(), DatasetKind::Synthetic);
    EXPECT_EQ(d.kindName(), "synthetic");
    EXPECT_DOUBLE_EQ(d.fps(), 30.0);
    EXPECT_EQ(names(d.splits().train), (std::set<std::string>{"spk00/s001", "spk00/s002", "spk00/s003"}));
    EXPECT_EQ(names(d.splits().val), (std::set<std::string>{"spk01/s001"}));
    EXPECT_EQ(names(d.splits().test), (std::set<std::string>{"spk01/s002", "spk01/s003"}));
    EXPECT_THAT(d.splits().rule, HasSubstr("parley-corpus.json"));
}

TEST(Dataset, MasksFromIndexListsAndFlamePickle) {
    ScratchDir dir("dataset");
    makeFaceFormer(dir.path(), {"F2"}, {"e01"});
    fs::create_directories(dir.path() / "regions");
    writeBytes((dir.path() / "regions" / "lve.txt").string(), "0,1,2");
    writeBytes((dir.path() / "fdd.txt").string(), "3");
    fs::create_directories(dir.path() / "masks");
    writeBytes((dir.path() / "masks" / "eyelids.txt").string(), "2 3");
    const Dataset d = Dataset::open(dir.path().string());
    EXPECT_THAT(d.masks().at("lips"), ElementsAre(0, 1, 2));
    EXPECT_THAT(d.masks().at("upper"), ElementsAre(3));
    EXPECT_THAT(d.masks().at("eyelids"), ElementsAre(2, 3));

    writeBytes((dir.path() / "masks" / "face.txt").string(), "0 1 2 3 4");  // 4 vertices only
    EXPECT_THAT(openError(dir.path()), HasSubstr("face.txt: line 1: vertex index 4 is out of range"));
    fs::remove(dir.path() / "masks" / "face.txt");
    // FLAME masks index 12 vertices: wrong for this 4-vertex dataset, and said so.
    fs::copy_file(fs::path(PARLEY_TEST_DATA_DIR) / "pickle" / "flame_masks_p4.pkl", dir.path() / "FLAME_masks.pkl");
    EXPECT_THAT(openError(dir.path()), HasSubstr("FLAME_masks.pkl: mask 'eye_region' refers to vertex 10 but the "
                                                 "templates have 4 vertices"));
}

TEST(Dataset, BrokenFoldersExplainWhatIsMissing) {
    ScratchDir dir("dataset");
    EXPECT_THAT(openError(dir.path() / "nope"), HasSubstr("nope: no such folder"));
    writeBytes(dir.file("file.txt"), "x");
    EXPECT_THAT(openError(dir.file("file.txt")), HasSubstr("not a folder"));
    fs::create_directories(dir.path() / "empty");
    EXPECT_THAT(openError(dir.path() / "empty"), HasSubstr("not a dataset"));
    fs::create_directories(dir.path() / "half" / "wav");
    EXPECT_THAT(openError(dir.path() / "half"), HasSubstr("has wav/ but no vertices_npy/"));
    fs::create_directories(dir.path() / "half" / "vertices_npy");
    EXPECT_THAT(openError(dir.path() / "half"), HasSubstr("expected templates.pkl or templates/"));
    fs::copy_file(fs::path(PARLEY_TEST_DATA_DIR) / "pickle" / "truncated.pkl", dir.path() / "half" / "templates.pkl");
    EXPECT_THAT(openError(dir.path() / "half"), HasSubstr("templates.pkl: truncated pickle"));

    makeFaceFormer(dir.path() / "nopairs", {"F2"}, {});
    writeClipAudio(dir.path() / "nopairs" / "wav" / "F2_e01.wav");
    EXPECT_THAT(openError(dir.path() / "nopairs"), HasSubstr("no complete clip"));

    makeFaceFormer(dir.path() / "mixed", {"F2", "F3"}, {"e01"});
    Mesh bigger = tetrahedron();
    bigger.positions.insert(bigger.positions.end(), {5, 5, 5});
    writeMesh((dir.path() / "mixed" / "templates" / "F3.obj").string(), bigger);
    EXPECT_THAT(openError(dir.path() / "mixed"),
                HasSubstr("templates disagree on the vertex count: F2 has 4, F3 has 5"));

    makeFaceFormer(dir.path() / "badjson", {"F2"}, {"e01"});
    writeBytes((dir.path() / "badjson" / "parley-corpus.json").string(), "{ not json");
    EXPECT_THAT(openError(dir.path() / "badjson"), HasSubstr("parley-corpus.json: not valid JSON"));
}
