// The export dialog writes through core's writers on a worker, with the frame range it shows,
// and records the settings in the document as one undoable edit.
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "export/ExportDialog.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceIO.h"

using namespace parley::widgets;

namespace {
std::shared_ptr<parley::VertexSequence> ramp(std::size_t frames, std::size_t vertices) {
    auto s = std::make_shared<parley::VertexSequence>(frames, vertices, 25.0);
    for (std::size_t t = 0; t < frames; ++t)
        for (std::size_t i = 0; i < vertices * 3; ++i) s->frame(t)[i] = float(t) + 0.001f * float(i);
    return s;
}
std::shared_ptr<parley::Mesh> triangle() {
    auto m = std::make_shared<parley::Mesh>();
    m->positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    m->addFace({0, 1, 2});
    return m;
}
}  // namespace

TEST(ExportDialog, WritesTheChosenRangeAndRemembersIt) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(10, 3), triangle());
    ExportSettings s;
    s.format = QStringLiteral("npy");
    s.path = dir.filePath(QStringLiteral("out.npy"));
    s.firstFrame = 2;
    s.lastFrame = 6;
    dialog.setSettings(s);
    QSignalSpy done(&dialog, &ExportDialog::exported);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    ASSERT_EQ(done.count(), 1);
    const parley::NpyArray a = parley::readNpy(s.path.toStdString());
    ASSERT_EQ(a.shape, (std::vector<std::size_t>{4, 9}));   // frames 2..5, 3 vertices x 3
    EXPECT_FLOAT_EQ(a.data[0], 2.f);
    EXPECT_FLOAT_EQ(a.data[9], 3.f);
    EXPECT_EQ(doc.state().exportSettings, dialog.settings());
    EXPECT_EQ(doc.undoStack()->count(), 1);
}

TEST(ExportDialog, MddKeepsFrameTimes) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(8, 2), triangle());
    ExportSettings s;
    s.format = QStringLiteral("mdd");
    s.path = dir.filePath(QStringLiteral("out.mdd"));
    dialog.setSettings(s);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    const parley::VertexSequence back = parley::readSequence(s.path.toStdString());
    EXPECT_EQ(back.frames, 8u);
    EXPECT_EQ(back.vertices, 2u);
    EXPECT_NEAR(back.fps, 25.0, 1e-3);
    EXPECT_FLOAT_EQ(back.frame(7)[0], 7.f);
}

// 60 fps from a 25 fps animation is twice the frames over the same duration, resampled in time;
// the dialog says so before writing.
TEST(ExportDialog, AnotherFrameRateResamplesInTime) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(10, 2), triangle());
    ExportSettings s;
    s.format = QStringLiteral("mdd");
    s.path = dir.filePath(QStringLiteral("out.mdd"));
    s.fps = 50.0;
    dialog.setSettings(s);
    bool said = false;
    for (QLabel* l : dialog.findChildren<QLabel*>()) said = said || l->text().startsWith(QStringLiteral("20 frames at 50 fps (0.40 s)"));
    EXPECT_TRUE(said);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    const parley::VertexSequence back = parley::readSequence(s.path.toStdString());
    ASSERT_EQ(back.frames, 20u);
    EXPECT_NEAR(back.fps, 50.0, 1e-3);
    EXPECT_NEAR(back.duration(), 0.4, 1e-6);
    EXPECT_FLOAT_EQ(back.frame(2)[0], 1.f);    // t = 0.04 s is source frame 1
    EXPECT_FLOAT_EQ(back.frame(3)[0], 1.5f);   // halfway between frames 1 and 2
}

TEST(ExportDialog, SixtyFpsFromThirtyIsTwiceTheFrames) {
    QTemporaryDir dir;
    ProjectDocument doc;
    auto anim = ramp(93, 2);
    anim->fps = 30.0;
    ExportDialog dialog(&doc, anim, triangle());
    ExportSettings s;
    s.format = QStringLiteral("pc2");
    s.path = dir.filePath(QStringLiteral("out.pc2"));
    s.fps = 60.0;
    dialog.setSettings(s);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    const parley::VertexSequence back = parley::readPc2(s.path.toStdString(), 60.0);
    EXPECT_EQ(back.frames, 186u);
}

TEST(ExportDialog, EveryExportOfOneDialogIsOneUndoStep) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(6, 2), triangle());
    for (const char* format : {"npy", "mdd", "pc2"}) {
        ExportSettings s;
        s.format = QString::fromLatin1(format);
        s.path = dir.filePath(QStringLiteral("out.") + s.format);
        dialog.setSettings(s);
        dialog.startExport();
        ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    }
    EXPECT_EQ(doc.undoStack()->count(), 1);
    EXPECT_EQ(doc.state().exportSettings.format, QStringLiteral("pc2"));
    doc.undoStack()->undo();
    EXPECT_EQ(doc.state().exportSettings, ExportSettings{});
    ExportDialog second(&doc, ramp(6, 2), triangle());   // another dialog: another step
    ExportSettings s;
    s.format = QStringLiteral("npy");
    s.path = dir.filePath(QStringLiteral("again.npy"));
    second.setSettings(s);
    second.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !second.isExporting(); }));
    EXPECT_EQ(doc.undoStack()->count(), 1);   // the undone step was replaced
    EXPECT_EQ(doc.undoStack()->index(), 1);
}
