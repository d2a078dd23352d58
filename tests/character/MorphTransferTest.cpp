// Blend shapes carried onto a character must move it as the per-frame transfer moves it for a
// small displacement along the shape (where both are linear), and keep heads and rest at zero.
#include <gtest/gtest.h>

#include "CharacterFixtures.h"
#include "parley/character/CharacterFitter.h"
#include "parley/character/MorphTransfer.h"

namespace parley::test {
namespace {

TEST(MorphTransfer, TransferredShapesMatchTheFrameTransferToFirstOrder) {
    const synth::HeadModel head = synth::buildHead();
    const character::SourceRig rig = character::sourceRigFor(head.mesh);
    DerivedTarget target = decimatedTarget(head.mesh, head.mesh.vertexCount() / 3);
    moveInto(target.mesh, characterFrame());
    const auto binding = character::fitCharacter(target.mesh, landmarksOnTarget(target.mesh, rig, characterFrame()),
                                                 rig, quickFitOptions());

    // Three shapes: displacements of a rig performance from rest (jaw, lips, brows all move).
    const VertexSequence perf = headPerformance(head, 12);
    BlendShapes shapes;
    shapes.vertices = head.mesh.vertexCount();
    for (std::size_t f : {3u, 6u, 10u}) {
        shapes.names.push_back("e" + std::to_string(shapes.names.size()));
        for (std::size_t k = 0; k < head.mesh.positions.size(); ++k)
            shapes.targets.push_back(perf.frame(f)[k] - binding.sourceRest[k]);
    }
    const BlendShapes moved = character::transferBlendShapes(binding, shapes);
    ASSERT_EQ(moved.vertices, binding.targetVertexCount());
    ASSERT_EQ(moved.names, shapes.names);

    const float eps = 1e-2f;  // small enough that the normal-offset term is second order
    std::vector<float> frame(binding.sourceRest.size()), out(binding.target.positions.size());
    for (std::size_t c = 0; c < shapes.count(); ++c) {
        for (std::size_t k = 0; k < frame.size(); ++k) frame[k] = binding.sourceRest[k] + eps * shapes.target(c)[k];
        binding.transferFrame(frame.data(), out.data());
        double err2 = 0, motion2 = 0;
        for (std::size_t k = 0; k < out.size(); ++k) {
            const double expected = (double(out[k]) - binding.target.positions[k]) / eps;
            err2 += (moved.target(c)[k] - expected) * (moved.target(c)[k] - expected);
            motion2 += expected * expected;
        }
        ASSERT_GT(motion2, 0);
        EXPECT_LT(std::sqrt(err2 / motion2), 0.02) << "shape " << c;
    }
}

}  // namespace
}  // namespace parley::test
