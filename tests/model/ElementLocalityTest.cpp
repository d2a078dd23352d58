// elementLocality: the concentration and face-share figures of W, on magnitudes whose answer is
// known by construction.
#include <gtest/gtest.h>

#include "parley/model/ElementLocality.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/ProceduralHead.h"
#include "parley/synth/RigFieldMagnitudes.h"

namespace parley {
namespace {

TEST(ElementLocality, ConcentrationMedianAndOutsideShare) {
    const std::size_t n = 100;
    std::vector<float> m(4 * n, 0.f);
    m[0 * n + 5] = 2.f;                                       // #0: one vertex
    for (std::size_t v = 0; v < n; ++v) m[1 * n + v] = 1.f;   // #1: everywhere
    for (std::size_t v = 0; v < 10; ++v) m[2 * n + v] = 1.f;  // #2: ten vertices
    // #3: 95% of the mass on vertex 50, the rest spread thinly: one vertex holds 90%.
    m[3 * n + 50] = 9.5f;
    for (std::size_t v = 60; v < 70; ++v) m[3 * n + v] = 0.05f;
    const VertexIndices face{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 50};  // #1 mostly outside
    const ElementLocality l = elementLocality(m, 4, n, &face);
    ASSERT_EQ(l.concentration.size(), 4u);
    EXPECT_EQ(l.unused, 0u);
    EXPECT_DOUBLE_EQ(l.mass[0], 2.0);
    EXPECT_NEAR(l.totalMass, 2.0 + 100.0 + 10.0 + 10.0, 1e-6);  // 0.05f is not exact
    EXPECT_FLOAT_EQ(l.concentration[0], 0.01f);
    EXPECT_FLOAT_EQ(l.concentration[1], 0.90f);
    EXPECT_FLOAT_EQ(l.concentration[2], 0.09f);  // nine of the ten equal ones hold 90%
    EXPECT_FLOAT_EQ(l.concentration[3], 0.01f);
    EXPECT_NEAR(l.median, (0.01 + 0.09) / 2, 1e-6);
    EXPECT_NEAR(l.mean, (0.01 + 0.90 + 0.09 + 0.01) / 4, 1e-6);
    // Outside the face: 89 of #1's 100 and #3's 0.5 spread, of a total 2 + 100 + 10 + 10.
    EXPECT_NEAR(l.outsideShare, (89.0 + 0.5) / 122.0, 1e-6);
    EXPECT_EQ(elementLocality(m, 4, n).outsideShare, -1.0);
}

TEST(ElementLocality, ZeroElementsAreUnusedAndLeftOutOfTheMedian) {
    std::vector<float> m(3 * 10, 0.f);
    m[1 * 10 + 4] = 1.f;  // #1: one vertex of ten; #0 and #2 drive nothing
    const ElementLocality l = elementLocality(m, 3, 10);
    EXPECT_EQ(l.concentration, (std::vector<float>{1.f, 0.1f, 1.f}));
    EXPECT_EQ(l.unused, 2u);
    EXPECT_FLOAT_EQ(l.median, 0.1f);
    EXPECT_FLOAT_EQ(l.mean, 0.1f);
    EXPECT_EQ(elementLocality(std::vector<float>(20, 0.f), 2, 10).median, 1.0);  // nothing used
    EXPECT_EQ(elementLocality({}, 2, 10).concentration.size(), 0u);              // too few magnitudes: nothing
}

}  // namespace
}  // namespace parley

namespace parley {

// The corpus' own "elements", the procedural head's rig controls, measured like W: each moves
// its own region (the jaw the chin, not the brows), and most are local, which is what lets W's
// elements be local on this corpus at all (`parley-cli info MODEL` prints the figure).
TEST(ElementLocality, TheRigControlsOfTheCorpusAreLocal) {
    const synth::HeadModel head = synth::buildHead();
    const auto fields = synth::rigFieldMagnitudes(synth::FaceRig(head));
    ASSERT_EQ(fields.controls.size(), synth::RigControls::fields().size());
    ASSERT_EQ(fields.vertices, head.mesh.vertexCount());
    auto field = [&](const std::string& name) {
        for (std::size_t c = 0; c < fields.controls.size(); ++c)
            if (fields.controls[c] == name) return fields.magnitudes.data() + c * fields.vertices;
        ADD_FAILURE() << name;
        return fields.magnitudes.data();
    };
    const float* jaw = field("jawOpen");
    const float* brow = field("browRaise");
    EXPECT_GT(jaw[head.lowerLipMid()], 0.003f);  // metres at full opening
    EXPECT_EQ(jaw[head.upperLid[0].front()], 0.f);
    EXPECT_EQ(brow[head.lowerLipMid()], 0.f);
    const ElementLocality l = elementLocality(fields.magnitudes, fields.controls.size(), fields.vertices, nullptr);
    EXPECT_EQ(l.unused, 1u);  // mouthAsymmetry only scales the others
    EXPECT_LT(l.median, 0.10);
    EXPECT_GT(l.median, 0.01);
}

}  // namespace parley
