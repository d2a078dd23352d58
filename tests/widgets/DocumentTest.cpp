// The project document: every edit is one undo step, undo/redo restore exactly, slider drags
// merge, and each edit announces what changed.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "document/ProjectDocument.h"

using namespace parley::widgets;

namespace {
StyleEntry clip(const QString& id, double weight = 1.0) {
    StyleEntry e;
    e.id = id;
    e.name = QStringLiteral("clip ") + id;
    e.path = QStringLiteral("/data/") + id + QStringLiteral(".npy");
    e.weight = weight;
    return e;
}
}  // namespace

TEST(ProjectDocument, PathEditsUndoAndRedo) {
    ProjectDocument doc;
    EXPECT_FALSE(doc.isModified());
    doc.setAudioPath(QStringLiteral("/a/line.wav"));
    doc.setCheckpointPath(QStringLiteral("/m/model.parleymodel"));
    doc.setTemplatePath(QStringLiteral("/t/head.obj"));
    EXPECT_TRUE(doc.isModified());
    EXPECT_EQ(doc.undoStack()->count(), 3);
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.state().templatePath.isEmpty());
    EXPECT_EQ(doc.state().checkpointPath, QStringLiteral("/m/model.parleymodel"));
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_EQ(doc.state(), ProjectState{});
    EXPECT_FALSE(doc.isModified());
    doc.undoStack()->redo();
    EXPECT_EQ(doc.state().audioPath, QStringLiteral("/a/line.wav"));
    // Setting the same value again is not an edit.
    doc.setAudioPath(QStringLiteral("/a/line.wav"));
    EXPECT_EQ(doc.undoStack()->index(), 1);
}

TEST(ProjectDocument, StyleMixEditsAreUndoable) {
    ProjectDocument doc;
    doc.addStyleClips({clip(QStringLiteral("a")), clip(QStringLiteral("b"))});
    ASSERT_EQ(doc.state().styleMix.size(), 2);
    doc.addStyleClips({clip(QStringLiteral("a"))});  // duplicate id: ignored, no command
    EXPECT_EQ(doc.undoStack()->count(), 1);
    doc.addStyleClips({clip(QStringLiteral("c"))}, 0);
    EXPECT_EQ(doc.state().styleMix.front().id, QStringLiteral("c"));
    doc.removeStyleClip(1);
    EXPECT_EQ(doc.styleRow(QStringLiteral("a")), -1);
    doc.undoStack()->undo();
    EXPECT_EQ(doc.styleRow(QStringLiteral("a")), 1);
    doc.undoStack()->undo();
    EXPECT_EQ(doc.styleRow(QStringLiteral("c")), -1);
    EXPECT_EQ(doc.state().styleMix.size(), 2);
}

TEST(ProjectDocument, WeightDragMergesIntoOneStep) {
    ProjectDocument doc;
    doc.addStyleClips({clip(QStringLiteral("a")), clip(QStringLiteral("b"))});
    const int before = doc.undoStack()->count();
    for (double w : {0.9, 0.7, 0.5, 0.25}) doc.setStyleWeight(0, w);
    EXPECT_EQ(doc.undoStack()->count(), before + 1);
    EXPECT_DOUBLE_EQ(doc.state().styleMix[0].weight, 0.25);
    doc.setStyleWeight(1, 2.0);  // another row: its own step
    EXPECT_EQ(doc.undoStack()->count(), before + 2);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(doc.state().styleMix[0].weight, 1.0);
    EXPECT_DOUBLE_EQ(doc.state().styleMix[1].weight, 1.0);
    doc.setStyleWeight(0, -3.0);  // clamped, never negative
    EXPECT_DOUBLE_EQ(doc.state().styleMix[0].weight, 0.0);
}

TEST(ProjectDocument, SoloAndReset) {
    ProjectDocument doc;
    doc.addStyleClips({clip(QStringLiteral("a"), 0.3), clip(QStringLiteral("b"), 0.6), clip(QStringLiteral("c"), 1.7)});
    doc.soloStyleClip(1);
    EXPECT_EQ(doc.state().styleMix[0].weight, 0.0);
    EXPECT_EQ(doc.state().styleMix[1].weight, 1.0);
    EXPECT_EQ(doc.state().styleMix[2].weight, 0.0);
    doc.resetStyleWeights();
    for (const StyleEntry& e : doc.state().styleMix) EXPECT_EQ(e.weight, 1.0);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    EXPECT_DOUBLE_EQ(doc.state().styleMix[0].weight, 0.3);
    EXPECT_DOUBLE_EQ(doc.state().styleMix[2].weight, 1.7);
}

TEST(ProjectDocument, RegionsAndExportSettings) {
    ProjectDocument doc;
    RegionAdjustment brows;
    brows.name = QStringLiteral("brows");
    brows.vertices = {1, 2, 3};
    brows.gain = 1.5;
    doc.addRegion(brows);
    doc.setRegionGain(0, 1.6);
    doc.setRegionGain(0, 1.8);
    EXPECT_EQ(doc.undoStack()->count(), 2);
    EXPECT_DOUBLE_EQ(doc.state().regions[0].gain, 1.8);
    ExportSettings ex;
    ex.format = QStringLiteral("mdd");
    ex.path = QStringLiteral("/out/a.mdd");
    ex.firstFrame = 3;
    doc.setExportSettings(ex);
    EXPECT_EQ(doc.state().exportSettings, ex);
    doc.removeRegion(0);
    EXPECT_TRUE(doc.state().regions.isEmpty());
    doc.undoStack()->undo();
    EXPECT_EQ(doc.state().regions[0].name, QStringLiteral("brows"));
    doc.undoStack()->undo();
    EXPECT_EQ(doc.state().exportSettings, ExportSettings{});
}

TEST(ProjectDocument, ChangedSignalSaysWhatChanged) {
    ProjectDocument doc;
    doc.addStyleClips({clip(QStringLiteral("a"))});
    QList<DocumentChange> seen;
    QObject::connect(&doc, &ProjectDocument::changed, [&](const DocumentChange& c) { seen.append(c); });
    doc.setStyleWeight(0, 0.5);
    doc.setAudioPath(QStringLiteral("/x.wav"));
    doc.undoStack()->undo();
    ASSERT_EQ(seen.size(), 3);
    EXPECT_EQ(seen[0].kind, DocumentChange::StyleWeight);
    EXPECT_EQ(seen[0].index, 0);
    EXPECT_EQ(seen[1].kind, DocumentChange::Audio);
    EXPECT_EQ(seen[2].kind, DocumentChange::Audio);
}
