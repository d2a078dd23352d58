// What the first-use walkthrough found stale or missing: toolbar Undo/Redo that changed width
// with their text, two different frame numbers for one moment, a heat map that rescaled to every
// animation, an open mouth on silence, small dark W thumbnails, clip names cut in the middle.
#include <QAction>
#include <QFontMetrics>
#include <QListView>
#include <QUndoStack>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "document/UndoToolbarActions.h"
#include "inspector/InspectorPanel.h"
#include "library/LibraryPanel.h"
#include "viewport/FrameLabel.h"
#include "viewport/Viewport.h"

using namespace parley::widgets;

namespace {
class NamedCommand : public QUndoCommand {
public:
    explicit NamedCommand(const QString& text) { setText(text); }
};
}  // namespace

TEST(Feedback, ToolbarUndoKeepsItsLabelAndSaysTheStepInItsTooltip) {
    QUndoStack stack;
    UndoToolbarActions actions(&stack, nullptr);
    EXPECT_FALSE(actions.undo()->isEnabled());
    stack.push(new NamedCommand(QStringLiteral("Change Export Settings")));
    EXPECT_EQ(actions.undo()->text(), QStringLiteral("Undo"));
    EXPECT_TRUE(actions.undo()->isEnabled());
    EXPECT_EQ(actions.undo()->toolTip(), QStringLiteral("Undo Change Export Settings"));
    actions.undo()->trigger();
    EXPECT_EQ(stack.index(), 0);
    EXPECT_EQ(actions.redo()->text(), QStringLiteral("Redo"));
    EXPECT_EQ(actions.redo()->toolTip(), QStringLiteral("Redo Change Export Settings"));
    EXPECT_FALSE(actions.undo()->isEnabled());
}

TEST(Feedback, FramesAreNamedOneBasedEverywhere) {
    EXPECT_EQ(frameLabel(31, 178), QStringLiteral("frame 32 / 178"));
    EXPECT_EQ(frameLabel(0, 178), QStringLiteral("frame 1 / 178"));
    EXPECT_EQ(frameLabel(500, 178), QStringLiteral("frame 178 / 178"));
}

TEST(Feedback, MotionHeatMapCanKeepAFixedScale) {
    Viewport view;
    auto mesh = std::make_shared<parley::Mesh>();
    mesh->positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    mesh->addFace({0, 1, 2});
    view.setMesh(mesh);
    auto anim = std::make_shared<parley::VertexSequence>(4, 3, 30.0);
    for (std::size_t t = 0; t < 4; ++t) anim->frame(t)[0] = 0.002f * float(t % 2);  // vertex 0 moves 2 mm
    view.setAnimation(anim);
    const float own = view.currentMotionScale();
    EXPECT_GT(own, 0.f);
    view.setFixedMotionScale(own);
    auto calmer = std::make_shared<parley::VertexSequence>(*anim);
    for (float& v : calmer->data) v *= 0.25f;
    view.setAnimation(calmer);
    EXPECT_FLOAT_EQ(view.currentMotionScale(), own);  // fixed: the calmer style shows calmer
    view.setFixedMotionScale(0.f);
    EXPECT_LT(view.currentMotionScale(), own);  // per animation: it would look the same
    EXPECT_FALSE(view.hasReference());          // Side by Side has nothing to show yet
    view.setReference(anim, QStringLiteral("clip"));
    EXPECT_TRUE(view.hasReference());
}

TEST(Feedback, InspectorThumbnailsAndLargeViewAreReadable) {
    ProjectDocument doc;
    InspectorPanel panel(&doc);
    for (QListView* grid : panel.findChildren<QListView*>()) EXPECT_GE(grid->iconSize().width(), 96);
    EXPECT_GE(panel.largeView()->minimumHeight(), 300);
}

TEST(Feedback, ClipNamesAreCutAtTheirEndNotInTheMiddle) {
    const QFontMetrics metrics{QFont()};
    const QString name = QStringLiteral("Speaker01_Sentence01_take02");
    const QString cut = elidedClipName(metrics, name, metrics.horizontalAdvance(name) * 2 / 3);
    ASSERT_NE(cut, name);
    EXPECT_TRUE(cut.startsWith(QStringLiteral("Speaker01_S"))) << cut.toStdString();
    EXPECT_EQ(elidedClipName(metrics, name, 10000), name);
}
