// Writes the seed corpora of the fuzz targets: `parley-fuzz-seeds DATA_DIR OUT_DIR` fills
// OUT_DIR/<target>/ with the small fixtures of tests/data and with files made on the spot by
// Parley's own writers, plus a few hand-made variants the writers never produce (ASCII PLY/STL,
// negative OBJ indices, zip64). Seeds stay small: libFuzzer mutates faster on short inputs.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"
#include "parley/base/RegionMask.h"
#include "parley/base/SequenceIO.h"
#include "parley/base/WeightsTable.h"
#include "parley/character/CharacterFile.h"
#include "parley/hubert/SafeTensors.h"

namespace fs = std::filesystem;
using namespace parley;

namespace {

fs::path gOut;

std::string seed(const std::string& target, const std::string& name) {
    fs::create_directories(gOut / target);
    return (gOut / target / name).string();
}

void text(const std::string& target, const std::string& name, const std::string& bytes) {
    std::ofstream(seed(target, name), std::ios::binary) << bytes;
}

// Fixtures under 16 kB from DATA_DIR/sub with the extension.
void fixtures(const fs::path& data, const std::string& sub, const std::string& ext, const std::string& target) {
    for (const auto& entry : fs::directory_iterator(data / sub))
        if (entry.path().extension() == ext && entry.file_size() < 16384)
            fs::copy_file(entry.path(), seed(target, entry.path().filename().string()),
                          fs::copy_options::overwrite_existing);
}

void put(std::string& out, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
}

// A stored (uncompressed) zip of the given records; with `zip64`, the end record points to a
// zip64 end record and locator, as torch.save writes them for large archives.
std::string zipOf(const std::vector<std::pair<std::string, std::string>>& records, bool zip64) {
    std::string out, directory;
    for (const auto& [name, content] : records) {
        const std::size_t local = out.size();
        put(out, 0x04034b50, 4);
        put(out, 20, 2), put(out, 0, 2), put(out, 0, 2), put(out, 0, 4), put(out, 0, 4);  // version..crc
        put(out, content.size(), 4), put(out, content.size(), 4);
        put(out, name.size(), 2), put(out, 0, 2);
        out += name + content;
        put(directory, 0x02014b50, 4);
        put(directory, 20, 2), put(directory, 20, 2), put(directory, 0, 2), put(directory, 0, 2);
        put(directory, 0, 4), put(directory, 0, 4);  // time/date, crc
        put(directory, content.size(), 4), put(directory, content.size(), 4);
        put(directory, name.size(), 2), put(directory, 0, 2), put(directory, 0, 2);
        put(directory, 0, 2), put(directory, 0, 2), put(directory, 0, 4);  // disk, attributes
        put(directory, local, 4);
        directory += name;
    }
    const std::size_t directoryOffset = out.size();
    out += directory;
    if (zip64) {
        const std::size_t recordOffset = out.size();
        put(out, 0x06064b50, 4), put(out, 44, 8), put(out, 45, 2), put(out, 45, 2), put(out, 0, 4), put(out, 0, 4);
        put(out, records.size(), 8), put(out, records.size(), 8);
        put(out, directory.size(), 8), put(out, directoryOffset, 8);
        put(out, 0x07064b50, 4), put(out, 0, 4), put(out, recordOffset, 8), put(out, 1, 4);
    }
    put(out, 0x06054b50, 4), put(out, 0, 2), put(out, 0, 2);
    put(out, zip64 ? 0xffff : records.size(), 2), put(out, zip64 ? 0xffff : records.size(), 2);
    put(out, zip64 ? 0xffffffff : directory.size(), 4), put(out, zip64 ? 0xffffffff : directoryOffset, 4);
    put(out, 0, 2);
    return out;
}

std::string wavOf(std::uint32_t declaredData, std::size_t presentData, bool listChunk) {
    std::string out = "RIFF";
    put(out, 36 + declaredData, 4);
    out += "WAVEfmt ";
    put(out, 16, 4), put(out, 1, 2), put(out, 1, 2), put(out, 16000, 4), put(out, 32000, 4), put(out, 2, 2),
        put(out, 16, 2);
    if (listChunk) out += std::string("LIST\x05\0\0\0INFOx\0", 14);  // odd size: padded
    out += "data";
    put(out, declaredData, 4);
    for (std::size_t i = 0; i < presentData; ++i) out.push_back(char(i * 37));
    return out;
}

Mesh quadMesh() {
    Mesh m;
    m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5f, 0.5f, 1};
    m.addFace({0, 1, 2, 3});
    m.addFace({0, 1, 4});
    m.uvs = {0, 0, 1, 0, 1, 1, 0, 1, 0.5f, 0.5f};
    m.faceUvs = {0, 1, 2, 3, 0, 1, 4};
    m.groupNames = {"face", "nose"};
    m.faceGroup = {0, 1};
    m.materialNames = {"skin"};
    m.faceMaterial = {0, 0};
    m.materialLibrary = "head.mtl";
    return m;
}

void writeSeeds(const fs::path& data) {
    fixtures(data, "npy", ".npy", "npy-fuzz");
    const std::vector<float> values = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17};
    writeNpy(seed("npy-fuzz", "t2x9.npy"), values.data(), {2, 9});
    writeNpy(seed("npy-fuzz", "t3x2x3.npy"), values.data(), {3, 2, 3});

    VertexSequence s;
    s.frames = 2, s.vertices = 3, s.fps = 25, s.data = values;
    writePc2(seed("pc2-fuzz", "two.pc2"), s, 1.f);
    writeMdd(seed("mdd-fuzz", "two.mdd"), s);
    s.frames = 1, s.data.resize(9);
    writePc2(seed("pc2-fuzz", "one.pc2"), s);
    writeMdd(seed("mdd-fuzz", "one.mdd"), s);

    const Mesh mesh = quadMesh();
    writeMesh(seed("obj-fuzz", "quad.obj"), mesh);
    const std::string objText =
        "# hand-made\nmtllib a.mtl\no head\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.2 0.3 0.4\nv +0 1e-3 -2.5E2\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\ng jaw\nusemtl skin\nf 1/1/1 2/2/1 3/3/1\nf -1 -2 -3\n"
        "s off\nf 1//1 3//1 4//1\nl 1 2\n";
    text("obj-fuzz", "hand.obj", objText);
    fs::copy_file(seed("obj-fuzz", "quad.obj"), seed("objsequence-fuzz", "quad.obj"),
                  fs::copy_options::overwrite_existing);
    text("objsequence-fuzz", "hand.obj", objText);
    text("objsequence-fuzz", "tabs.obj", "v\t1\t2\t3\r\n  v 4 5 6 7\nvt 1 2\nv -1 -2 -3\n");

    writeMesh(seed("off-fuzz", "quad.off"), mesh);
    text("off-fuzz", "comments.off", "OFF\n# a comment\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
    text("off-fuzz", "colour.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n");
    text("off-fuzz", "normals.off", "NOFF\n3 1 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2 1 0 0\n");

    writeMesh(seed("ply-fuzz", "quad.ply"), mesh);
    text("ply-fuzz", "ascii.ply",
         "ply\nformat ascii 1.0\ncomment hand-made\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nproperty float s\nproperty float t\nelement face 2\n"
         "property list uchar int vertex_indices\nend_header\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n"
         "3 0 1 2\n3 0 2 3\n");
    text("ply-fuzz", "colour.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
         "property list uint8 uint32 vertex_index\nend_header\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n"
         "3 0 1 2\n");

    writeMesh(seed("stl-fuzz", "quad.stl"), mesh);
    text("stl-fuzz", "ascii.stl",
         "solid hand\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
         "      vertex 1 1 0\n    endloop\n  endfacet\n  facet normal 0 0 1\n    outer loop\n"
         "      vertex 0 0 0\n      vertex 1 1 0\n      vertex 0 1 0\n    endloop\n  endfacet\nendsolid hand\n");

    fixtures(data, "pickle", ".pkl", "pickle-fuzz");

    hubert::writeSafeTensors(seed("safetensors-fuzz", "two.safetensors"),
                             {{"encoder.weight", {2, 3}, {1, 2, 3, 4, 5, 6}}, {"encoder.bias", {3}, {0.5f, -1, 2}}},
                             {{"format", "pt"}});
    hubert::writeSafeTensors(seed("safetensors-fuzz", "scalar.safetensors"), {{"s", {}, {7}}, {"empty", {0, 4}, {}}});

    const std::vector<std::pair<std::string, std::string>> records = {{
                                                                          "archive/data.pkl",
                                                                          "\x80\x02}q\x00.",
                                                                      },
                                                                      {"archive/data/0", std::string(16, '\x01')},
                                                                      {"archive/version", "3\n"}};
    text("zip-fuzz", "stored.zip", zipOf(records, false));
    text("zip-fuzz", "zip64.zip", zipOf(records, true));
    text("zip-fuzz", "empty.zip", zipOf({}, false));

    text("wav-fuzz", "whole.wav", wavOf(64, 64, false));
    text("wav-fuzz", "truncated.wav", wavOf(6400, 64, true));
    text("wav-fuzz", "streaming.wav", wavOf(0xFFFFFFFFu, 32, false));

    BlendShapeWeights w;
    w.names = {"e0_lips", "e1", "e2_brows"};
    w.frames = 3, w.fps = 30, w.values = {0, 0.5f, 1, 0.25f, -0.5f, 2, 1e-3f, 3, -1};
    writeWeightsTable(seed("weightscsv-fuzz", "weights.csv"), w);
    writeWeightsTable(seed("weightsjson-fuzz", "weights.json"), w, "clip.wav");
    text("weightscsv-fuzz", "quoted.csv", "# comment\ntime,\"e0_lips\",e5\n0,1,2\n0.04,3,4\r\n\n0.08,5,6\n");
    text("weightsjson-fuzz", "no-fps.json",
         "{\"time\": [0, 0.04, 0.08], \"elements\": [{\"name\": \"e3\", \"weights\": [1, 2, 3]}]}");

    text("datasetmanifest-fuzz", "splits.json",
         "{\"fps\": 30, \"splits\": {\"train\": [\"FaceTalk_1\", {\"subject\": \"S2\", \"sentences\": [1, 20]}],"
         " \"val\": {\"subjects\": [\"S3\", \"S4\"], \"sentences\": [21, 30]}, \"test\": []}}");
    text("datasetmanifest-fuzz", "fps.json", "{\"fps\": 25.5}");

    writeIndexList(seed("indexlist-fuzz", "written.txt"), {0, 3, 17, 18, 5022});
    text("indexlist-fuzz", "brackets.txt", "[1, 2; 3]\n+4\t5\r\n[6,7,]");

    for (const char* p : {"frames/face_####.obj", "face_%04d.obj", "out/%d.obj", "a_#.OBJ", "x/y/take2_##_v1.obj"})
        text("framepattern-fuzz", std::to_string(std::hash<std::string>()(p) % 100000) + ".txt", p);

    // A character of one quad bound to a template of two triangles, with a jaw vertex and a part.
    character::CharacterBinding b;
    b.target = quadMesh();
    b.sourceRest = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    b.registered = b.sourceRest;
    b.sourceTriangles = {0, 1, 2, 0, 2, 3};
    for (std::size_t v = 0; v < b.target.vertexCount(); ++v) {
        character::VertexBinding vb;
        vb.triangle = std::uint32_t(v % 2);
        vb.barycentric[0] = 0.5f, vb.barycentric[1] = 0.25f, vb.barycentric[2] = 0.25f;
        vb.normalOffset = 0.01f * float(v);
        b.bindings.push_back(vb);
        b.motion.push_back(v == 3 ? character::PartMotion::Jaw : character::PartMotion::Surface);
    }
    b.jawVertices = {2};
    b.parts.push_back({"jaw", character::PartMotion::Jaw, "name 'jaw'", 1});
    b.modelFingerprint = "seed";
    character::writeCharacter(seed("characterfile-fuzz", "quad.parleychar"), b);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: parley-fuzz-seeds DATA_DIR OUT_DIR\n";
        return 2;
    }
    gOut = argv[2];
    try {
        writeSeeds(argv[1]);
    } catch (const std::exception& e) {
        std::cerr << "parley-fuzz-seeds: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
