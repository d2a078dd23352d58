// Vertex-sequence exports and readers: PC2/MDD headers checked byte by byte, OBJ sequences
// checked as text, every format round-tripped, broken input rejected with the file named, and
// cancelled/failed exports leaving the target as it was.
#include "parley/base/SequenceIO.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <filesystem>

#include "ScratchDir.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceResampling.h"

namespace fs = std::filesystem;
using namespace parley;
using parley::test::readBytes;
using parley::test::ScratchDir;
using parley::test::writeBytes;

namespace {

// Frame t, vertex v, axis k holds t + v / 4 + k / 8 (distinct, and short exact decimals).
VertexSequence sample(std::size_t frames, std::size_t vertices, double fps = 30.0) {
    VertexSequence s(frames, vertices, fps);
    for (std::size_t t = 0; t < frames; ++t)
        for (std::size_t v = 0; v < vertices; ++v)
            for (int k = 0; k < 3; ++k) s.frame(t)[3 * v + k] = float(t) + float(v) / 4.f + float(k) / 8.f;
    return s;
}

// A quad and a triangle over 4 vertices, with UVs.
Mesh quadAndTriangle() {
    Mesh m;
    m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    m.addFace({0, 1, 2, 3});
    m.addFace({0, 2, 1});
    m.uvs = {0, 0, 1, 0, 1, 1, 0, 1};
    m.faceUvs = {0, 1, 2, 3, 0, 2, 1};
    return m;
}

std::string hex(const std::string& bytes) {
    static const char* d = "0123456789abcdef";
    std::string out;
    for (unsigned char c : bytes) {
        out += d[c >> 4];
        out += d[c & 15];
    }
    return out;
}

template <typename F>
void expectError(F&& f, const std::string& path, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "expected an error containing '" << needle << "'";
    } catch (const Cancelled&) {
        ADD_FAILURE() << "unexpected cancel";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(path), std::string::npos) << m;
        EXPECT_NE(m.find(needle), std::string::npos) << m;
    }
}

}  // namespace

TEST(SequenceIO, Pc2HeaderIsExact) {
    ScratchDir dir("seqio");
    const auto s = sample(2, 3);
    writePc2(dir.file("a.pc2"), s, 5.0f);
    const std::string b = readBytes(dir.file("a.pc2"));
    ASSERT_EQ(b.size(), 32u + 2 * 3 * 12);
    // "POINTCACHE2\0", version 1, 3 points, start frame 5.0f, sample rate 1.0f, 2 samples (LE).
    EXPECT_EQ(hex(b.substr(0, 32)),
              "504f494e5443414348453200"
              "01000000"
              "03000000"
              "0000a040"
              "0000803f"
              "02000000");
    // Then frame 0 vertex 0: x = 0.0, y = 0.125f, z = 0.25f, little-endian.
    float y = 0.125f;
    EXPECT_EQ(b.substr(32, 4), std::string(4, '\0'));
    EXPECT_EQ(std::memcmp(b.data() + 36, &y, 4), 0);  // host is little-endian on every target we build
    const auto back = readPc2(dir.file("a.pc2"), 24.0, 3);
    EXPECT_EQ(back.frames, 2u);
    EXPECT_EQ(back.vertices, 3u);
    EXPECT_EQ(back.fps, 24.0);
    EXPECT_EQ(back.data, s.data);
}

TEST(SequenceIO, MddIsBigEndianWithFrameTimes) {
    ScratchDir dir("seqio");
    const auto s = sample(3, 2, 25.0);
    writeMdd(dir.file("a.mdd"), s);
    const std::string b = readBytes(dir.file("a.mdd"));
    ASSERT_EQ(b.size(), 8u + 3 * 4 + 3 * 2 * 12);
    // 3 frames, 2 points, times 0, 0.04, 0.08 s; then frame 0 vertex 0 = (0, 0.125, 0.25), all BE.
    EXPECT_EQ(hex(b.substr(0, 20)),
              "00000003"
              "00000002"
              "00000000"
              "3d23d70a"
              "3da3d70a");
    EXPECT_EQ(hex(b.substr(20, 12)),
              "00000000"
              "3e000000"
              "3e800000");
    const auto back = readMdd(dir.file("a.mdd"));
    EXPECT_EQ(back.fps, 25.0);
    EXPECT_EQ(back.data, s.data);
}

TEST(SequenceIO, MddKeepsFractionalRates) {
    ScratchDir dir("seqio");
    writeMdd(dir.file("ntsc.mdd"), sample(40, 1, 30000.0 / 1001.0));
    EXPECT_NEAR(readMdd(dir.file("ntsc.mdd")).fps, 29.97003, 1e-3);
    writeMdd(dir.file("one.mdd"), sample(1, 1, 60.0));
    EXPECT_EQ(readMdd(dir.file("one.mdd"), 12.0).fps, 12.0);  // a single frame has no rate
}

TEST(SequenceIO, Pc2ReaderRejectsBrokenFiles) {
    ScratchDir dir("seqio");
    writePc2(dir.file("good.pc2"), sample(2, 3));
    const std::string good = readBytes(dir.file("good.pc2"));
    auto variant = [&](const std::string& name, std::string bytes) {
        writeBytes(dir.file(name), bytes);
        return dir.file(name);
    };
    std::string magic = good;
    magic[0] = 'Q';
    const auto p1 = variant("magic.pc2", magic);
    expectError([&] { readPc2(p1); }, p1, "bad magic");
    const auto p2 = variant("short.pc2", good.substr(0, good.size() - 1));
    expectError([&] { readPc2(p2); }, p2, "truncated data");
    const auto p3 = variant("header.pc2", good.substr(0, 20));
    expectError([&] { readPc2(p3); }, p3, "truncated PC2 header");
    std::string version = good;
    version[12] = 2;
    const auto p4 = variant("v2.pc2", version);
    expectError([&] { readPc2(p4); }, p4, "version 2");
    std::string huge = good;
    huge[28] = '\xff';
    huge[29] = '\xff';
    huge[30] = '\xff';
    huge[31] = '\x7f';  // 2^31-1 samples: must not overflow the size check or allocate
    const auto p5 = variant("huge.pc2", huge);
    expectError([&] { readPc2(p5); }, p5, "truncated data");
    const auto p6 = variant("long.pc2", good + "x");
    expectError([&] { readPc2(p6); }, p6, "unexpected bytes");
    const auto p7 = dir.file("good.pc2");
    expectError([&] { readPc2(p7, 30.0, 5023); }, p7, "has 3 points, the template has 5023");
}

TEST(SequenceIO, MddReaderRejectsBrokenFiles) {
    ScratchDir dir("seqio");
    writeMdd(dir.file("good.mdd"), sample(3, 2));
    const std::string good = readBytes(dir.file("good.mdd"));
    writeBytes(dir.file("short.mdd"), good.substr(0, good.size() - 4));
    expectError([&] { readMdd(dir.file("short.mdd")); }, dir.file("short.mdd"), "truncated data");
    writeBytes(dir.file("tiny.mdd"), good.substr(0, 5));
    expectError([&] { readMdd(dir.file("tiny.mdd")); }, dir.file("tiny.mdd"), "truncated MDD header");
    std::string times = good;
    std::memcpy(times.data() + 12, good.data() + 8, 4);  // time of frame 1 = time of frame 0
    writeBytes(dir.file("times.mdd"), times);
    expectError([&] { readMdd(dir.file("times.mdd")); }, dir.file("times.mdd"), "not increasing");
    std::string negative = good;
    negative[0] = '\x80';
    writeBytes(dir.file("neg.mdd"), negative);
    expectError([&] { readMdd(dir.file("neg.mdd")); }, dir.file("neg.mdd"), "negative");
}

TEST(SequenceIO, ObjFramesCarryTheTemplatesFacesAndUvs) {
    ScratchDir dir("seqio");
    const Mesh m = quadAndTriangle();
    const auto s = sample(2, 4);
    writeObjSequence(dir.file("out"), "face", s, m);
    EXPECT_EQ(dir.names("out"), (std::vector<std::string>{"face_0001.obj", "face_0002.obj"}));
    const std::string expected =
        "# Parley vertex sequence frame\n"
        "v 1 1.125 1.25\nv 1.25 1.375 1.5\nv 1.5 1.625 1.75\nv 1.75 1.875 2\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "f 1/1 2/2 3/3 4/4\nf 1/1 3/3 2/2\n";
    EXPECT_EQ(readBytes(dir.path() / "out" / "face_0002.obj"), expected);

    Mesh plain = m;
    plain.uvs.clear();
    plain.faceUvs.clear();
    writeObjSequence(dir.file("plain"), "p", s, plain);
    const std::string text = readBytes(dir.path() / "plain" / "p_0001.obj");
    EXPECT_NE(text.find("\nf 1 2 3 4\nf 1 3 2\n"), std::string::npos) << text;
    EXPECT_EQ(text.find("vt"), std::string::npos);
}

TEST(SequenceIO, ObjFramesCarryTheTemplatesGroupsAndMaterials) {
    ScratchDir dir("seqio");
    Mesh m = quadAndTriangle();
    m.groupNames = {"Head", "Eye_L"};
    m.faceGroup = {0, 1};
    m.materialNames = {"skin"};
    m.faceMaterial = {0, 0};
    m.materialLibrary = "character.mtl";
    writeObjSequence(dir.file("out"), "face", sample(1, 4), m);
    const std::string text = readBytes(dir.path() / "out" / "face_0001.obj");
    EXPECT_EQ(text.rfind("# Parley vertex sequence frame\nmtllib character.mtl\nv ", 0), 0u) << text;
    EXPECT_NE(text.find("vt 0 1\ng Head\nusemtl skin\nf 1/1 2/2 3/3 4/4\ng Eye_L\nf 1/1 3/3 2/2\n"), std::string::npos)
        << text;
    const Mesh back = readMesh((dir.path() / "out" / "face_0001.obj").string());
    EXPECT_EQ(back.groupNames, m.groupNames);
    EXPECT_EQ(back.faceGroup, m.faceGroup);
    EXPECT_EQ(back.materialNames, m.materialNames);
    EXPECT_EQ(back.materialLibrary, m.materialLibrary);

    // A template whose group list does not match its faces is refused, not written half-right.
    m.faceGroup = {0};
    expectError([&] { writeObjSequence(dir.file("bad"), "face", sample(1, 4), m); }, dir.file("bad"),
                "group indices do not match the faces");
}

TEST(SequenceIO, ObjSequenceRoundTripsFloatsExactly) {
    ScratchDir dir("seqio");
    VertexSequence s(3, 4, 30.0);
    const float values[] = {1e-7f, -3.3333333f, 123456.79f, 0.1f, -0.f, 7.0e-3f};
    for (std::size_t i = 0; i < s.data.size(); ++i) s.data[i] = values[i % 6] * float(i + 1);
    writeObjSequence(dir.file("frames"), "head", s, quadAndTriangle());
    const auto back = readObjSequence(dir.file("frames"), 25.0, 4);
    EXPECT_EQ(back.frames, 3u);
    EXPECT_EQ(back.fps, 25.0);
    ASSERT_EQ(back.data.size(), s.data.size());
    EXPECT_EQ(std::memcmp(back.data.data(), s.data.data(), s.data.size() * 4), 0);
    // The same frames through the pattern spellings.
    EXPECT_EQ(readObjSequence(dir.file("frames/head_####.obj")).data, back.data);
    EXPECT_EQ(readObjSequence(dir.file("frames/head_%04d.obj")).data, back.data);
    EXPECT_EQ(readObjSequence(dir.file("frames/head.obj")).data, back.data);
}

TEST(SequenceIO, CancelledObjExportLeavesNothing) {
    ScratchDir dir("seqio");
    std::atomic<bool> cancel{false};
    int reports = 0;
    Progress progress(
        [&](double, const std::string&) {
            if (++reports == 2) cancel = true;
        },
        &cancel);
    EXPECT_THROW(writeObjSequence(dir.file("new"), "f", sample(5, 4), quadAndTriangle(), progress), Cancelled);
    EXPECT_TRUE(dir.names().empty()) << "no target folder, no staging folder";

    // Into an existing folder holding an earlier export: that export stays exactly as it was.
    writeObjSequence(dir.file("old"), "f", sample(3, 4), quadAndTriangle());
    const std::string before = readBytes(dir.path() / "old" / "f_0001.obj");
    cancel = false;
    reports = 0;
    auto moved = sample(5, 4);
    for (auto& x : moved.data) x += 100.f;
    EXPECT_THROW(writeObjSequence(dir.file("old"), "f", moved, quadAndTriangle(), progress), Cancelled);
    EXPECT_EQ(dir.names("old"), (std::vector<std::string>{"f_0001.obj", "f_0002.obj", "f_0003.obj"}));
    EXPECT_EQ(readBytes(dir.path() / "old" / "f_0001.obj"), before);
}

TEST(SequenceIO, ReexportReplacesStaleFramesButNotOtherFiles) {
    ScratchDir dir("seqio");
    writeObjSequence(dir.file("out"), "f", sample(4, 4), quadAndTriangle());
    writeBytes(dir.path() / "out" / "notes.txt", "keep me");
    writeBytes(dir.path() / "out" / "other_0009.obj", "v 0 0 0\n");
    writeObjSequence(dir.file("out"), "f", sample(2, 4), quadAndTriangle());
    EXPECT_EQ(dir.names("out"), (std::vector<std::string>{"f_0001.obj", "f_0002.obj", "notes.txt", "other_0009.obj"}));
}

TEST(SequenceIO, ObjReaderOrdersByFrameNumberAndRejectsGapsAndMismatches) {
    ScratchDir dir("seqio");
    fs::create_directory(dir.path() / "seq");
    // face_2.obj before face_10.obj although "face_10" sorts first as text.
    for (int n : {1, 2, 10, 3, 4, 5, 6, 7, 8, 9})
        writeBytes(dir.path() / "seq" / ("face_" + std::to_string(n) + ".obj"),
                   "# frame\nv " + std::to_string(n) + " 0 0\n  v\t0 +1.5 -2e-1 1.0\nvn 0 0 1\nf 1 2 1\n");
    const auto s = readObjSequence(dir.file("seq"));
    ASSERT_EQ(s.frames, 10u);
    ASSERT_EQ(s.vertices, 2u);
    for (std::size_t t = 0; t < 10; ++t) EXPECT_EQ(s.frame(t)[0], float(t + 1));
    EXPECT_EQ(s.frame(0)[4], 1.5f);
    EXPECT_EQ(s.frame(0)[5], -0.2f);
    EXPECT_EQ(readObjSequence(dir.file("seq/face_%d.obj")).frames, 10u);

    fs::remove(dir.path() / "seq" / "face_5.obj");
    expectError([&] { readObjSequence(dir.file("seq")); }, dir.file("seq"), "frame 5 is missing");
    writeBytes(dir.path() / "seq" / "face_5.obj", "v 5 0 0\n");
    expectError([&] { readObjSequence(dir.file("seq")); }, dir.file("seq/face_5.obj"),
                "has 1 vertices, but face_1.obj has 2");
    expectError([&] { readObjSequence(dir.file("seq/face_1.obj"), 30.0, 3); }, dir.file("seq/face_1.obj"),
                "has 2 vertices, the template has 3");
    writeBytes(dir.path() / "seq" / "face_5.obj", "v 5 0 0\nv 1 x 2\n");
    expectError([&] { readObjSequence(dir.file("seq")); }, dir.file("seq/face_5.obj"), "line 2: malformed vertex");
    writeBytes(dir.path() / "seq" / "face_5.obj", "v 5 0 0\nv 1 2 3\n");
    writeBytes(dir.path() / "seq" / "template.obj", "v 1 2 3\n");
    expectError([&] { readObjSequence(dir.file("seq")); }, dir.file("seq/template.obj"), "no frame number");
    expectError([&] { readObjSequence(dir.file("nowhere/nothing_####.obj")); }, "nothing_####.obj", "does not exist");
    expectError([&] { readObjSequence(dir.file("seq/none_####.obj")); }, "none_####.obj", "no OBJ frames found");
}

TEST(SequenceIO, WriteSequenceDispatchesAndAppliesRangeAndRate) {
    ScratchDir dir("seqio");
    const auto s = sample(5, 4, 30.0);
    SequenceWriteOptions range;
    range.firstFrame = 1;
    range.lastFrame = 3;
    range.fps = 50.0;
    range.startFrameNumber = 10;
    for (const char* name : {"r.npy", "r.pc2", "r.mdd", "objs/r_####.obj"}) {
        SCOPED_TRACE(name);
        const Mesh m = quadAndTriangle();
        writeSequence(dir.file(name), s, &m, range);
    }
    EXPECT_EQ(sequenceFormatFor("A.NPY"), SequenceFormat::Npy);
    EXPECT_EQ(sequenceFormatFor("x.Pc2"), SequenceFormat::Pc2);
    EXPECT_EQ(sequenceFormatFor("x.mdd"), SequenceFormat::Mdd);
    EXPECT_EQ(sequenceFormatFor("frames/"), SequenceFormat::ObjSequence);
    const std::vector<float> expected(s.frame(1), s.frame(3));
    EXPECT_EQ(readSequence(dir.file("r.npy"), 50.0, 4).data, expected);
    EXPECT_EQ(readSequence(dir.file("r.pc2"), 50.0, 4).data, expected);
    const auto mdd = readSequence(dir.file("r.mdd"), 10.0, 4);
    EXPECT_EQ(mdd.data, expected);
    EXPECT_EQ(mdd.fps, 50.0);
    EXPECT_EQ(dir.names("objs"), (std::vector<std::string>{"r_0011.obj", "r_0012.obj"}));
    EXPECT_EQ(readSequence(dir.file("objs")).data, expected);
    const std::string pc2 = readBytes(dir.file("r.pc2"));
    EXPECT_EQ(hex(pc2.substr(20, 4)), "00002041");  // start frame 10.0f

    // A folder name and "name.obj" both make numbered files.
    const Mesh m = quadAndTriangle();
    writeSequence(dir.file("cache"), s, &m);
    EXPECT_EQ(dir.names("cache").front(), "cache_0001.obj");
    writeSequence(dir.file("single/anim.obj"), s, &m);
    EXPECT_EQ(dir.names("single").back(), "anim_0005.obj");
    EXPECT_EQ(readSequence(dir.file("single/anim.obj")).frames, 5u);
}

TEST(SequenceIO, WriteSequenceRejectsBadRequestsWithoutWritingAnything) {
    ScratchDir dir("seqio");
    const auto s = sample(3, 4);
    SequenceWriteOptions bad;
    bad.firstFrame = 2;
    bad.lastFrame = 7;
    expectError([&] { writeSequence(dir.file("x.npy"), s, nullptr, bad); }, dir.file("x.npy"), "frame range 2:7");
    expectError([&] { writeSequence(dir.file("objs"), s, nullptr); }, dir.file("objs"), "needs a template");
    Mesh triangle;
    triangle.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    triangle.addFace({0, 1, 2});
    expectError([&] { writeSequence(dir.file("objs"), s, &triangle); }, "objs", "has 4 vertices, the template has 3");
    VertexSequence broken = s;
    broken.data.pop_back();
    expectError([&] { writeSequence(dir.file("b.pc2"), broken); }, dir.file("b.pc2"), "sequence holds");
    EXPECT_TRUE(dir.names().empty());
}

TEST(SequenceIO, ReadSequenceChecksTheTemplatesVertexCount) {
    ScratchDir dir("seqio");
    const auto s = sample(2, 4);
    const Mesh m = quadAndTriangle();
    for (const char* name : {"c.npy", "c.pc2", "c.mdd", "objs/c_####.obj"}) {
        SCOPED_TRACE(name);
        writeSequence(dir.file(name), s, &m);
        EXPECT_EQ(readSequence(dir.file(name), 30.0, 4).data, s.data);
        EXPECT_THROW(readSequence(dir.file(name), 30.0, 5), Error);
    }
}

TEST(SequenceIO, CancelledCacheExportKeepsThePreviousFile) {
    ScratchDir dir("seqio");
    writeBytes(dir.file("anim.pc2"), "previous");
    writeBytes(dir.file("anim.mdd"), "previous");
    std::atomic<bool> cancel{false};
    // Cancel as soon as the first chunk of frames has been written.
    Progress progress([&](double, const std::string&) { cancel = true; }, &cancel);
    for (const char* name : {"anim.pc2", "anim.mdd"}) {
        cancel = false;
        EXPECT_THROW(writeSequence(dir.file(name), sample(300, 2), nullptr, {}, progress), Cancelled);
        EXPECT_EQ(readBytes(dir.file(name)), "previous");
    }
    EXPECT_EQ(dir.names(), (std::vector<std::string>{"anim.mdd", "anim.pc2"}));
}

TEST(SequenceIO, MalformedFramePatternsAreRejected) {
    for (const char* bad : {"out/face_%s.obj", "out/face_%04.obj", "out/a_##_##.obj", "out/a_#%d.obj"}) {
        SCOPED_TRACE(bad);
        EXPECT_THROW(readObjSequence(bad), Error);
        const auto s = sample(1, 4);
        const Mesh m = quadAndTriangle();
        EXPECT_THROW(writeSequence(bad, s, &m), Error);
    }
    EXPECT_FALSE(fs::exists("out"));
}

// writeFrames is the GUI export's streamed path: a range, another rate and a per-frame map
// must give what cutting, resampleInTime and mapping the whole animation give.
TEST(SequenceIO, WriteFramesEqualsCuttingResamplingAndMappingTheWholeAnimation) {
    ScratchDir dir("seqio");
    const VertexSequence anim = sample(150, 4);  // more than one 64-frame chunk
    VertexSequence range(97, 4, 30.0);
    std::copy(anim.frame(20), anim.frame(117), range.data.begin());
    const VertexSequence expected = resampleInTime(range, 60.0);
    const std::string pc2 = dir.file("range.pc2");
    writeFrames(pc2, anim, 20, 117, 60.0, nullptr);
    const VertexSequence got = readPc2(pc2, 60.0);
    ASSERT_EQ(got.frames, expected.frames);
    EXPECT_EQ(got.frames, 194u);
    EXPECT_EQ(got.data, expected.data);

    // Onto a mesh of 2 vertices (the first two, doubled): every frame through the map.
    const std::string npy = dir.file("mapped.npy");
    writeFrames(
        npy, anim, 0, 150, 0, nullptr,
        [](const float* source, float* target) {
            for (int k = 0; k < 6; ++k) target[k] = 2 * source[k];
        },
        2);
    const VertexSequence mapped = readSequenceNpy(npy, 30.0);
    ASSERT_EQ(mapped.frames, 150u);
    ASSERT_EQ(mapped.vertices, 2u);
    EXPECT_EQ(mapped.frame(149)[5], 2 * anim.frame(149)[5]);

    EXPECT_THROW(writeFrames(dir.file("empty.pc2"), anim, 10, 10, 0, nullptr), Error);
    EXPECT_THROW(writeFrames(dir.file("past.pc2"), anim, 0, 151, 0, nullptr), Error);
    EXPECT_FALSE(fs::exists(dir.file("empty.pc2")));
}
