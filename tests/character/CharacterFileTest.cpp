// .parleychar round trips exactly and refuses damaged files with a message naming the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "CharacterFixtures.h"
#include "ScratchDir.h"
#include "parley/base/Error.h"
#include "parley/character/CharacterFile.h"
#include "parley/character/CharacterFitter.h"

namespace parley::test {
namespace {

const character::CharacterBinding& fitted() {
    static const character::CharacterBinding binding = [] {
        const synth::HeadModel head = synth::buildHead();
        const auto rig = character::sourceRigFor(head.mesh);
        DerivedTarget target = decimatedTarget(head.mesh, 1500);
        target.mesh.groupNames = {"Face"};
        target.mesh.faceGroup.assign(target.mesh.faceCount(), 0);
        moveInto(target.mesh, characterFrame());
        return character::fitCharacter(target.mesh, landmarksOnTarget(target.mesh, rig, characterFrame()), rig,
                                       quickFitOptions());
    }();
    return binding;
}

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string readError(const std::string& path) {
    try {
        character::readCharacter(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(CharacterFile, RoundTripsEveryField) {
    ScratchDir dir("charfile");
    const std::string path = dir.file("head.parleychar");
    const auto& b = fitted();
    character::writeCharacter(path, b);
    const auto r = character::readCharacter(path);
    EXPECT_EQ(r.target.positions, b.target.positions);
    EXPECT_EQ(r.target.faceVertices, b.target.faceVertices);
    EXPECT_EQ(r.target.groupNames, b.target.groupNames);
    EXPECT_EQ(r.target.faceGroup, b.target.faceGroup);
    EXPECT_EQ(r.registered, b.registered);
    EXPECT_EQ(r.sourceRest, b.sourceRest);
    EXPECT_EQ(r.jawVertices, b.jawVertices);
    ASSERT_EQ(r.bindings.size(), b.bindings.size());
    for (std::size_t v = 0; v < b.bindings.size(); ++v) {
        EXPECT_EQ(r.bindings[v].triangle, b.bindings[v].triangle);
        EXPECT_EQ(r.bindings[v].weight, b.bindings[v].weight);
        EXPECT_EQ(r.motion[v], b.motion[v]);
    }
    EXPECT_EQ(r.targetLandmarks.landmarks.size(), b.targetLandmarks.landmarks.size());
    EXPECT_DOUBLE_EQ(r.sourceToTarget.scale, b.sourceToTarget.scale);
    EXPECT_EQ(r.report.regions.size(), b.report.regions.size());
    // The same animation comes out of the file's binding.
    const VertexSequence motion = headPerformance(synth::buildHead(), 4);
    EXPECT_EQ(r.transfer(motion).data, b.transfer(motion).data);
}

TEST(CharacterFile, HeaderIsReadableJson) {
    ScratchDir dir("charfile");
    const std::string path = dir.file("head.parleychar");
    character::writeCharacter(path, fitted());
    const std::string bytes = bytesOf(path);
    EXPECT_EQ(bytes.rfind("PARLEYCHAR 1 ", 0), 0u);
    EXPECT_NE(bytes.find("\"landmarks\""), std::string::npos);
    EXPECT_NE(bytes.find("\"crc32\""), std::string::npos);
}

TEST(CharacterFile, FlippedBitInAnArrayIsACorruptionError) {
    ScratchDir dir("charfile");
    const std::string path = dir.file("head.parleychar");
    character::writeCharacter(path, fitted());
    std::string bytes = bytesOf(path);
    bytes[bytes.size() - 100] ^= 0x10;
    writeBytes(path, bytes);
    const std::string message = readError(path);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("corrupt"), std::string::npos) << message;
}

TEST(CharacterFile, TruncatedFileIsRefused) {
    ScratchDir dir("charfile");
    const std::string path = dir.file("head.parleychar");
    character::writeCharacter(path, fitted());
    const std::string bytes = bytesOf(path);
    for (std::size_t keep : {std::size_t(0), std::size_t(5), std::size_t(40), bytes.size() / 2, bytes.size() - 1}) {
        writeBytes(path, bytes.substr(0, keep));
        const std::string message = readError(path);
        EXPECT_NE(message.find(path), std::string::npos) << "kept " << keep << ": " << message;
    }
}

TEST(CharacterFile, OtherFilesAndNewerVersionsAreRefused) {
    ScratchDir dir("charfile");
    const std::string path = dir.file("x.parleychar");
    writeBytes(path, "v 0 0 0\nf 1 1 1\n");
    EXPECT_NE(readError(path).find("not a Parley character file"), std::string::npos);
    writeBytes(path, "PARLEYCHAR 9 2\n{}");
    EXPECT_NE(readError(path).find("version 9"), std::string::npos);
    writeBytes(path, "PARLEYCHAR 1 99999999999\n{}");
    EXPECT_NE(readError(path).find("truncated"), std::string::npos);
}

// Found by fuzzing (characterfile-fuzz): a file that is one line, without the newline that ends
// it, made the header's size wrap around and allocate 2^64 bytes (an exception naming nothing).
TEST(CharacterFile, AFileOfOneLineIsATruncatedHeader) {
    ScratchDir dir("charfile");
    const std::string path = dir.file("line.parleychar");
    writeBytes(path, "PARLEYCHAR 1 100");
    const std::string error = readError(path);
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_NE(error.find("truncated header"), std::string::npos) << error;
}

// Found by fuzzing: an array entry without its "count" was read through a const operator[]
// (undefined behaviour: an assertion in nlohmann's debug build, garbage in release).
TEST(CharacterFile, AnArrayEntryWithoutItsCountIsMalformed) {
    ScratchDir dir("charfile");
    const std::string path = dir.file("head.parleychar");
    character::writeCharacter(path, fitted());
    const std::string bytes = bytesOf(path);
    const auto eol = bytes.find('\n');
    char magic[16] = {0};
    int version = 0;
    unsigned long long headerBytes = 0;
    ASSERT_EQ(std::sscanf(bytes.substr(0, eol).c_str(), "%15s %d %llu", magic, &version, &headerBytes), 3);
    auto header = nlohmann::json::parse(bytes.substr(eol + 1, headerBytes));
    ASSERT_TRUE(header["arrays"].is_object() && !header["arrays"].empty());
    header["arrays"].begin()->erase("count");
    const std::string text = header.dump();
    writeBytes(path, std::string(magic) + " " + std::to_string(version) + " " + std::to_string(text.size()) + "\n" +
                         text + bytes.substr(eol + 1 + headerBytes));
    const std::string error = readError(path);
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_NE(error.find("malformed directory entry"), std::string::npos) << error;
}

}  // namespace
}  // namespace parley::test
