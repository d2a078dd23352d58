#include <gtest/gtest.h>

#include <random>

#include "BlendShapeFixtures.h"
#include "parley/base/BlendShapeProjection.h"

namespace parley {
namespace {

TEST(BlendShapeProjection, AnExactCombinationIsRecoveredWithZeroResidual) {
    const Mesh mesh = test::seamedGrid();
    const BlendShapes shapes = test::localShapes(mesh, 6);
    auto w = test::wavyWeights(shapes.count(), 20, 30.0);
    w.names = shapes.names;
    const auto seq = evaluateBlendShapes(mesh.positions, shapes, w);
    const auto p = projectOntoBlendShapes(seq, mesh.positions, shapes);
    EXPECT_LT(p.residualRms, 1e-7);
    EXPECT_GT(p.motionRms, 1e-4);
    for (std::size_t k = 0; k < w.values.size(); ++k) EXPECT_NEAR(p.weights.values[k], w.values[k], 1e-3);
    EXPECT_EQ(p.weights.names, shapes.names);
}

TEST(BlendShapeProjection, MotionOutsideTheShapesIsReportedAsResidual) {
    const Mesh mesh = test::seamedGrid();
    const BlendShapes shapes = test::localShapes(mesh, 6);
    VertexSequence seq(10, mesh.vertexCount(), 30.0);
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0.f, 0.001f);
    for (std::size_t t = 0; t < seq.frames; ++t)
        for (std::size_t k = 0; k < mesh.positions.size(); ++k)
            seq.frame(t)[k] = mesh.positions[k] + (k % 3 == 1 ? noise(rng) : 0.f);
    // y displacements are orthogonal to every shape here except the bumps' tiny x part: almost all residual.
    const auto p = projectOntoBlendShapes(seq, mesh.positions, shapes);
    EXPECT_GT(p.residualRms, 0.9 * p.motionRms);
    EXPECT_LE(p.residualRms, p.motionRms + 1e-12);
    EXPECT_GT(p.residualMax, p.residualRms);
}

}  // namespace
}  // namespace parley
