// Meshes: vertex order is sacred (masks and caches address vertices by index), polygons and
// per-corner UVs survive, and every format rejects broken files naming the file.
#include "parley/base/MeshIO.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ScratchDir.h"
#include "parley/base/Error.h"

using namespace parley;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;

namespace {

// A quad and two triangles over vertices listed in a deliberately scrambled order, plus one
// vertex (index 5) no face uses.
Mesh scrambledMesh() {
    Mesh m;
    m.positions = {1, 1, 0, 0, 0, 0, 2, 0.5f, 0.25f, 0, 1, 0, 1, 0, 0, 9, 9, 9, 2, 1.5f, -0.125f};
    m.addFace({1, 4, 0, 3});
    m.addFace({4, 2, 0});
    m.addFace({0, 2, 6});
    return m;
}

void expectSameGeometry(const Mesh& a, const Mesh& b) {
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.faceStart, b.faceStart);
    EXPECT_EQ(a.faceVertices, b.faceVertices);
}

std::string errorOf(const std::string& path) {
    try {
        readMesh(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(MeshIO, ObjKeepsOrderPolygonsUnreferencedVerticesAndCornerUvs) {
    ScratchDir dir("mesh");
    const std::string path = dir.file("face.obj");
    writeBytes(path,
               "# scrambled order, CRLF line ends, negative indices\r\n"
               "mtllib face.mtl\r\n"
               "v 1 1 0\r\nv 0 0 0\r\nv 2 0.5 0.25\r\nv 0 1 0\r\nv 1 0 0\r\nv 9 9 9 1.0\r\nv 2 1.5 -0.125\r\n"
               "vt 0 0\r\nvt 1 0\r\nvt 1 1\r\nvt 0 1\r\nvt 0.5 0.5\r\n"
               "vn 0 0 1\r\n"
               "g face\r\nusemtl skin\r\ns 1\r\n"
               "f 2/1/1 5/2/1 1/3/1 4/4/1\r\n"
               "f 5/2 3/5 1/3\r\n"
               "f -7/3 -5/5 -1/1\r\n");
    const Mesh m = readMesh(path);
    const Mesh expected = scrambledMesh();
    expectSameGeometry(m, expected);
    ASSERT_TRUE(m.hasUvs());
    EXPECT_EQ(m.uvs.size(), 10u);
    EXPECT_THAT(m.faceUvs, ElementsAre(0, 1, 2, 3, 1, 4, 2, 2, 4, 0));

    const std::string copy = dir.file("copy.obj");
    writeMesh(copy, m);
    const Mesh again = readMesh(copy);
    expectSameGeometry(again, m);
    EXPECT_EQ(again.uvs, m.uvs);
    EXPECT_EQ(again.faceUvs, m.faceUvs);
}

TEST(MeshIO, ObjGroupsMaterialsAndLibraryRoundTrip) {
    ScratchDir dir("mesh");
    const std::string path = dir.file("character.obj");
    // Blender-style: objects named by `o`, one with a `g` of its own; materials switch inside one
    // group and carry on across a group change, as OBJ's state rules say.
    writeBytes(path,
               "mtllib character.mtl\n"
               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 2 2\nv 3 2 2\nv 2 3 2\n"
               "o Head\nusemtl skin\nf 1 2 3\nusemtl lips\nf 2 4 3\n"
               "o Eyes\ng Eye_L\nf 5 6 7\n"
               "o Teeth_lower\nusemtl enamel\nf 5 7 6\n");
    const Mesh m = readMesh(path);
    EXPECT_EQ(m.materialLibrary, "character.mtl");
    ASSERT_TRUE(m.hasGroups());
    EXPECT_THAT(m.groupNames, ElementsAre("Head", "Eye_L", "Teeth_lower"));
    EXPECT_THAT(m.faceGroup, ElementsAre(0, 0, 1, 2));
    ASSERT_TRUE(m.hasMaterials());
    EXPECT_THAT(m.materialNames, ElementsAre("skin", "lips", "enamel"));
    EXPECT_THAT(m.faceMaterial, ElementsAre(0, 1, 1, 2));

    writeMesh(dir.file("copy.obj"), m);
    const std::string text = parley::test::readBytes(dir.file("copy.obj"));
    // Each statement only where the value changes.
    EXPECT_THAT(text, HasSubstr("mtllib character.mtl\n"));
    EXPECT_THAT(text, HasSubstr("g Head\nusemtl skin\nf 1 2 3\nusemtl lips\nf 2 4 3\ng Eye_L\nf 5 6 7\n"
                                "g Teeth_lower\nusemtl enamel\nf 5 7 6\n"));
    const Mesh back = readMesh(dir.file("copy.obj"));
    expectSameGeometry(back, m);
    EXPECT_EQ(back.groupNames, m.groupNames);
    EXPECT_EQ(back.faceGroup, m.faceGroup);
    EXPECT_EQ(back.materialNames, m.materialNames);
    EXPECT_EQ(back.faceMaterial, m.faceMaterial);
    EXPECT_EQ(back.materialLibrary, m.materialLibrary);

    // Faces before any name get OBJ's "default" group; a file without names has none at all.
    writeBytes(dir.file("partly.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng mouth\nf 1 3 2\n");
    const Mesh partly = readMesh(dir.file("partly.obj"));
    EXPECT_THAT(partly.groupNames, ElementsAre("mouth", "default"));
    EXPECT_THAT(partly.faceGroup, ElementsAre(1, 0));
    EXPECT_FALSE(partly.hasMaterials());
    writeMesh(dir.file("plain.obj"), scrambledMesh());
    EXPECT_FALSE(readMesh(dir.file("plain.obj")).hasGroups());
    EXPECT_EQ(parley::test::readBytes(dir.file("plain.obj")).find("\ng "), std::string::npos);
}

TEST(MeshIO, GroupAndMaterialIndicesMustBeInRange) {
    ScratchDir dir("mesh");
    Mesh m = scrambledMesh();
    m.groupNames = {"a"};
    m.faceGroup = {0, 0, 1};
    EXPECT_THAT([&] { writeMesh(dir.file("g.obj"), m); },
                ::testing::ThrowsMessage<Error>(HasSubstr("face 2 refers to group 1 but the mesh has 1")));
    m.faceGroup = {0, 0};
    EXPECT_THAT([&] { writeMesh(dir.file("g.obj"), m); },
                ::testing::ThrowsMessage<Error>(HasSubstr("group indices do not match the faces (2 for 3 faces)")));
    m.faceGroup.clear();
    m.faceMaterial = {0, 0, 0};
    EXPECT_THAT([&] { writeMesh(dir.file("m.obj"), m); },
                ::testing::ThrowsMessage<Error>(HasSubstr("face 0 refers to material 0 but the mesh has 0")));
    EXPECT_TRUE(dir.names().empty());
}

TEST(MeshIO, ObjWithoutUvsOnEveryCornerDropsThem) {
    ScratchDir dir("mesh");
    const std::string path = dir.file("half.obj");
    writeBytes(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\nf 2 4 3\n");
    const Mesh m = readMesh(path);
    EXPECT_EQ(m.faceCount(), 2u);
    EXPECT_FALSE(m.hasUvs());
}

TEST(MeshIO, PlyOffAndStlRoundTripInOrder) {
    ScratchDir dir("mesh");
    const Mesh m = scrambledMesh();
    for (const char* name : {"m.ply", "m.off", "m.PLY"}) {
        writeMesh(dir.file(name), m);
        expectSameGeometry(readMesh(dir.file(name)), m);
    }
    // STL stores triangles only and merges equal positions in first-seen order: a mesh whose
    // vertices appear in that order comes back identical after fan triangulation.
    Mesh tri;
    tri.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5f, 0.5f, 1};
    tri.addFace({0, 1, 2, 3});
    tri.addFace({1, 2, 4});
    writeMesh(dir.file("m.stl"), tri);
    const Mesh s = readMesh(dir.file("m.stl"));
    EXPECT_EQ(s.positions, tri.positions);
    EXPECT_THAT(s.faceVertices, ElementsAre(0, 1, 2, 0, 2, 3, 1, 2, 4));
    EXPECT_EQ(std::filesystem::file_size(dir.file("m.stl")), 84u + 3 * 50);
}

TEST(MeshIO, AsciiPlyKeepsNonManifoldFacesAndVertexUvs) {
    ScratchDir dir("mesh");
    const std::string path = dir.file("fan.ply");
    // Three triangles on one edge (0-1): OpenMesh's own mesh would drop one; a template must not.
    writeBytes(path,
               "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
               "property float s\nproperty float t\nelement face 3\nproperty list uchar int vertex_indices\n"
               "end_header\n"
               "0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n0 -1 0 0.5 0\n0 0 1 0.5 1\n5 5 5 0 0\n"
               "3 0 1 2\n3 1 0 3\n3 0 1 4\n");
    const Mesh m = readMesh(path);
    EXPECT_EQ(m.vertexCount(), 6u);
    EXPECT_THAT(m.faceVertices, ElementsAre(0, 1, 2, 1, 0, 3, 0, 1, 4));
    EXPECT_FLOAT_EQ(m.positions[3 * 5], 5.f);
    ASSERT_TRUE(m.hasUvs());
    EXPECT_EQ(m.faceUvs, m.faceVertices);
    EXPECT_FLOAT_EQ(m.uvs[2 * 3], 0.5f);
    EXPECT_FLOAT_EQ(m.uvs[2 * 4 + 1], 1.f);
}

TEST(MeshIO, BrokenFilesAreRejectedNamingTheFile) {
    ScratchDir dir("mesh");
    EXPECT_THAT(errorOf(dir.file("none.obj")), HasSubstr("none.obj: no such file"));
    writeBytes(dir.file("m.xyz"), "1 2 3\n");
    EXPECT_THAT(errorOf(dir.file("m.xyz")), HasSubstr("unsupported mesh format '.xyz'"));
    writeBytes(dir.file("range.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    EXPECT_THAT(errorOf(dir.file("range.obj")), HasSubstr("range.obj: line 4: vertex index 4 is out of range"));
    writeBytes(dir.file("bad.obj"), "v 0 0 zero\n");
    EXPECT_THAT(errorOf(dir.file("bad.obj")), HasSubstr("bad.obj: line 1: malformed vertex"));
    writeBytes(dir.file("two.obj"), "v 0 0 0\nv 1 0 0\nf 1 2\n");
    EXPECT_THAT(errorOf(dir.file("two.obj")), HasSubstr("fewer than 3 corners"));
    writeBytes(dir.file("empty.obj"), "# nothing here\n");
    EXPECT_THAT(errorOf(dir.file("empty.obj")), HasSubstr("empty.obj: mesh has no vertices"));
    writeBytes(dir.file("binary.obj"), std::string("v 0 0 0\n\0\x01\x02", 11));
    EXPECT_THAT(errorOf(dir.file("binary.obj")), HasSubstr("binary data"));
    writeBytes(dir.file("magic.ply"), "hello, I am not a ply file\n");
    EXPECT_THAT(errorOf(dir.file("magic.ply")), HasSubstr("magic.ply: not a readable ply mesh"));
    writeBytes(dir.file("magic.off"), "NOTOFF\n1 2 3\n");
    EXPECT_THAT(errorOf(dir.file("magic.off")), HasSubstr("magic.off: not a readable off mesh"));

    // A binary PLY cut short inside its face list.
    writeMesh(dir.file("whole.ply"), scrambledMesh());
    const std::string whole = parley::test::readBytes(dir.file("whole.ply"));
    writeBytes(dir.file("cut.ply"), whole.substr(0, whole.size() - 30));
    EXPECT_THAT(errorOf(dir.file("cut.ply")), HasSubstr("cut.ply: corrupt or truncated ply mesh"));
    // Binary STL and ASCII OFF cut short: OpenMesh stops quietly, the declared counts give it away.
    Mesh tri = scrambledMesh();
    writeMesh(dir.file("whole.stl"), tri);
    const std::string stl = parley::test::readBytes(dir.file("whole.stl"));
    writeBytes(dir.file("cut.stl"), stl.substr(0, stl.size() - 20));
    EXPECT_THAT(errorOf(dir.file("cut.stl")), HasSubstr("cut.stl: truncated binary STL (header declares 4 triangles"));
    writeBytes(dir.file("words.stl"), "this is not an stl");
    EXPECT_THAT(errorOf(dir.file("words.stl")), HasSubstr("words.stl: not a readable stl mesh"));
    writeBytes(dir.file("short.off"), "OFF\n4 1 0\n0 0 0\n1 0 0\n");
    EXPECT_THAT(errorOf(dir.file("short.off")),
                HasSubstr("short.off: corrupt or truncated off mesh (header declares 4 vertices and 1 faces"));
    // A PLY face that names a vertex beyond the vertex list.
    writeBytes(dir.file("face.ply"),
               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
               "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    EXPECT_THAT(errorOf(dir.file("face.ply")), HasSubstr("face.ply: face 0 refers to vertex 7 but the mesh has 3"));
}

TEST(MeshIO, WriteRejectsInvalidMeshesAndLeavesNoFile) {
    ScratchDir dir("mesh");
    Mesh bad = scrambledMesh();
    bad.faceVertices[0] = 42;
    EXPECT_THROW(writeMesh(dir.file("bad.obj"), bad), Error);
    EXPECT_THROW(writeMesh(dir.file("good.fbx"), scrambledMesh()), Error);
    EXPECT_TRUE(dir.names().empty());
    writeMesh(dir.file("keep.obj"), scrambledMesh());
    EXPECT_THROW(writeMesh(dir.file("keep.obj"), bad), Error);
    expectSameGeometry(readMesh(dir.file("keep.obj")), scrambledMesh());  // old file intact
}
