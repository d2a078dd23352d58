// A character with separate eyeballs and teeth: the eyes and upper teeth stay with the head, the
// lower teeth follow the jaw rigidly, whether the parts are named or only placed.
#include <gtest/gtest.h>

#include <iostream>

#include "CharacterFixtures.h"
#include "parley/character/CharacterFitter.h"

namespace parley::test {
namespace {

// A closed box centred at c (centimetres in the head's frame), appended to mesh in metres.
void addBox(Mesh& mesh, const synth::Vec3& c, const synth::Vec3& half, int group) {
    const std::uint32_t base = std::uint32_t(mesh.vertexCount());
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k) {
            const double sign = (i >> k) & 1 ? 1 : -1;
            const double centre = k == 0 ? c.x : k == 1 ? c.y : c.z;
            const double extent = k == 0 ? half.x : k == 1 ? half.y : half.z;
            mesh.positions.push_back(float(0.01 * (centre + sign * extent)));
        }
    const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        mesh.addFace({base + q[0], base + q[1], base + q[2], base + q[3]});
        if (group >= 0) mesh.faceGroup.push_back(std::uint32_t(group));
    }
}

// An octahedron-refined sphere (an eyeball) at c with radius r (centimetres).
void addSphere(Mesh& mesh, const synth::Vec3& c, double r, int group) {
    const std::uint32_t base = std::uint32_t(mesh.vertexCount());
    const int rings = 8, segments = 12;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double phi = M_PI * i / rings, theta = 2 * M_PI * j / segments;
            const synth::Vec3 p =
                c + synth::Vec3{std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta)} * r;
            mesh.positions.insert(mesh.positions.end(), {float(0.01 * p.x), float(0.01 * p.y), float(0.01 * p.z)});
        }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const std::uint32_t a = base + i * segments + j, b = base + i * segments + (j + 1) % segments;
            mesh.addFace({a, b + segments, a + segments});
            mesh.addFace({a, b, b + segments});
            if (group >= 0) mesh.faceGroup.insert(mesh.faceGroup.end(), {std::uint32_t(group), std::uint32_t(group)});
        }
}

struct Character {
    Mesh mesh;
    std::vector<std::uint32_t> eyes, upperTeeth, lowerTeeth;  // vertex ranges of the parts
};

// The head plus eyeballs, upper and lower teeth; named parts carry group names.
Character headWithParts(const synth::HeadModel& head, bool named) {
    Character c;
    c.mesh = head.mesh;
    c.mesh.uvs.clear();
    c.mesh.faceUvs.clear();
    if (named) {
        c.mesh.groupNames = {"Head", "Eye_L", "Eye_R", "Teeth_Upper", "Teeth_Lower"};
        c.mesh.faceGroup.assign(c.mesh.faceCount(), 0);
    }
    auto range = [&](std::vector<std::uint32_t>& into, std::size_t from) {
        for (std::size_t v = from; v < c.mesh.vertexCount(); ++v) into.push_back(std::uint32_t(v));
    };
    for (int e = 0; e < 2; ++e) {
        const std::size_t from = c.mesh.vertexCount();
        addSphere(c.mesh, head.eyeCenter[e], 0.9 * head.eyeRadius, named ? 1 + e : -1);
        range(c.eyes, from);
    }
    const synth::Vec3 mouth = head.mouthCenter;
    std::size_t from = c.mesh.vertexCount();
    addBox(c.mesh, mouth + synth::Vec3{0, 0.45, -1.3}, {1.4, 0.35, 0.4}, named ? 3 : -1);
    range(c.upperTeeth, from);
    from = c.mesh.vertexCount();
    addBox(c.mesh, mouth + synth::Vec3{0, -0.55, -1.3}, {1.3, 0.35, 0.4}, named ? 4 : -1);
    range(c.lowerTeeth, from);
    return c;
}

void checkParts(bool named) {
    const synth::HeadModel head = synth::buildHead();
    const auto rig = character::sourceRigFor(head.mesh);
    Character c = headWithParts(head, named);
    const auto frame = characterFrame();
    moveInto(c.mesh, frame);
    const auto binding = character::fitCharacter(c.mesh, landmarksOnTarget(c.mesh, rig, frame), rig);
    for (auto v : c.eyes) ASSERT_EQ(binding.motion[v], character::PartMotion::Head) << v;
    for (auto v : c.upperTeeth) ASSERT_EQ(binding.motion[v], character::PartMotion::Head) << v;
    for (auto v : c.lowerTeeth) ASSERT_EQ(binding.motion[v], character::PartMotion::Jaw) << v;
    if (named) {
        bool sawEye = false;
        for (const auto& p : binding.parts)
            sawEye = sawEye || (p.name == "Eye_L" && p.reason.find("named") != std::string::npos);
        EXPECT_TRUE(sawEye);
    }

    // Open the jaw: the lower teeth turn with it about the rig's hinge, rigidly.
    synth::RigControls open;
    open.jawOpen = 1.0;
    const std::vector<float> posed = synth::FaceRig(head).evaluate(open);
    std::vector<float> out(c.mesh.positions.size());
    binding.transferFrame(posed.data(), out.data());
    for (auto v : c.eyes)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(out[3 * v + k], c.mesh.positions[3 * v + k]);
    for (auto v : c.upperTeeth)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(out[3 * v + k], c.mesh.positions[3 * v + k]);
    const double angle = synth::FaceRig::kMaxJawDegrees * M_PI / 180;
    const Eigen::Vector3d hinge = 0.01 * Eigen::Vector3d(head.jawHinge.x, head.jawHinge.y, head.jawHinge.z);
    const auto inverse = frame.inverse();
    double error2 = 0, motion2 = 0;
    for (auto v : c.lowerTeeth) {
        const Eigen::Vector3d rest(c.mesh.positions[3 * v], c.mesh.positions[3 * v + 1], c.mesh.positions[3 * v + 2]);
        const Eigen::Vector3d got(out[3 * v], out[3 * v + 1], out[3 * v + 2]);
        // Truth: the rig's jaw turns about the x axis through the hinge (chin down and back) while
        // the condyles glide 1.1 cm forward.
        const Eigen::Vector3d local = inverse.apply(rest);
        const Eigen::Vector3d turned =
            hinge + Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) * (local - hinge) + Eigen::Vector3d(0, 0, 0.011);
        const Eigen::Vector3d truth = frame.apply(turned) - rest;
        error2 += (got - rest - truth).squaredNorm();
        motion2 += truth.squaredNorm();
    }
    EXPECT_GT(std::sqrt(motion2 / double(c.lowerTeeth.size())), 0.3);  // centimetres: the jaw did move them
    EXPECT_LT(std::sqrt(error2 / motion2), 0.05);
    std::cout << "  lower teeth vs the rig's jaw: " << 100 * std::sqrt(error2 / motion2) << "% of their motion\n";
    // Rigid: distances within the lower teeth are kept.
    for (std::size_t i = 1; i < c.lowerTeeth.size(); ++i) {
        const auto a = c.lowerTeeth[0], b = c.lowerTeeth[i];
        const double before = std::hypot(c.mesh.positions[3 * a] - c.mesh.positions[3 * b],
                                         c.mesh.positions[3 * a + 1] - c.mesh.positions[3 * b + 1],
                                         c.mesh.positions[3 * a + 2] - c.mesh.positions[3 * b + 2]);
        const double after =
            std::hypot(out[3 * a] - out[3 * b], out[3 * a + 1] - out[3 * b + 1], out[3 * a + 2] - out[3 * b + 2]);
        EXPECT_NEAR(before, after, 1e-3 * before);
    }
}

TEST(CharacterParts, NamedEyesAndTeethMoveAsParts) { checkParts(true); }
TEST(CharacterParts, UnnamedEyesAndTeethAreFoundByPlace) { checkParts(false); }

}  // namespace
}  // namespace parley::test
