// Retargeting onto targets of other topologies made from the head: the motion that reaches each
// target vertex must match the head's motion at the same surface point, in the target's frame.
#include <gtest/gtest.h>

#include <iostream>

#include "CharacterFixtures.h"
#include "parley/character/CharacterFitter.h"

namespace parley::test {
namespace {

using character::CharacterBinding;

struct Shared {
    synth::HeadModel head = synth::buildHead();
    character::SourceRig rig = character::sourceRigFor(head.mesh);
    VertexSequence performance = headPerformance(head);
    std::vector<bool> face;  // head vertices in the face mask
    Shared() {
        face.assign(head.mesh.vertexCount(), false);
        const auto masks = synth::headRegionMasks(head);
        for (auto v : masks.at("face")) face[v] = true;
    }
};

const Shared& shared() {
    static const Shared s;
    return s;
}

struct Outcome {
    double relativeError = 0;  // RMS error / RMS motion over the face
    std::size_t faceVertices = 0;
};

Outcome retargetError(const DerivedTarget& target, const CharacterBinding& binding) {
    const Shared& s = shared();
    const auto frame = characterFrame();
    const Eigen::Matrix3d linear = frame.scale * frame.rotation;
    const VertexSequence out = binding.transfer(s.performance);
    double error2 = 0, motion2 = 0;
    Outcome outcome;
    for (std::size_t v = 0; v < target.mesh.vertexCount(); ++v) {
        bool inFace = true;
        for (const auto& [src, w] : target.source[v]) inFace = inFace && s.face[src];
        if (!inFace) continue;
        ++outcome.faceVertices;
        for (std::size_t f = 0; f < out.frames; ++f) {
            Eigen::Vector3d truth = Eigen::Vector3d::Zero();
            for (const auto& [src, w] : target.source[v])
                for (int k = 0; k < 3; ++k)
                    truth[k] += w * (s.performance.frame(f)[3 * src + k] - s.head.mesh.positions[3 * src + k]);
            truth = linear * truth;
            Eigen::Vector3d got;
            for (int k = 0; k < 3; ++k) got[k] = out.frame(f)[3 * v + k] - target.mesh.positions[3 * v + k];
            error2 += (got - truth).squaredNorm();
            motion2 += truth.squaredNorm();
        }
    }
    outcome.relativeError = std::sqrt(error2 / motion2);
    // Printed for docs/character.md: the measured figure, not only the bound.
    std::cout << "  retarget error " << 100 * outcome.relativeError << "% of the motion's RMS over "
              << outcome.faceVertices << " face vertices of " << target.mesh.vertexCount() << "\n";
    return outcome;
}

CharacterBinding fit(DerivedTarget& target) {
    moveInto(target.mesh, characterFrame());
    const auto landmarks = landmarksOnTarget(target.mesh, shared().rig, characterFrame());
    return character::fitCharacter(target.mesh, landmarks, shared().rig);
}

void expectRestExact(const CharacterBinding& binding) {
    std::vector<float> out(binding.target.positions.size(), -1.f);
    binding.transferFrame(binding.sourceRest.data(), out.data());
    EXPECT_EQ(out, binding.target.positions);
}

TEST(Retarget, DecimatedTargetFollowsTheHeadWithinFivePercent) {
    DerivedTarget target = decimatedTarget(shared().head.mesh, shared().head.mesh.vertexCount() / 3);
    const CharacterBinding binding = fit(target);
    expectRestExact(binding);
    const Outcome o = retargetError(target, binding);
    EXPECT_GT(o.faceVertices, 500u);
    EXPECT_LT(o.relativeError, 0.05) << "face vertices " << o.faceVertices;
}

TEST(Retarget, SubdividedTargetFollowsTheHeadWithinFivePercent) {
    DerivedTarget target = subdividedTarget(shared().head.mesh);
    const CharacterBinding binding = fit(target);
    expectRestExact(binding);
    const Outcome o = retargetError(target, binding);
    EXPECT_GT(o.faceVertices, 4000u);
    EXPECT_LT(o.relativeError, 0.05);
}

TEST(Retarget, RetriangulatedShuffledTargetFollowsTheHeadWithinFivePercent) {
    DerivedTarget target = retriangulatedTarget(shared().head.mesh);
    const CharacterBinding binding = fit(target);
    expectRestExact(binding);
    const Outcome o = retargetError(target, binding);
    EXPECT_LT(o.relativeError, 0.05);
    // The similarity was recovered from the landmarks: centimetres, Z-up, turned and shifted.
    EXPECT_NEAR(binding.sourceToTarget.scale, 100.0, 1.0);
    EXPECT_LT((binding.sourceToTarget.rotation - characterFrame().rotation).norm(), 0.02);
}

TEST(Retarget, OpenFaceMaskFollowsTheHeadWithinFivePercent) {
    DerivedTarget target = faceMaskTarget(shared().head.mesh);
    const CharacterBinding binding = fit(target);
    expectRestExact(binding);
    const Outcome o = retargetError(target, binding);
    EXPECT_GT(o.faceVertices, 1500u);
    EXPECT_LT(o.relativeError, 0.05);
}

TEST(Retarget, FitReportsSmallResidualOnAnExactCopy) {
    DerivedTarget target = retriangulatedTarget(shared().head.mesh);
    const CharacterBinding binding = fit(target);
    ASSERT_FALSE(binding.report.regions.empty());
    for (const auto& r : binding.report.regions) {
        EXPECT_LT(r.rms, 0.01 * binding.report.headSize) << r.region;
        EXPECT_GT(r.vertices, 0u);
    }
    EXPECT_EQ(binding.report.targetResidual.size(), target.mesh.vertexCount());
    EXPECT_GT(binding.report.iterations, 0);
}

}  // namespace
}  // namespace parley::test
