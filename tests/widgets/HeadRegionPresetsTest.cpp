// The inspector's preset regions: the procedural head's regions for a template of its topology
// (positions may be another speaker's), nothing for any other template.
#include <gtest/gtest.h>

#include "inspector/HeadRegionPresets.h"
#include "parley/synth/ProceduralHead.h"

using namespace parley::widgets;

TEST(HeadRegionPresets, TheHeadsRegionsForItsTopologyWithoutTheWholeFace) {
    const parley::synth::HeadModel head = parley::synth::buildHead();
    const HeadRegionPresets presets(head);
    parley::Mesh moved = head.mesh;  // another speaker: the same vertex order, other positions
    for (float& p : moved.positions) p *= 1.1f;
    const auto got = presets.forTemplate(&moved);
    const auto masks = parley::synth::headRegionMasks(head);
    EXPECT_FALSE(got.contains(QStringLiteral("face")));
    EXPECT_EQ(got.size(), int(masks.size()) - 1);
    ASSERT_TRUE(got.contains(QStringLiteral("lips")));
    const auto& lips = masks.at("lips");
    EXPECT_EQ(got.value(QStringLiteral("lips")), QVector<int>(lips.begin(), lips.end()));
}

TEST(HeadRegionPresets, NoneForAnotherTopologyOrNoTemplate) {
    const HeadRegionPresets presets(parley::synth::buildHead());
    parley::Mesh triangle;
    triangle.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    triangle.addFace({0, 1, 2});
    EXPECT_TRUE(presets.forTemplate(&triangle).isEmpty());
    EXPECT_TRUE(presets.forTemplate(nullptr).isEmpty());
}
