// Characters from other tools (glTF, Collada) through assimp: every mesh merged in node order,
// placed by its node transforms, one group per node, materials and per-corner UVs kept, vertices
// split only by a UV seam merged back into one. The files are written by the tests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "ScratchDir.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"

using namespace parley;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace {

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t chunk = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
        if (i + 1 < bytes.size()) chunk |= std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 2]);
        const std::size_t n = bytes.size() - i;
        out += digits[(chunk >> 18) & 63];
        out += digits[(chunk >> 12) & 63];
        out += n > 1 ? digits[(chunk >> 6) & 63] : '=';
        out += n > 2 ? digits[chunk & 63] : '=';
    }
    return out;
}

// A glTF buffer under construction: each append is one buffer view and one accessor.
class GltfBuffer {
public:
    template <typename T>
    int add(const std::vector<T>& values, const char* type, int componentType, const std::string& minMax = "") {
        const std::size_t offset = bytes_.size();
        bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
        while (bytes_.size() % 4) bytes_ += '\0';
        const int components = std::string(type) == "VEC3" ? 3 : std::string(type) == "VEC2" ? 2 : 1;
        const int index = int(views_.size());
        views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                         ",\"byteLength\":" + std::to_string(values.size() * sizeof(T)) + "}");
        accessors_.push_back(
            "{\"bufferView\":" + std::to_string(index) + ",\"componentType\":" + std::to_string(componentType) +
            ",\"count\":" + std::to_string(values.size() / components) + ",\"type\":\"" + type + "\"" + minMax + "}");
        return index;
    }
    std::string json() const {
        auto list = [](const std::vector<std::string>& items) {
            std::string out;
            for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
            return "[" + out + "]";
        };
        return "\"buffers\":[{\"byteLength\":" + std::to_string(bytes_.size()) +
               ",\"uri\":\"data:application/octet-stream;base64," + base64(bytes_) +
               "\"}],\"bufferViews\":" + list(views_) + ",\"accessors\":" + list(accessors_);
    }

private:
    std::string bytes_;
    std::vector<std::string> views_, accessors_;
};

constexpr int kFloat = 5126, kUShort = 5123;

// Two meshes on two nodes: "Face", a quad whose two triangles meet at a UV seam (6 glTF
// vertices on 4 positions), at the origin; "Eye_L", a triangle, translated by (1, 2, 3) inside a
// "Head" node translated by (0, 10, 0).
std::string twoPartGltf() {
    GltfBuffer buffer;
    const int facePositions = buffer.add<float>({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", kFloat,
                                                ",\"min\":[0,0,0],\"max\":[1,1,0]");
    const int faceUvs = buffer.add<float>({0, 0, 1, 0, 1, 1, 0.5f, 0.5f, 0.75f, 0.75f, 0, 1}, "VEC2", kFloat);
    const int faceIndices = buffer.add<std::uint16_t>({0, 1, 2, 3, 4, 5}, "SCALAR", kUShort);
    const int eyePositions =
        buffer.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", kFloat, ",\"min\":[0,0,0],\"max\":[1,1,0]");
    const int eyeUvs = buffer.add<float>({0, 0, 1, 0, 0, 1}, "VEC2", kFloat);
    const int eyeIndices = buffer.add<std::uint16_t>({0, 1, 2}, "SCALAR", kUShort);
    auto primitive = [](int positions, int uvs, int indices, int material) {
        return "{\"attributes\":{\"POSITION\":" + std::to_string(positions) + ",\"TEXCOORD_0\":" + std::to_string(uvs) +
               "},\"indices\":" + std::to_string(indices) + ",\"material\":" + std::to_string(material) + "}";
    };
    return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0,1]}],"
           "\"nodes\":[{\"name\":\"Face\",\"mesh\":0},{\"name\":\"Head\",\"translation\":[0,10,0],\"children\":[2]},"
           "{\"name\":\"Eye_L\",\"mesh\":1,\"translation\":[1,2,3]}],"
           "\"meshes\":[{\"name\":\"FaceMesh\",\"primitives\":[" +
           primitive(facePositions, faceUvs, faceIndices, 0) + "]},{\"name\":\"EyeMesh\",\"primitives\":[" +
           primitive(eyePositions, eyeUvs, eyeIndices, 1) +
           "]}],"
           "\"materials\":[{\"name\":\"skin\"},{\"name\":\"eye\"}]," +
           buffer.json() + "}";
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

TEST(AssimpImport, GltfPartsArePlacedGroupedAndKeepTheirUvSeams) {
    ScratchDir dir("assimp");
    const std::string path = dir.file("character.gltf");
    writeBytes(path, twoPartGltf());
    const Mesh m = readMesh(path);

    // The face's seam vertices are one vertex each again (4, not 6); the eye adds 3.
    ASSERT_EQ(m.vertexCount(), 7u);
    EXPECT_EQ(std::vector<float>(m.positions.begin(), m.positions.begin() + 12),
              (std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}));
    // Head (0, 10, 0) then Eye_L (1, 2, 3): the eye sits at (1, 12, 3).
    EXPECT_EQ(std::vector<float>(m.positions.begin() + 12, m.positions.end()),
              (std::vector<float>{1, 12, 3, 2, 12, 3, 1, 13, 3}));
    EXPECT_THAT(m.faceVertices, ElementsAre(0, 1, 2, 0, 2, 3, 4, 5, 6));

    ASSERT_TRUE(m.hasGroups());
    EXPECT_THAT(m.groupNames, ElementsAre("Face", "Eye_L"));
    EXPECT_THAT(m.faceGroup, ElementsAre(0, 0, 1));
    ASSERT_TRUE(m.hasMaterials());
    EXPECT_THAT(m.materialNames, ElementsAre("skin", "eye"));
    EXPECT_THAT(m.faceMaterial, ElementsAre(0, 0, 1));

    // Per-corner UVs: the two corners on vertex 0 keep their own UVs. assimp turns glTF's
    // top-left UV origin into OBJ's bottom-left one (v -> 1 - v).
    ASSERT_TRUE(m.hasUvs());
    auto uvOf = [&m](std::size_t corner) {
        const std::uint32_t i = m.faceUvs[corner];
        return std::vector<float>{m.uvs[2 * i], m.uvs[2 * i + 1]};
    };
    EXPECT_EQ(uvOf(0), (std::vector<float>{0, 1}));
    EXPECT_EQ(uvOf(3), (std::vector<float>{0.5f, 0.5f}));
    EXPECT_EQ(uvOf(4), (std::vector<float>{0.75f, 0.25f}));
    EXPECT_EQ(uvOf(5), (std::vector<float>{0, 0}));
    EXPECT_NE(m.faceUvs[0], m.faceUvs[3]);

    // Through Parley's OBJ export and back, nothing of it is lost.
    writeMesh(dir.file("character.obj"), m);
    const Mesh back = readMesh(dir.file("character.obj"));
    EXPECT_EQ(back.positions, m.positions);
    EXPECT_EQ(back.faceVertices, m.faceVertices);
    EXPECT_EQ(back.uvs, m.uvs);
    EXPECT_EQ(back.faceUvs, m.faceUvs);
    EXPECT_EQ(back.groupNames, m.groupNames);
    EXPECT_EQ(back.faceGroup, m.faceGroup);
    EXPECT_EQ(back.materialNames, m.materialNames);
    EXPECT_EQ(back.faceMaterial, m.faceMaterial);
}

TEST(AssimpImport, ColladaPolygonsKeepTheirNodeTransformAndName) {
    ScratchDir dir("assimp");
    const std::string path = dir.file("jaw.dae");
    // Collada lists corners, not shared vertices; assimp gives one vertex per corner, merged back.
    writeBytes(path, R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="jaw-mesh" name="jaw">
      <mesh>
        <source id="jaw-pos">
          <float_array id="jaw-pos-array" count="15">0 0 0 1 0 0 1 1 0 0 1 0 0.5 2 0</float_array>
          <technique_common>
            <accessor source="#jaw-pos-array" count="5" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="jaw-verts"><input semantic="POSITION" source="#jaw-pos"/></vertices>
        <polylist count="2">
          <input semantic="VERTEX" source="#jaw-verts" offset="0"/>
          <vcount>4 3</vcount>
          <p>0 1 2 3 3 2 4</p>
        </polylist>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">
      <node id="Jaw" name="Jaw" type="NODE">
        <translate>0 -1 0.5</translate>
        <instance_geometry url="#jaw-mesh"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
)");
    const Mesh m = readMesh(path);
    ASSERT_EQ(m.vertexCount(), 5u);
    EXPECT_EQ(m.positions, (std::vector<float>{0, -1, 0.5f, 1, -1, 0.5f, 1, 0, 0.5f, 0, 0, 0.5f, 0.5f, 1, 0.5f}));
    EXPECT_THAT(m.faceStart, ElementsAre(0, 4, 7));  // the quad stays a quad
    EXPECT_THAT(m.faceVertices, ElementsAre(0, 1, 2, 3, 3, 2, 4));
    EXPECT_THAT(m.groupNames, ElementsAre("Jaw"));
    EXPECT_FALSE(m.hasUvs());
}

TEST(AssimpImport, BrokenAndEmptyScenesAreErrorsNamingTheFile) {
    ScratchDir dir("assimp");
    writeBytes(dir.file("broken.gltf"), "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [");
    EXPECT_THAT(errorOf(dir.file("broken.gltf")), HasSubstr("broken.gltf: cannot import ("));
    writeBytes(dir.file("empty.gltf"),
               R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"Camera"}]})");
    EXPECT_THAT(errorOf(dir.file("empty.gltf")), ::testing::AllOf(HasSubstr("empty.gltf: "), HasSubstr("no meshes")));
    writeBytes(dir.file("noise.fbx"), std::string("\x01\x02\x03 definitely not fbx"));
    EXPECT_THAT(errorOf(dir.file("noise.fbx")), HasSubstr("noise.fbx: cannot import ("));
}
