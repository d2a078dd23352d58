// The procedural head's lip geometry measures what the rig does: the jaw opens the gap and the
// jaw distance, rounding narrows the mouth, lip press closes the gap, a blink or brow raise moves
// none of the three measures (the skull anchor is off the brows' and lips' reach).
#include <gtest/gtest.h>

#include "parley/base/Error.h"
#include "parley/speech/LipGeometry.h"
#include "parley/synth/FaceRig.h"

using namespace parley;
using namespace parley::speech;

namespace {

const synth::HeadModel& head() {
    static const synth::HeadModel h = synth::buildHead();
    return h;
}

LipTracks pose(const synth::RigControls& controls) {
    static const synth::FaceRig rig(head());
    return measureLips(rig.evaluate(controls), proceduralHeadLipGeometry());
}

}  // namespace

TEST(LipGeometry, ProceduralHeadIndicesAreDistinctAndInRange) {
    const LipGeometry g = proceduralHeadLipGeometry();
    EXPECT_EQ(g.vertexCount, head().mesh.vertexCount());
    const std::vector<std::uint32_t> v = {g.upperLip, g.lowerLip, g.leftCorner, g.rightCorner, g.chin, g.skullAnchor};
    for (std::size_t i = 0; i < v.size(); ++i) {
        EXPECT_LT(v[i], g.vertexCount);
        for (std::size_t j = 0; j < i; ++j) EXPECT_NE(v[i], v[j]);
    }
}

TEST(LipGeometry, MeasuresFollowTheRig) {
    const LipTracks rest = pose({});
    synth::RigControls jaw, round, press, upper;
    jaw.jawOpen = 1;
    round.lipRound = 1;
    press.jawOpen = 0.3, press.lipPress = 1;
    upper.blinkLeft = upper.blinkRight = 1, upper.browRaise = 1;
    EXPECT_GT(pose(jaw).gap[0], rest.gap[0] + 0.005);  // more than 5 mm (metres)
    EXPECT_GT(pose(jaw).jaw[0], rest.jaw[0] + 0.003);
    EXPECT_LT(pose(round).width[0], rest.width[0] - 0.003);
    EXPECT_LT(pose(press).gap[0], 0.0005);
    const LipTracks still = pose(upper);
    EXPECT_NEAR(still.gap[0], rest.gap[0], 1e-5);
    EXPECT_NEAR(still.width[0], rest.width[0], 1e-5);
    EXPECT_NEAR(still.jaw[0], rest.jaw[0], 1e-4);
}

TEST(LipGeometry, OtherTopologiesAreRefusedAndCanBeGiven) {
    VertexSequence small(2, 10, 30);
    EXPECT_THROW(measureLips(small, proceduralHeadLipGeometry()), Error);
    const LipGeometry g = parseLipGeometry("1,2,3,4,5,6");
    EXPECT_EQ(g.skullAnchor, 6u);
    EXPECT_EQ(measureLips(small, g).frames(), 2u);
    EXPECT_THROW(parseLipGeometry("1,2,3"), Error);
    EXPECT_THROW(parseLipGeometry("1,2,x,4,5,6"), Error);
    EXPECT_THROW(measureLips(small, parseLipGeometry("1,2,3,4,5,60")), Error);
}
