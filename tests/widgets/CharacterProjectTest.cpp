// The character in the project: landmarks, mesh and binding paths round-trip through .parley
// (paths relative to the project), and saving a project with a fitted binding writes the binding
// beside it, so reopening the project restores the talking character.
#include <QDir>
#include <QMessageBox>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "CharacterFixture.h"
#include "QtTestEnvironment.h"
#include "character/CharacterPanel.h"
#include "document/ProjectFile.h"
#include "parley/base/Error.h"
#include "parley/character/Landmarks.h"

using namespace parley::widgets;
using namespace parley::widgets::testing;

TEST(CharacterProject, TheCharacterRoundTripsThroughTheProjectFile) {
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("p.parley"));
    ProjectState s;
    s.character.meshPath = dir.filePath(QStringLiteral("chars/head.fbx"));
    s.character.bindingPath = dir.filePath(QStringLiteral("chars/head.parleychar"));
    s.character.inUse = true;
    s.character.landmarks = {{QStringLiteral("nose_tip"), {0.5, -1.25, 12.0}, false},
                             {QStringLiteral("chin"), {0.25, -9.5, 8.125}, true}};
    const QByteArray json = serializeProject(s, project);
    EXPECT_TRUE(json.contains("\"chars/head.parleychar\""));  // relative to the project
    const ProjectState back = deserializeProject(json, project);
    EXPECT_TRUE(back.character == s.character);
    EXPECT_TRUE(back == s);

    // Projects from before characters have none; a broken landmark is named.
    ProjectState plain;
    EXPECT_FALSE(serializeProject(plain, project).contains("character"));
    EXPECT_TRUE(deserializeProject(serializeProject(plain, project), project).character.isEmpty());
    QByteArray broken = json;
    broken.replace("\"nose_tip\"", "\"\"");
    EXPECT_THROW(deserializeProject(broken, project), parley::Error);
}

TEST(CharacterProject, ReopeningAProjectRestoresTheFittedCharacter) {
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("talking.parley"));
    const QString meshPath = writeCharacterMesh(dir);
    std::shared_ptr<const parley::character::CharacterBinding> fitted;
    QVector<CharacterLandmark> landmarks;
    {
        ProjectDocument doc;
        CharacterPanel panel(&doc);
        panel.setTemplate(std::make_shared<const parley::Mesh>(testHead().mesh));
        ASSERT_TRUE(panel.loadCharacterMesh(meshPath));
        for (const std::string& seed : parley::character::guessSeedNames())
            panel.placeLandmark(QString::fromStdString(seed), characterLandmark(*panel.rig(), seed));
        ASSERT_TRUE(panel.guessRemaining());
        ASSERT_TRUE(processUntil([&] { return !panel.isBusy(); }));
        ASSERT_TRUE(panel.startFit());
        ASSERT_TRUE(processUntil([&] { return !panel.isBusy(); }, 120000));
        ASSERT_NE(panel.binding(), nullptr) << panel.lastError().toStdString();
        panel.setUseCharacter(true);
        fitted = panel.binding();
        landmarks = doc.state().character.landmarks;
        panel.saveBindingWithProject(project);  // what File > Save does first
        doc.save(project);
        EXPECT_FALSE(doc.isModified());
        EXPECT_EQ(doc.state().character.bindingPath, dir.filePath(QStringLiteral("talking.parleychar")));
        // Undoing that step does not lose the fit: it is the unsaved binding again.
        doc.undoStack()->undo();
        EXPECT_EQ(panel.binding(), fitted);
        doc.undoStack()->redo();
        EXPECT_EQ(panel.binding(), fitted);
    }
    ASSERT_TRUE(QFileInfo::exists(dir.filePath(QStringLiteral("talking.parleychar"))));

    ProjectDocument doc;
    CharacterPanel panel(&doc);
    panel.setTemplate(std::make_shared<const parley::Mesh>(testHead().mesh));
    doc.load(project);
    EXPECT_EQ(doc.state().character.landmarks, landmarks);
    EXPECT_EQ(doc.state().character.meshPath, meshPath);
    EXPECT_TRUE(doc.state().character.inUse);
    const auto restored = panel.activeBinding();
    ASSERT_NE(restored, nullptr) << panel.lastError().toStdString();
    EXPECT_EQ(restored->targetVertexCount(), fitted->targetVertexCount());
    EXPECT_EQ(restored->bindings.size(), fitted->bindings.size());
    EXPECT_EQ(restored->target.positions, fitted->target.positions);
    ASSERT_NE(panel.characterMesh(), nullptr);
    EXPECT_EQ(panel.characterMesh()->vertexCount(), fitted->targetVertexCount());
    EXPECT_TRUE(panel.lastError().isEmpty()) << panel.lastError().toStdString();
}

TEST(CharacterProject, AMissingBindingIsNamedAndTheProjectStillOpens) {
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("p.parley"));
    ProjectState s;
    s.character.bindingPath = dir.filePath(QStringLiteral("gone.parleychar"));
    s.character.inUse = true;
    writeProjectFile(project, s);
    ProjectDocument doc;
    CharacterPanel panel(&doc);
    doc.load(project);
    EXPECT_EQ(panel.activeBinding(), nullptr);
    EXPECT_TRUE(panel.lastError().contains(QStringLiteral("gone.parleychar"))) << panel.lastError().toStdString();
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w)) box->close();
}
