// The heat map speaks millimetres on any mesh: a character in centimetres used to be labelled as
// if its units were metres (10x too much motion, in "mm").
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "viewport/MotionUnits.h"
#include "viewport/Viewport.h"

using namespace parley::widgets;

TEST(MotionUnits, MillimetresFromTheMeshsOwnUnits) {
    EXPECT_EQ(motionInMillimetres(0.0042, 1.0), QStringLiteral("4.2 mm"));     // the template, metres
    EXPECT_EQ(motionInMillimetres(0.42, 0.01), QStringLiteral("4.2 mm"));      // a character in cm
    EXPECT_EQ(motionInMillimetres(0.165, 0.0254), QStringLiteral("4.19 mm"));  // inches
}

TEST(MotionUnits, AFixedScaleKeepsItsPhysicalSizeOnAMeshInOtherUnits) {
    Viewport view;
    EXPECT_EQ(view.metresPerUnit(), 1.0);
    view.setFixedMotionScale(0.004f);  // 4 mm on the template
    view.setMetresPerUnit(0.01);       // a centimetre character
    EXPECT_FLOAT_EQ(view.fixedMotionScale(), 0.4f);
    EXPECT_EQ(motionInMillimetres(view.fixedMotionScale(), view.metresPerUnit()), QStringLiteral("4 mm"));
    view.setMetresPerUnit(1.0);
    EXPECT_FLOAT_EQ(view.fixedMotionScale(), 0.004f);
    view.setMetresPerUnit(0);  // nonsense is ignored
    EXPECT_EQ(view.metresPerUnit(), 1.0);
}
