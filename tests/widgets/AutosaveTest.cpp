// Autosave and recovery: unsaved work is written to the recovery folder, a later session finds
// it and restores it as unsaved changes of the original project; a clean save removes it.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "document/Autosave.h"
#include "document/ProjectDocument.h"

using namespace parley::widgets;

TEST(Autosave, WritesOnlyUnsavedWorkAndRecoversIt) {
    QTemporaryDir dir;
    const QString recovery = dir.filePath(QStringLiteral("recovery"));
    const QString project = dir.filePath(QStringLiteral("scene.parley"));
    {
        ProjectDocument doc;
        doc.setAudioPath(dir.filePath(QStringLiteral("first.wav")));
        doc.save(project);
        Autosave autosave(&doc, recovery);
        EXPECT_FALSE(autosave.saveNow());  // nothing unsaved
        doc.setAudioPath(dir.filePath(QStringLiteral("second.wav")));
        StyleEntry e;
        e.id = QStringLiteral("clip");
        e.name = QStringLiteral("clip");
        e.path = dir.filePath(QStringLiteral("clip.npy"));
        doc.addStyleClips({e});
        EXPECT_TRUE(autosave.saveNow());
        EXPECT_TRUE(QFile::exists(autosave.recoveryFile()));
        // The session "crashes": neither saved nor discarded. Destroying the objects must not
        // remove the copy (only a clean save or a normal close does).
    }
    ProjectDocument doc;
    Autosave next(&doc, recovery);
    const auto found = next.candidates();
    ASSERT_EQ(found.size(), 1);
    EXPECT_EQ(found[0].originalPath, QFileInfo(project).absoluteFilePath());
    EXPECT_FALSE(found[0].savedAt.isEmpty());
    next.recover(found[0]);
    EXPECT_EQ(doc.state().audioPath, dir.filePath(QStringLiteral("second.wav")));
    ASSERT_EQ(doc.state().styleMix.size(), 1);
    EXPECT_EQ(doc.state().styleMix[0].path, dir.filePath(QStringLiteral("clip.npy")));
    EXPECT_EQ(doc.filePath(), QFileInfo(project).absoluteFilePath());
    EXPECT_TRUE(doc.isModified());             // recovered work is not yet saved
    EXPECT_TRUE(next.candidates().isEmpty());  // and the copy is consumed

    EXPECT_TRUE(next.saveNow());
    EXPECT_TRUE(QFile::exists(next.recoveryFile()));
    doc.save(project);  // a clean save removes this session's copy
    EXPECT_FALSE(QFile::exists(next.recoveryFile()));
}
