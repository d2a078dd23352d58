// Inputs the libFuzzer targets (tests/fuzz) found crashing, hanging or misreading a parser, each
// kept here so the fix stays: every one must end in a parley::Error naming the file. The zip case
// is undefined behaviour only UBSan sees (build with the asan-ubsan preset).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>

#include "ErrorOf.h"
#include "ScratchDir.h"
#include "base/ZipRecordCheck.h"
#include "parley/base/MeshIO.h"
#include "parley/base/SequenceIO.h"
#include "parley/base/WeightsTable.h"

using namespace parley;
using parley::test::errorOf;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::HasSubstr;

namespace {

const char* kPlyBody =
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

// The error of reading `text` as the PLY file `name` in `dir`; every such error names the file.
std::string plyError(const ScratchDir& dir, const std::string& name, const std::string& text) {
    const std::string path = dir.file(name);
    writeBytes(path, text);
    const std::string message = errorOf([&] { readMesh(path); });
    EXPECT_THAT(message, HasSubstr(path));
    return message;
}

// Each header (after "ply") with three vertices and a face must be refused with its problem.
void expectPlyHeaderProblems(const ScratchDir& dir, std::initializer_list<std::pair<const char*, const char*>> cases) {
    const std::string vertex = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
    for (const auto& [header, problem] : cases)
        EXPECT_THAT(plyError(dir, "bad-header.ply", "ply\n" + std::string(header) + vertex + kPlyBody),
                    HasSubstr(problem))
            << header;
}

// ply-fuzz: OpenMesh appends a property to the last element without checking there is one.
TEST(FuzzFindings, PlyPropertyBeforeAnyElementIsAnErrorNotACrash) {
    ScratchDir dir("fuzz-finding");
    EXPECT_THAT(plyError(dir, "early-property.ply",
                         std::string("ply\nformat ascii 1.0\nproperty double z\nelement vertex 3\nproperty float x\n"
                                     "property float y\n") +
                             kPlyBody),
                HasSubstr("a property comes before any element"));
}

// ply-fuzz: OpenMesh's header loop never ends when the file runs out before end_header, also
// when the magic is upper case (which OpenMesh accepts and the check used to skip).
TEST(FuzzFindings, PlyHeaderWithoutEndHeaderIsAnErrorNotAHang) {
    ScratchDir dir("fuzz-finding");
    for (const char* magic : {"ply", "PLY"})
        EXPECT_THAT(
            plyError(dir, std::string("no-end-") + magic + ".ply",
                     std::string(magic) + "\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\n"),
            HasSubstr("no end_header line"))
            << magic;
}

// ply-fuzz: a header line OpenMesh's >> cannot read hung it too: a version that is not a number
// or overflows its float, an unknown keyword, a stray word after a count.
TEST(FuzzFindings, PlyHeaderLinesOpenMeshCannotParseAreErrorsNotHangs) {
    ScratchDir dir("fuzz-finding");
    expectPlyHeaderProblems(
        dir, {
                 {"format ascii ly\n", "the format line must be 'format TYPE VERSION'"},
                 {"format ascii 1888888888888888888888888888888888888888888888888888.0\n", "(version 1.0)"},
                 {"format ascii 1.0\nelemenuble y\n", "unknown header line 'elemenuble y'"},
                 {"format binary_little_endian 1.0\nproperter\n", "unknown header line 'properter'"},
                 {"format ascii 1.0\nelement vertex 3 junk\n", "unexpected 'junk'"},
             });
}

TEST(FuzzFindings, PlyWithoutAKnownFormatIsAnError) {
    ScratchDir dir("fuzz-finding");
    EXPECT_THAT(plyError(dir, "no-format.ply",
                         std::string("ply\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n") +
                             kPlyBody),
                HasSubstr("corrupt ply header (no format line)"));
}

// ply-fuzz (2026-12-16 campaign): a second format line. OpenMesh read the file by the first
// (ASCII), the check by the last (binary), so an ASCII vertex count of 8.9e14 passed unchecked
// and OpenMesh ran out of memory reserving the vertices.
TEST(FuzzFindings, PlyWithTwoFormatLinesIsAnErrorNotAMemoryBomb) {
    ScratchDir dir("fuzz-finding");
    EXPECT_THAT(plyError(dir, "two-formats.ply",
                         std::string("ply\nformat ascii 1.0\nformat binary_little_endian 1.0\nelement vertex "
                                     "888888888888883\nproperty float x\nproperty float y\nproperty float z\n") +
                             kPlyBody),
                HasSubstr("more than one format line"));
}

// ply-fuzz: the walk stopped at the faces, as OpenMesh's data reading does, but OpenMesh's header
// reading loops over every element's count: 5.6e17 items of an element after the faces hung it
// and grew its memory past 2 GB.
TEST(FuzzFindings, PlyElementAfterTheFacesWithAHugeCountIsAnErrorNotAHang) {
    ScratchDir dir("fuzz-finding");
    const std::string faceFirst =
        "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int vertex_indices\n";
    const std::string faceData("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00", 13);
    EXPECT_THAT(plyError(dir, "huge-after-faces.ply",
                         faceFirst + "element extra 555555555555575559\nproperty uchar v\nend_header\n" + faceData),
                HasSubstr("element 'extra' declares 555555555555575559 items; 13 bytes of data follow"));
    EXPECT_THAT(plyError(dir, "empty-element.ply", faceFirst + "element extra 7\nend_header\n" + faceData),
                HasSubstr("element 'extra' has 7 items but no properties"));
}

// ply-fuzz (2026-12-17 campaign): OpenMesh reads an obj_info line's words as header keywords,
// wherever they stand. An 'element' there (the fuzzer's 'obj_info element') hung it, growing its
// memory without end; a 'property' crashed it. Ordinary obj_info lines still read.
TEST(FuzzFindings, PlyObjInfoHoldingAHeaderKeywordIsAnErrorNotAHangOrACrash) {
    ScratchDir dir("fuzz-finding");
    expectPlyHeaderProblems(
        dir, {
                 {"format ascii 1.0\nobj_info element\n",
                  "obj_info line 'obj_info element' holds the header keyword 'element'"},
                 {"format ascii 1.0\nobj_info made by element data\n", "holds the header keyword 'element'"},
                 {"format ascii 1.0\nobj_info a b c property\n", "holds the header keyword 'property'"},
                 {"format ascii 1.0\nobj_info x end_header\n", "holds the header keyword 'end_header'"},
                 {"format ascii 1.0\nobj_info format binary_big_endian 1.0\n", "holds the header keyword 'format'"},
             });
    const std::string vertex = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
    const std::string path = dir.file("fine.ply");
    writeBytes(path, "ply\nformat ascii 1.0\nobj_info num_cols 640\ncomment element property\n" + vertex + kPlyBody);
    EXPECT_EQ(readMesh(path).vertexCount(), 3u);
}

// zip-fuzz: an archive with an empty directory made the check memcpy from a null pointer.
TEST(FuzzFindings, ZipWithAnEmptyDirectoryPassesTheSizeCheck) {
    std::string endRecord = "PK\x05\x06";
    endRecord.append(18, '\0');
    EXPECT_NO_THROW(checkZipRecordSizes("empty.zip", endRecord.data(), endRecord.size()));
}

// framepattern-fuzz: the N of %0Nd was accumulated in an int before its limit was checked.
TEST(FuzzFindings, FramePatternWithAHugeWidthIsAnErrorNotAnOverflow) {
    const std::string pattern = "frames/face_%0444444444444d.obj";
    const std::string message = errorOf([&] { readObjSequence(pattern); });
    EXPECT_THAT(message, HasSubstr(pattern));
    EXPECT_THAT(message, HasSubstr("frame pattern must use %d or %0Nd"));
}

// weightscsv-fuzz: evenly spaced times far apart gave a rate that rounded to 0 fps.
TEST(FuzzFindings, WeightsTableWhoseTimesRoundToZeroFpsIsAnError) {
    ScratchDir dir("fuzz-finding");
    const std::string path = dir.file("slow.csv");
    writeBytes(path, "time,e0_lips\n0,0.5\n66666667,0.25\n");
    const std::string message = errorOf([&] { readWeightsTable(path); });
    EXPECT_THAT(message, HasSubstr(path));
    EXPECT_THAT(message, HasSubstr("gives no usable frame rate"));
}

// Found reading the weights readers for the fuzz targets' finiteness invariant: a weight beyond
// a float's range became inf (a double-to-float cast that C++ leaves undefined).
TEST(FuzzFindings, WeightsBeyondAFloatsRangeAreErrors) {
    ScratchDir dir("fuzz-finding");
    const std::string csv = dir.file("huge.csv");
    writeBytes(csv, "time,e0_lips\n0,1e300\n");
    EXPECT_THAT(errorOf([&] { readWeightsTable(csv); }), HasSubstr("weight '1e300' is beyond a float's range"));
    const std::string json = dir.file("huge.json");
    writeBytes(json, R"({"fps": 30, "elements": [{"name": "e0_lips", "weights": [0, -1e300]}]})");
    const std::string message = errorOf([&] { readWeightsTable(json); });
    EXPECT_THAT(message, HasSubstr(json));
    EXPECT_THAT(message, HasSubstr("element 'e0_lips' weight 1"));
}

}  // namespace

// An MDD whose first frame time is -inf read as a 0 fps cache (found by the CI fuzz step): frame
// times must be finite and give a positive rate.
TEST(FuzzFindings, MddWithAnInfiniteFrameTimeIsAnError) {
    ScratchDir dir("fuzz-mdd");
    const std::string path = dir.file("inf.mdd");
    auto be32 = [](std::string& out, std::uint32_t v) {
        for (int i = 3; i >= 0; --i) out.push_back(char((v >> (8 * i)) & 0xff));
    };
    std::string b;
    be32(b, 2);                                        // frames
    be32(b, 1);                                        // points
    be32(b, 0xff800000u);                              // time of frame 0: -inf
    be32(b, 0x40a00000u);                              // time of frame 1: 5.0
    for (int i = 0; i < 6; ++i) be32(b, 0x3f800000u);  // 2 frames x 1 point x xyz = 1.0
    writeBytes(path, b);
    EXPECT_THAT(errorOf([&] { readMdd(path); }), HasSubstr(path + ": frame time 0 is not a finite number"));
}
