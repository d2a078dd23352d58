// Compare… in the W inspector: a second checkpoint is loaded off the GUI thread and its elements
// fill the second grid; an unreadable one is named in failed(); the checkpoint asked for last wins.
#include <QFileInfo>
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "common/CoreJob.h"
#include "inspector/ElementGridModel.h"
#include "inspector/InspectorPanel.h"
#include "parley/model/Animator.h"

using namespace parley::widgets;
using parley::widgets::testing::processUntil;

namespace {
const QString kModel = QStringLiteral(PARLEY_RESOURCE_DIR) + QStringLiteral("/models/default.parleymodel");
}

TEST(InspectorCompare, ASecondCheckpointFillsTheSecondGrid) {
    if (!QFileInfo::exists(kModel)) GTEST_SKIP() << "no bundled model at " << kModel.toStdString();
    const parley::model::Animator animator(kModel.toStdString());
    ProjectDocument doc;
    InspectorPanel panel(&doc);
    panel.setModel(std::make_shared<const std::vector<float>>(animator.elementMagnitudes()), animator.info().channels,
                   std::make_shared<const parley::Mesh>(animator.defaultTemplate()));
    QSignalSpy failed(&panel, &InspectorPanel::failed);

    panel.compareWith(QStringLiteral("/nowhere/missing.parleymodel"));
    ASSERT_TRUE(panel.compareJob()->wait(60000));
    ASSERT_EQ(failed.count(), 1);
    EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("missing.parleymodel")))
        << failed.at(0).at(0).toString().toStdString();
    EXPECT_EQ(panel.comparedGridModel()->rowCount(), 0);

    // Asked for one after the other: the first is superseded and says nothing.
    panel.compareWith(QStringLiteral("/nowhere/missing.parleymodel"));
    panel.compareWith(kModel);
    ASSERT_TRUE(panel.compareJob()->wait(60000));
    EXPECT_EQ(failed.count(), 1);
    EXPECT_EQ(panel.comparedGridModel()->rowCount(), int(animator.info().channels));
}
