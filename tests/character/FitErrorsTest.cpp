// Bad input to fitting gets a clear error naming the problem, never a crash or a silent bad fit.
#include <gtest/gtest.h>

#include "CharacterFixtures.h"
#include "parley/base/Error.h"
#include "parley/character/CharacterFitter.h"

namespace parley::test {
namespace {

struct HeadAndTarget {
    synth::HeadModel head = synth::buildHead();
    character::SourceRig rig = character::sourceRigFor(head.mesh);
    Mesh target = head.mesh;
    HeadAndTarget() { moveInto(target, characterFrame()); }
    character::LandmarkSet landmarks(const std::vector<std::string>& only = {}) const {
        return landmarksOnTarget(target, rig, characterFrame(), only);
    }
};

std::string fitError(const Mesh& target, const character::LandmarkSet& landmarks, const character::SourceRig& rig) {
    try {
        character::fitCharacter(target, landmarks, rig);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(CharacterFitErrors, TooFewLandmarksNamesTheMissingOnes) {
    const HeadAndTarget s;
    const std::string message = fitError(s.target, s.landmarks({"eye_left", "eye_right", "nose_tip"}), s.rig);
    EXPECT_NE(message.find("too few landmarks"), std::string::npos) << message;
    EXPECT_NE(message.find("mouth_corner_left"), std::string::npos) << message;
    EXPECT_NE(message.find("mouth_corner_right"), std::string::npos) << message;
}

TEST(CharacterFitErrors, LandmarkOffTheMeshIsNamed) {
    const HeadAndTarget s;
    auto landmarks = s.landmarks();
    character::Landmark moved = *landmarks.find("chin");
    moved.position[1] += 25;  // 25 cm beside the face
    landmarks.set(moved);
    const std::string message = fitError(s.target, landmarks, s.rig);
    EXPECT_NE(message.find("'chin'"), std::string::npos) << message;
    EXPECT_NE(message.find("off the character's surface"), std::string::npos) << message;
}

TEST(CharacterFitErrors, TargetWithoutFacesIsRefused) {
    const HeadAndTarget s;
    Mesh cloud;
    cloud.positions = s.target.positions;
    const std::string message = fitError(cloud, s.landmarks(), s.rig);
    EXPECT_NE(message.find("no faces"), std::string::npos) << message;
}

TEST(CharacterFitErrors, SwappedSidesAreCaughtBeforeFitting) {
    const HeadAndTarget s;
    auto landmarks = s.landmarks();
    for (auto& l : landmarks.landmarks) {
        const auto left = l.name.find("left"), right = l.name.find("right");
        if (left != std::string::npos) l.name.replace(left, 4, "right");
        else if (right != std::string::npos) l.name.replace(right, 5, "left");
    }
    const std::string message = fitError(s.target, landmarks, s.rig);
    EXPECT_NE(message.find("swapped"), std::string::npos) << message;
}

TEST(CharacterFitErrors, AFitThatLosesTheSurfaceSaysItDiverged) {
    const HeadAndTarget s;
    // A flat card with the landmarks pressed onto it: no head-shaped surface to fit.
    Mesh card;
    const auto landmarks = s.landmarks();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& l : landmarks.landmarks) {
        lo = lo.cwiseMin(Eigen::Vector3d(l.position[0], l.position[1], l.position[2]));
        hi = hi.cwiseMax(Eigen::Vector3d(l.position[0], l.position[1], l.position[2]));
    }
    const int n = 40;
    const double y = 0.5 * (lo.y() + hi.y());  // the face looks along -y in the character frame
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
            card.positions.insert(card.positions.end(), {float(lo.x() - 10 + (hi.x() - lo.x() + 20) * i / n), float(y),
                                                         float(lo.z() - 10 + (hi.z() - lo.z() + 20) * j / n)});
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const std::uint32_t a = std::uint32_t(i * (n + 1) + j);
            card.addFace({a, a + 1, a + n + 2, a + n + 1});
        }
    character::LandmarkSet pressed = landmarks;
    for (auto& l : pressed.landmarks) l.position[1] = y;
    const std::string message = fitError(card, pressed, s.rig);
    EXPECT_NE(message.find("diverged"), std::string::npos) << message;
}

}  // namespace
}  // namespace parley::test
