// Faces as something to draw: which face tables count as drawable, and borrowing the faces of a
// mesh of the same vertex order (a checkpoint's template that carries positions only).
#include <algorithm>
#include <gtest/gtest.h>

#include "parley/base/MeshFaces.h"

using namespace parley;

namespace {
// A unit quad as two triangles, with UVs, a group and a material.
Mesh quad() {
    Mesh m;
    m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    m.addFace({0, 1, 2});
    m.addFace({0, 2, 3});
    m.uvs = {0, 0, 1, 0, 1, 1, 0, 1};
    m.faceUvs = {0, 1, 2, 0, 2, 3};
    m.groupNames = {"face"};
    m.faceGroup = {0, 0};
    m.materialNames = {"skin"};
    m.faceMaterial = {0, 0};
    m.materialLibrary = "quad.mtl";
    return m;
}
}  // namespace

TEST(MeshFaces, AWellFormedMeshIsDrawable) {
    EXPECT_TRUE(hasDrawableFaces(quad()));
    Mesh polygon = quad();  // a quad face is as drawable as two triangles
    polygon.faceStart = {0, 4};
    polygon.faceVertices = {0, 1, 2, 3};
    EXPECT_TRUE(hasDrawableFaces(polygon));
}

TEST(MeshFaces, TablesThatCannotBeDrawnAreNot) {
    Mesh none = quad();
    clearFaces(none);
    EXPECT_FALSE(hasDrawableFaces(none));

    Mesh zeros = quad();  // a zero-filled face table: offsets fine, every corner vertex 0
    std::fill(zeros.faceVertices.begin(), zeros.faceVertices.end(), 0u);
    EXPECT_FALSE(hasDrawableFaces(zeros));

    Mesh shortFace = quad();  // a face of two corners
    shortFace.faceStart = {0, 2, 6};
    EXPECT_FALSE(hasDrawableFaces(shortFace));

    Mesh offsetsPastEnd = quad();
    offsetsPastEnd.faceStart.back() = 9;
    EXPECT_FALSE(hasDrawableFaces(offsetsPastEnd));

    Mesh notFromZero = quad();
    notFromZero.faceStart = {3, 6};
    EXPECT_FALSE(hasDrawableFaces(notFromZero));

    Mesh outOfRange = quad();  // a corner naming vertex 4 of four
    outOfRange.faceVertices[5] = 4;
    EXPECT_FALSE(hasDrawableFaces(outOfRange));
}

TEST(MeshFaces, ClearFacesKeepsThePositionsOnly) {
    Mesh m = quad();
    const auto positions = m.positions;
    clearFaces(m);
    EXPECT_EQ(m.positions, positions);
    EXPECT_EQ(m.faceCount(), 0u);
    EXPECT_TRUE(m.faceVertices.empty() && m.uvs.empty() && m.faceUvs.empty());
    EXPECT_TRUE(m.groupNames.empty() && m.faceGroup.empty() && m.materialNames.empty() && m.faceMaterial.empty());
    EXPECT_TRUE(m.materialLibrary.empty());
}

TEST(MeshFaces, BorrowsEverythingButThePositionsFromAMeshOfTheSameVertexCount) {
    const Mesh donor = quad();
    Mesh bare;  // the same four vertices, moved, with no faces
    bare.positions = {0, 0, 1, 2, 0, 1, 2, 2, 1, 0, 2, 1};
    const auto positions = bare.positions;
    ASSERT_TRUE(borrowFaces(bare, donor));
    EXPECT_EQ(bare.positions, positions);
    EXPECT_EQ(bare.faceStart, donor.faceStart);
    EXPECT_EQ(bare.faceVertices, donor.faceVertices);
    EXPECT_EQ(bare.uvs, donor.uvs);
    EXPECT_EQ(bare.faceUvs, donor.faceUvs);
    EXPECT_EQ(bare.groupNames, donor.groupNames);
    EXPECT_EQ(bare.faceGroup, donor.faceGroup);
    EXPECT_EQ(bare.materialNames, donor.materialNames);
    EXPECT_EQ(bare.faceMaterial, donor.faceMaterial);
    EXPECT_EQ(bare.materialLibrary, donor.materialLibrary);
    EXPECT_TRUE(hasDrawableFaces(bare));
}

TEST(MeshFaces, RefusesADonorOfAnotherVertexCount) {
    Mesh triangle;
    triangle.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    EXPECT_FALSE(borrowFaces(triangle, quad()));
    EXPECT_EQ(triangle.faceCount(), 0u);
    EXPECT_TRUE(triangle.uvs.empty());
}
