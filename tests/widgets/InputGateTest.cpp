// A file that cannot be used is refused before it replaces the working one: a text file opened as
// audio, an 8-vertex cube as the template of a 5,336-vertex model. The document keeps its audio
// and template, nothing goes on the undo stack, and a dialog names the file and the problem.
#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QWidget>
#include <gtest/gtest.h>

#include "MessageBoxes.h"
#include "QtTestEnvironment.h"
#include "document/InputGate.h"
#include "document/ProjectDocument.h"
#include "parley/base/Audio.h"
#include "parley/base/MeshIO.h"

using namespace parley::widgets;
using parley::widgets::testing::closeMessageBoxes;
using parley::widgets::testing::shownMessageBox;

namespace {
void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
}

QString cube(const QTemporaryDir& dir) {
    parley::Mesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.insert(m.positions.end(), {float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)});
    const std::uint32_t quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                       {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& q : quads) m.addFace({q[0], q[1], q[2], q[3]});
    const QString path = dir.filePath(QStringLiteral("cube.obj"));
    parley::writeMesh(path.toStdString(), m);
    return path;
}

}  // namespace

TEST(InputGate, TextFileAsAudioIsRefusedAndTheAudioStays) {
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("good.wav"));
    parley::writeWav(good.toStdString(), std::vector<float>(8000, 0.1f), 16000);
    const QString bad = dir.filePath(QStringLiteral("notes.wav"));
    writeText(bad, "this is not audio\n");
    QWidget window;
    ProjectDocument doc;
    InputGate gate(&doc, &window);
    ASSERT_TRUE(gate.setAudio(good));
    const ProjectState before = doc.state();
    const int steps = doc.undoStack()->count();
    EXPECT_FALSE(gate.setAudio(bad));
    EXPECT_EQ(doc.state(), before);
    EXPECT_EQ(doc.undoStack()->count(), steps);
    QMessageBox* box = shownMessageBox();
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(box->text().contains(QStringLiteral("notes.wav")));
    EXPECT_FALSE(box->informativeText().isEmpty());
    closeMessageBoxes();
}

TEST(InputGate, TemplateOfAnotherVertexCountIsRefused) {
    QTemporaryDir dir;
    QWidget window;
    ProjectDocument doc;
    InputGate gate(&doc, &window);
    gate.setVertexCounts([] { return std::size_t(5336); }, 5336);
    const ProjectState before = doc.state();
    EXPECT_FALSE(gate.setTemplate(cube(dir)));
    EXPECT_EQ(doc.state(), before);
    EXPECT_EQ(doc.undoStack()->count(), 0);
    QMessageBox* box = shownMessageBox();
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(box->text().contains(QStringLiteral("cube.obj")));
    EXPECT_TRUE(box->informativeText().contains(QStringLiteral("8 vertices")));
    closeMessageBoxes();
    // Without a model the cube is a valid template.
    gate.setVertexCounts([] { return std::size_t(0); }, 5336);
    EXPECT_TRUE(gate.setTemplate(cube(dir)));
    EXPECT_EQ(doc.state().templatePath, QFileInfo(cube(dir)).absoluteFilePath());
}
