// Landmark files, the template's landmark set and the automatic first guess.
#include <gtest/gtest.h>

#include <fstream>

#include "CharacterFixtures.h"
#include "ScratchDir.h"
#include "parley/base/Error.h"
#include "parley/character/CharacterFitter.h"

namespace parley::test {
namespace {

std::string readError(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    try {
        character::readLandmarks(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(Landmarks, TemplateSetHasEveryCatalogueLandmarkOnItsVertex) {
    const synth::HeadModel head = synth::buildHead();
    const auto rig = character::sourceRigFor(head.mesh);
    EXPECT_GE(rig.landmarks.landmarks.size(), 12u);
    for (const auto& d : character::landmarkCatalogue()) {
        const auto* l = rig.landmarks.find(d.name);
        ASSERT_NE(l, nullptr) << d.name;
        ASSERT_GE(l->vertex, 0);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(l->position[k], head.mesh.positions[3 * l->vertex + k]);
    }
    // Left is the head's own left (+x), above is +y: a few sanity relations of the layout.
    auto pos = [&](const char* name) { return rig.landmarks.find(name)->position; };
    EXPECT_GT(pos("mouth_corner_left")[0], 0);
    EXPECT_LT(pos("mouth_corner_right")[0], 0);
    EXPECT_GT(pos("eye_outer_left")[0], pos("eye_inner_left")[0]);
    EXPECT_GT(pos("upper_lip_mid")[1], pos("chin")[1]);
    EXPECT_GT(pos("brow_left")[1], pos("eye_left")[1]);
    EXPECT_GT(pos("forehead")[1], pos("brow_left")[1]);
    EXPECT_GT(pos("nose_tip")[2], pos("nose_bridge")[2]);
    EXPECT_EQ(character::guessSeedNames().size(), 5u);
}

TEST(Landmarks, FileRoundTripsAndBadFilesNameTheProblem) {
    ScratchDir dir("landmarks");
    character::LandmarkSet set;
    set.landmarks.push_back({"nose_tip", {1.5, -2, 3}, 42});
    set.landmarks.push_back({"chin", {0, -9, 2}, -1});
    const std::string path = dir.file("l.json");
    character::writeLandmarks(path, set);
    const auto back = character::readLandmarks(path);
    ASSERT_EQ(back.landmarks.size(), 2u);
    EXPECT_EQ(back.find("nose_tip")->vertex, 42);
    EXPECT_EQ(back.find("chin")->vertex, -1);
    EXPECT_EQ(back.find("chin")->position[1], -9);

    const std::string bad = dir.file("bad.json");
    EXPECT_NE(readError(bad, "{").find("not valid JSON"), std::string::npos);
    EXPECT_NE(readError(bad, R"({"points": []})").find("\"landmarks\""), std::string::npos);
    EXPECT_NE(
        readError(bad, R"({"landmarks": [{"name": "nose", "position": [0,0,0]}]})").find("unknown landmark 'nose'"),
        std::string::npos);
    EXPECT_NE(readError(bad, R"({"landmarks": [{"name": "chin", "position": [0,0]}]})").find("three numbers"),
              std::string::npos);
    EXPECT_NE(
        readError(bad,
                  R"({"landmarks": [{"name": "chin", "position": [0,0,0]}, {"name": "chin", "position": [1,0,0]}]})")
            .find("twice"),
        std::string::npos);
    EXPECT_NE(readError(bad, R"({"landmarks": [{"name": "chin", "position": [0, 1e999, 0]}]})").find(bad),
              std::string::npos);
    EXPECT_EQ(readError(bad, R"({"landmarks": [{"name": "chin", "position": [0,0,0]}]})"), "")
        << "a valid file must read";
}

TEST(Landmarks, GuessFromFiveSeedsLandsNearTheTruth) {
    const synth::HeadModel head = synth::buildHead();
    const auto rig = character::sourceRigFor(head.mesh);
    DerivedTarget target = decimatedTarget(head.mesh, 2500);
    const auto frame = characterFrame();
    moveInto(target.mesh, frame);
    const auto truth = landmarksOnTarget(target.mesh, rig, frame);
    const auto seeds = landmarksOnTarget(target.mesh, rig, frame, character::guessSeedNames());
    const auto guessed = character::guessLandmarks(target.mesh, seeds, rig);
    EXPECT_EQ(guessed.landmarks.size(), rig.landmarks.landmarks.size());
    const double size = 100 * 0.25;  // the head is about 25 cm across in the character's frame
    for (const auto& t : truth.landmarks) {
        const auto* g = guessed.find(t.name);
        ASSERT_NE(g, nullptr) << t.name;
        const double d =
            std::hypot(g->position[0] - t.position[0], g->position[1] - t.position[1], g->position[2] - t.position[2]);
        EXPECT_LT(d, 0.04 * size) << t.name;
    }
    // Seeds are kept as placed.
    for (const auto& s : seeds.landmarks) EXPECT_EQ(guessed.find(s.name)->position, s.position);
}

}  // namespace
}  // namespace parley::test
