// parley-cli character and animate --character, as a user runs them: a head of another speaker in
// centimetres and Z-up with UVs and groups, landmarks placed on it, a fit, an animation written in
// the character's topology; a failed refit leaves the previous binding untouched.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>
#include <fstream>
#include <iterator>

#include "CliRunner.h"
#include "ScratchDir.h"
#include "parley/base/MeshIO.h"
#include "parley/character/Landmarks.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::test {
namespace {

const char* kAudio = PARLEY_RESOURCE_DIR "/samples/hello.wav";

Eigen::Vector3d toCharacter(const Eigen::Vector3d& p) {
    // Centimetres, Z-up: the template's +y becomes +z.
    return 100.0 * (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()) * p) + Eigen::Vector3d(5, 0, 160);
}

// Writes the character (another speaker's head) and the user's landmarks for it.
void writeCharacter(const ScratchDir& dir, const std::string& templateLandmarks) {
    synth::HeadIdentity identity;  // a wider, longer-nosed, fuller-lipped speaker than the template
    identity.faceWidth = 1.08;
    identity.noseLength = 1.12;
    identity.lipThickness = 1.2;
    identity.mouthWidth = 1.06;
    Mesh head = synth::buildHead(identity).mesh;
    for (std::size_t v = 0; v < head.vertexCount(); ++v) {
        const Eigen::Vector3d p =
            toCharacter({head.positions[3 * v], head.positions[3 * v + 1], head.positions[3 * v + 2]});
        for (int k = 0; k < 3; ++k) head.positions[3 * v + k] = float(p[k]);
    }
    head.groupNames = {"Face"};
    head.faceGroup.assign(head.faceCount(), 0);
    writeMesh(dir.file("hero.obj"), head);
    // The user clicks on the features: this head shares the template's vertex order, so the
    // template landmark's vertex is where that feature is on this head too.
    auto landmarks = character::readLandmarks(templateLandmarks);
    for (auto& l : landmarks.landmarks) {
        for (int k = 0; k < 3; ++k) l.position[k] = head.positions[3 * std::size_t(l.vertex) + k];
        l.vertex = -1;
    }
    character::writeLandmarks(dir.file("hero-landmarks.json"), landmarks);
}

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(CharacterCommand, LandmarksFitAnimateInTheCharactersTopology) {
    ScratchDir dir("cli-character");
    const auto landmarks =
        runCli(dir, {"character", "landmarks", "--out", dir.file("template.json"), "--picture", dir.file("l.png")});
    ASSERT_EQ(landmarks.status, 0) << landmarks.err;
    const auto set = character::readLandmarks(dir.file("template.json"));
    EXPECT_GE(set.landmarks.size(), 12u);
    for (const auto& l : set.landmarks) EXPECT_GE(l.vertex, 0) << l.name;
    EXPECT_GT(bytesOf(dir.file("l.png")).size(), 1000u);

    writeCharacter(dir, dir.file("template.json"));
    const auto fit = runCli(dir, {"character", "fit", "--target", dir.file("hero.obj"), "--landmarks",
                                  dir.file("hero-landmarks.json"), "--out", dir.file("hero.parleychar"), "--quiet"});
    ASSERT_EQ(fit.status, 0) << fit.err;
    EXPECT_NE(fit.out.find("residual"), std::string::npos);
    EXPECT_NE(fit.out.find("lips"), std::string::npos);

    const auto info = runCli(dir, {"character", "info", dir.file("hero.parleychar")});
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find("Face"), std::string::npos);

    const auto animate = runCli(
        dir, {"animate", "--audio", kAudio, "--character", dir.file("hero.parleychar"), "--out", dir.file("frames/")});
    ASSERT_EQ(animate.status, 0) << animate.err;
    const Mesh hero = readMesh(dir.file("hero.obj"));
    const Mesh first = readMesh(dir.file("frames/frames_0001.obj"));
    EXPECT_EQ(first.vertexCount(), hero.vertexCount());
    EXPECT_EQ(first.faceVertices, hero.faceVertices);
    EXPECT_EQ(first.groupNames, hero.groupNames);
    EXPECT_EQ(first.hasUvs(), hero.hasUvs());
}

TEST(CharacterCommand, AFailedRefitKeepsThePreviousBinding) {
    ScratchDir dir("cli-character");
    ASSERT_EQ(runCli(dir, {"character", "landmarks", "--out", dir.file("template.json")}).status, 0);
    writeCharacter(dir, dir.file("template.json"));
    const std::vector<std::string> fitArgs = {"character",   "fit",
                                              "--target",    dir.file("hero.obj"),
                                              "--landmarks", dir.file("hero-landmarks.json"),
                                              "--out",       dir.file("hero.parleychar"),
                                              "--quiet"};
    ASSERT_EQ(runCli(dir, fitArgs).status, 0);
    const std::string before = bytesOf(dir.file("hero.parleychar"));

    auto landmarks = character::readLandmarks(dir.file("hero-landmarks.json"));
    character::Landmark chin = *landmarks.find("chin");
    chin.position[0] += 40;  // 40 cm beside the head
    landmarks.set(chin);
    character::writeLandmarks(dir.file("hero-landmarks.json"), landmarks);
    const auto refit = runCli(dir, fitArgs);
    EXPECT_EQ(refit.status, 1);
    EXPECT_NE(refit.err.find("hero.obj"), std::string::npos) << refit.err;
    EXPECT_NE(refit.err.find("'chin'"), std::string::npos) << refit.err;
    EXPECT_EQ(bytesOf(dir.file("hero.parleychar")), before);
    for (const auto& name : dir.names()) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
}

TEST(CharacterCommand, BadInvocationsSayWhatIsWrong) {
    ScratchDir dir("cli-character");
    EXPECT_NE(runCli(dir, {"character"}).err.find("sub-verb"), std::string::npos);
    EXPECT_NE(runCli(dir, {"character", "dance"}).err.find("unknown sub-verb 'dance'"), std::string::npos);
    std::ofstream(dir.file("cloud.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    std::ofstream(dir.file("l.json")) << R"({"landmarks": []})";
    const auto cloud = runCli(dir, {"character", "fit", "--target", dir.file("cloud.obj"), "--landmarks",
                                    dir.file("l.json"), "--out", dir.file("c.parleychar")});
    EXPECT_NE(cloud.err.find("no faces"), std::string::npos) << cloud.err;
    const auto both = runCli(dir, {"animate", "--audio", kAudio, "--character", dir.file("c.parleychar"), "--template",
                                   dir.file("cloud.obj"), "--out", dir.file("x.npy")});
    EXPECT_NE(both.err.find("not both"), std::string::npos) << both.err;
}

}  // namespace
}  // namespace parley::test
