// The .parley format: a full round trip, paths relative to the project, and errors that name
// the file.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "parley/base/Error.h"

using namespace parley::widgets;

namespace {
ProjectState sampleState(const QString& root) {
    ProjectState s;
    s.checkpointPath = root + QStringLiteral("/models/m.parleymodel");
    s.templatePath = QStringLiteral("/elsewhere/head.obj");
    s.audioPath = root + QStringLiteral("/audio/line.flac");
    StyleEntry a;
    a.id = root + QStringLiteral("/data/FaceTalk_1.npy#FaceTalk/sentence01");
    a.name = QStringLiteral("FaceTalk · sentence01");
    a.path = root + QStringLiteral("/data/FaceTalk_1.npy");
    a.fps = 60;
    a.stride = 2;
    a.weight = 0.75;
    StyleEntry b;
    b.id = QStringLiteral("/seq/b.pc2");
    b.name = QStringLiteral("b");
    b.path = QStringLiteral("/seq/b.pc2");
    b.weight = 0.0;
    s.styleMix = {a, b};
    RegionAdjustment brows;
    brows.name = QStringLiteral("brows");
    brows.vertices = {10, 11, 12, 400};
    brows.gain = 1.5;
    RegionAdjustment lips;
    lips.name = QStringLiteral("lips");
    lips.elements = {3, 17};
    lips.gain = 0.8;
    s.regions = {brows, lips};
    s.exportSettings.format = QStringLiteral("obj");
    s.exportSettings.path = root + QStringLiteral("/out/frames");
    s.exportSettings.firstFrame = 5;
    s.exportSettings.lastFrame = 90;
    s.exportSettings.fps = 25;
    return s;
}
}  // namespace

TEST(ProjectFile, RoundTripKeepsEverything) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("scene.parley"));
    const ProjectState s = sampleState(dir.path());
    writeProjectFile(path, s);
    EXPECT_EQ(readProjectFile(path), s);

    // Paths inside the project folder are stored relative to it, others absolute.
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray json = f.readAll();
    EXPECT_TRUE(json.contains("\"models/m.parleymodel\""));
    EXPECT_TRUE(json.contains("\"/elsewhere/head.obj\""));
}

TEST(ProjectFile, MovedFolderStillResolves) {
    QTemporaryDir a, b;
    const ProjectState s = sampleState(a.path());
    writeProjectFile(a.filePath(QStringLiteral("p.parley")), s);
    QFile::copy(a.filePath(QStringLiteral("p.parley")), b.filePath(QStringLiteral("p.parley")));
    const ProjectState moved = readProjectFile(b.filePath(QStringLiteral("p.parley")));
    EXPECT_EQ(moved.checkpointPath, b.path() + QStringLiteral("/models/m.parleymodel"));
    EXPECT_EQ(moved.templatePath, QStringLiteral("/elsewhere/head.obj"));
}

TEST(ProjectFile, DocumentSaveAndLoad) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("doc.parley"));
    ProjectDocument doc;
    doc.reset(sampleState(dir.path()));
    doc.setStyleWeight(0, 0.5);
    ASSERT_TRUE(doc.isModified());
    doc.save(path);
    EXPECT_FALSE(doc.isModified());
    EXPECT_EQ(doc.filePath(), QFileInfo(path).absoluteFilePath());
    ProjectDocument other;
    other.load(path);
    EXPECT_EQ(other.state(), doc.state());
    EXPECT_FALSE(other.isModified());
    EXPECT_EQ(other.undoStack()->count(), 0);
}

TEST(ProjectFile, ErrorsNameTheFile) {
    const QString p = QStringLiteral("/tmp/broken.parley");
    auto message = [&](const QByteArray& json) -> std::string {
        try {
            deserializeProject(json, p);
        } catch (const parley::Error& e) {
            return e.what();
        }
        return {};
    };
    EXPECT_NE(message("{ not json").find("broken.parley: not valid JSON"), std::string::npos);
    EXPECT_NE(message("[1, 2]").find("not a JSON object"), std::string::npos);
    EXPECT_NE(message(R"({"format":"something-else","version":1})").find("not a Parley project"), std::string::npos);
    EXPECT_NE(message(R"({"format":"parley-project","version":99})").find("version 99"), std::string::npos);
    EXPECT_NE(message(R"({"format":"parley-project","version":1,"styleMix":[{"id":"a","weight":-1}]})")
                  .find("negative weight"),
              std::string::npos);
    EXPECT_NE(message(R"({"format":"parley-project","version":1,"regions":[{"name":"r","vertices":[1,-2]}]})")
                  .find("non-negative"),
              std::string::npos);
    ProjectDocument doc;
    doc.setAudioPath(QStringLiteral("/keep.wav"));
    EXPECT_THROW(doc.load(QStringLiteral("/nonexistent/dir/x.parley")), parley::Error);
    EXPECT_EQ(doc.state().audioPath, QStringLiteral("/keep.wav"));  // a failed load changes nothing
}
