// Hostile mesh files (issue 15): counts that cannot fit in the file, negative counts, faces that
// claim billions of corners, non-numeric data where a reader would loop on a failed stream. Each
// must be a parley::Error naming the file, found before anything large is allocated: a reader
// that believed the counts would take seconds and gigabytes (or throw std::bad_alloc, which
// fails these tests), so every case is also timed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>

#include "ScratchDir.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"

using namespace parley;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::HasSubstr;

namespace {

// Writes `bytes` as `name`, reads it, and returns the error (failing if there is none or it is slow).
std::string hostile(const ScratchDir& dir, const std::string& name, const std::string& bytes) {
    const std::string path = dir.file(name);
    writeBytes(path, bytes);
    const auto start = std::chrono::steady_clock::now();
    std::string message = "no error";
    try {
        readMesh(path);
    } catch (const Error& e) {
        message = e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 1.0) << name << " took " << seconds << " s";
    EXPECT_THAT(message, HasSubstr(path + ": ")) << name;
    return message;
}

template <typename T>
std::string raw(T value) {
    std::string out(sizeof(T), '\0');
    std::memcpy(out.data(), &value, sizeof(T));
    return out;
}

const std::string kPlyVertexHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";

}  // namespace

TEST(MeshHostileFiles, OffCountsBeyondTheFileOrNegativeAreRejected) {
    ScratchDir dir("hostile");
    // The file: 12 bytes claiming a million vertices.
    EXPECT_THAT(hostile(dir, "million.off", "OFF\n1000000\n"), HasSubstr("vertex, face and edge counts"));
    EXPECT_THAT(hostile(dir, "claims.off", "OFF\n1000000 1 0\n0 0 0\n"),
                HasSubstr("header declares 1000000 vertices and 1 faces, more than the file's"));
    EXPECT_THAT(hostile(dir, "faces.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                HasSubstr("corrupt or truncated off mesh"));
    EXPECT_THAT(hostile(dir, "negative.off", "OFF\n-1 -1 0\n"), HasSubstr("negative vertex count -1"));
    EXPECT_THAT(hostile(dir, "negface.off", "OFF\n3 -2 0\n0 0 0\n1 0 0\n0 1 0\n"), HasSubstr("negative face count"));
    // One face claiming four billion corners, and a corner count that is not a number.
    EXPECT_THAT(hostile(dir, "corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"),
                HasSubstr("face 0 claims 4000000000 corners"));
    EXPECT_THAT(hostile(dir, "negcorners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n"),
                HasSubstr("face 0: '-3' is not a corner count"));
    // Non-numeric data would leave OpenMesh's stream failed and its loops running.
    EXPECT_THAT(hostile(dir, "word.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"),
                HasSubstr("vertex 1: 'x' is not a number"));
    EXPECT_THAT(hostile(dir, "index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 one 2\n"),
                HasSubstr("face 0: 'one' is not a vertex index"));
    // Binary OFF: counts are raw uint32s.
    EXPECT_THAT(
        hostile(dir, "binary.off",
                "OFF BINARY\n" + raw<std::uint32_t>(1000000000) + raw<std::uint32_t>(1) + raw<std::uint32_t>(0)),
        HasSubstr("header declares 1000000000 vertices"));
    std::string oneFace = "OFF BINARY\n" + raw<std::uint32_t>(3) + raw<std::uint32_t>(1) + raw<std::uint32_t>(0);
    for (int i = 0; i < 9; ++i) oneFace += raw<float>(float(i));
    EXPECT_THAT(hostile(dir, "bincorners.off", oneFace + raw<std::uint32_t>(0xffffffffu) + raw<std::uint32_t>(0)),
                HasSubstr("face 0 claims 4294967295 corners"));
}

TEST(MeshHostileFiles, PlyCountsBeyondTheFileOrNegativeAreRejected) {
    ScratchDir dir("hostile");
    const std::string faces = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    EXPECT_THAT(hostile(dir, "billion.ply",
                        "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                        "property float z\n" +
                            faces + "0 0 0\n"),
                HasSubstr("corrupt or truncated ply mesh (header declares 1000000000 vertices and 1 faces"));
    EXPECT_THAT(hostile(dir, "negative.ply", "ply\nformat ascii 1.0\nelement vertex -5\nproperty float x\n" + faces),
                HasSubstr("element 'vertex' has a negative count, -5"));
    EXPECT_THAT(hostile(dir, "word.ply", kPlyVertexHeader + faces + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"),
                HasSubstr("vertex 1: 'zero' is not a number"));
    EXPECT_THAT(hostile(dir, "asciilist.ply",
                        kPlyVertexHeader + "element face 1\nproperty list uint int vertex_indices\nend_header\n"
                                           "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"),
                HasSubstr("the data ends in face 0 of 1"));
    // Binary: exact sizes. A vertex element larger than the file, and a face list of 2^32-1 corners.
    const std::string binaryHeader =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
    std::string vertices;
    for (int i = 0; i < 9; ++i) vertices += raw<float>(float(i));
    std::string big = binaryHeader;
    big.replace(big.find("vertex 3"), 8, "vertex 4000000000");
    EXPECT_THAT(hostile(dir, "binvertices.ply", big + vertices),
                HasSubstr("bytes of data cannot hold 4000000000 vertex items of 12 bytes or more"));
    EXPECT_THAT(
        hostile(dir, "binlist.ply", binaryHeader + vertices + raw<std::uint32_t>(0xffffffffu) + raw<std::int32_t>(0)),
        HasSubstr("the data ends in face 0 of 1"));
    std::string signedList = binaryHeader;
    signedList.replace(signedList.find("list uint"), 9, "list int");
    EXPECT_THAT(hostile(dir, "binnegative.ply", signedList + vertices + raw<std::int32_t>(-3)),
                HasSubstr("face 0: negative list length"));
    // An element without properties would be read a billion times over zero bytes.
    EXPECT_THAT(
        hostile(dir, "empty.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nend_header\n"),
        HasSubstr("vertex 0: no properties"));
}

TEST(MeshHostileFiles, StlWithImpossibleCountsOrNonNumericVerticesIsRejected) {
    ScratchDir dir("hostile");
    std::string header(80, '\0');
    std::memcpy(header.data(), "binary", 6);
    EXPECT_THAT(hostile(dir, "count.stl", header + raw<std::uint32_t>(0xffffffffu)),
                HasSubstr("truncated binary STL (header declares 4294967295 triangles"));
    const std::string facet = "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n";
    EXPECT_THAT(hostile(dir, "word.stl", facet + "  vertex 1 two 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid x\n"),
                HasSubstr("line 5: a vertex needs three numeric coordinates, got 'vertex 1 two 0'"));
    EXPECT_THAT(hostile(dir, "nan.stl", facet + "  vertex 1 0 nan\n  vertex 0 1 0\n endloop\nendfacet\nendsolid x\n"),
                HasSubstr("line 5: a vertex needs three numeric coordinates"));
    EXPECT_THAT(hostile(dir, "short.stl", facet + "  vertex 1 0\n"), HasSubstr("three numeric coordinates"));
    EXPECT_THAT(hostile(dir, "cut.stl", facet),
                HasSubstr("truncated ASCII STL (the facet at line 3 ends after 1 vertices)"));
}

TEST(MeshHostileFiles, ObjIndicesBeyondRangeAreErrorsAndPointCloudsStillRead) {
    ScratchDir dir("hostile");
    EXPECT_THAT(hostile(dir, "huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999999\n"),
                HasSubstr("line 4: malformed face corner '99999999999999999999999'"));
    EXPECT_THAT(hostile(dir, "far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4000000000\n"),
                HasSubstr("line 4: vertex index 4000000000 is out of range"));
    EXPECT_THAT(hostile(dir, "uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n"),
                HasSubstr("texture coordinate index 2 is out of range"));
    // Only `v` lines: a point cloud, read as such (callers that need faces check for them).
    writeBytes(dir.file("points.obj"), "v 0 0 0\nv 1 0 0\n");
    const Mesh points = readMesh(dir.file("points.obj"));
    EXPECT_EQ(points.vertexCount(), 2u);
    EXPECT_EQ(points.faceCount(), 0u);
}

TEST(MeshHostileFiles, ValidFilesStillPassTheChecks) {
    ScratchDir dir("hostile");
    // ASCII OFF with colours and an extra vertex column, PLY with an extra element before faces.
    writeBytes(dir.file("color.off"),
               "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 9 9 9\n");
    EXPECT_EQ(readMesh(dir.file("color.off")).faceCount(), 1u);
    writeBytes(dir.file("extra.ply"), kPlyVertexHeader +
                                          "property uchar red\nelement material 1\nproperty float k\n"
                                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                          "0 0 0 1\n1 0 0 2\n0 1 0 3\n0.5\n3 0 1 2\n");
    const Mesh ply = readMesh(dir.file("extra.ply"));
    EXPECT_EQ(ply.vertexCount(), 3u);
}
