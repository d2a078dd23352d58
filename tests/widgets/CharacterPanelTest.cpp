// The Character panel: landmark edits are undo steps on the document, a click on the character
// places the selected landmark where the surface is, Guess the Rest is one step, the fit runs on
// the job runner and produces a binding (cancel and failure keep the previous one), and a bad
// mesh is refused with a dialog naming it.
#include <QApplication>
#include <QFile>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "CharacterFixture.h"
#include "QtTestEnvironment.h"
#include "character/CharacterLandmarkModel.h"
#include "character/CharacterPanel.h"
#include "character/FitReportView.h"
#include "character/LandmarkViewport.h"
#include "common/CoreJob.h"
#include "export/ExportDialog.h"
#include "parley/base/Npy.h"
#include "parley/character/Landmarks.h"

using namespace parley::widgets;
using namespace parley::widgets::testing;

namespace {
void closeMessageBoxes() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w)) box->close();
    QCoreApplication::processEvents();
}

const CharacterLandmark* findLandmark(const ProjectDocument& doc, const QString& name) {
    for (const CharacterLandmark& l : doc.state().character.landmarks)
        if (l.name == name) return &l;
    return nullptr;
}

// A panel on the procedural head with the character loaded.
struct PanelFixture {
    QTemporaryDir dir;
    ProjectDocument doc;
    CharacterPanel panel{&doc};
    QString meshPath;
    PanelFixture() {
        panel.setTemplate(std::make_shared<const parley::Mesh>(testHead().mesh));
        meshPath = writeCharacterMesh(dir);
    }
    void placeSeeds() {
        for (const std::string& seed : parley::character::guessSeedNames())
            panel.placeLandmark(QString::fromStdString(seed), characterLandmark(*panel.rig(), seed));
    }
};
}  // namespace

TEST(CharacterPanel, ListsTheCatalogueWithTheFiveSeedsMarked) {
    PanelFixture f;
    CharacterLandmarkModel* model = f.panel.landmarkModel();
    ASSERT_EQ(model->rowCount(), int(parley::character::landmarkCatalogue().size()));
    EXPECT_GE(model->rowCount(), 12);
    int seeds = 0;
    for (int r = 0; r < model->rowCount(); ++r) {
        if (model->isSeed(r)) {
            ++seeds;
            EXPECT_TRUE(model->data(model->index(r, 0)).toString().startsWith(QStringLiteral("★")));
        }
        EXPECT_EQ(model->statusAt(r), LandmarkStatus::Missing);
        EXPECT_FALSE(model->data(model->index(r, 0), Qt::ToolTipRole).toString().isEmpty());
    }
    EXPECT_EQ(seeds, 5);
    ASSERT_NE(f.panel.rig(), nullptr);
    EXPECT_FALSE(f.panel.canGuess());  // no character yet
}

TEST(CharacterPanel, LandmarkPlacementIsUndoable) {
    PanelFixture f;
    ASSERT_TRUE(f.panel.loadCharacterMesh(f.meshPath));
    ASSERT_NE(f.panel.characterMesh(), nullptr);
    QUndoStack* undo = f.doc.undoStack();
    const int base = undo->count();

    f.panel.placeLandmark(QStringLiteral("nose_tip"), {1, 2, 3});
    ASSERT_NE(findLandmark(f.doc, QStringLiteral("nose_tip")), nullptr);
    EXPECT_EQ(f.panel.landmarkModel()->statusAt(f.panel.landmarkModel()->rowOf(QStringLiteral("nose_tip"))),
              LandmarkStatus::Placed);
    f.panel.placeLandmark(QStringLiteral("nose_tip"), {4, 5, 6});  // a move
    EXPECT_EQ(undo->count(), base + 2);
    EXPECT_TRUE(undo->text(base + 1).contains(QStringLiteral("Move")));
    f.panel.clearLandmark(QStringLiteral("nose_tip"));
    EXPECT_EQ(findLandmark(f.doc, QStringLiteral("nose_tip")), nullptr);

    undo->undo();  // clear
    ASSERT_NE(findLandmark(f.doc, QStringLiteral("nose_tip")), nullptr);
    EXPECT_EQ(findLandmark(f.doc, QStringLiteral("nose_tip"))->position, (std::array<double, 3>{4, 5, 6}));
    undo->undo();  // move
    EXPECT_EQ(findLandmark(f.doc, QStringLiteral("nose_tip"))->position, (std::array<double, 3>{1, 2, 3}));
    undo->undo();  // place
    EXPECT_EQ(findLandmark(f.doc, QStringLiteral("nose_tip")), nullptr);
    EXPECT_EQ(f.panel.landmarkModel()->statusAt(f.panel.landmarkModel()->rowOf(QStringLiteral("nose_tip"))),
              LandmarkStatus::Missing);
    undo->redo();
    EXPECT_EQ(findLandmark(f.doc, QStringLiteral("nose_tip"))->position, (std::array<double, 3>{1, 2, 3}));
}

TEST(CharacterPanel, GuessTheRestRunsOffTheGuiThreadAsOneStepAndMarksTheGuesses) {
    PanelFixture f;
    ASSERT_TRUE(f.panel.loadCharacterMesh(f.meshPath));
    f.placeSeeds();
    ASSERT_TRUE(f.panel.canGuess());
    const int before = f.doc.undoStack()->count();
    ASSERT_TRUE(f.panel.guessRemaining());
    EXPECT_TRUE(f.panel.isBusy());  // on the job runner, not the GUI thread
    ASSERT_TRUE(processUntil([&] { return !f.panel.isBusy(); })) << f.panel.lastError().toStdString();
    EXPECT_EQ(f.doc.undoStack()->count(), before + 1);
    const auto& catalogue = parley::character::landmarkCatalogue();
    EXPECT_EQ(f.doc.state().character.landmarks.size(), int(catalogue.size()));
    CharacterLandmarkModel* model = f.panel.landmarkModel();
    for (int r = 0; r < model->rowCount(); ++r)
        EXPECT_EQ(model->statusAt(r), model->isSeed(r) ? LandmarkStatus::Placed : LandmarkStatus::Guessed)
            << model->nameAt(r).toStdString();
    // The character is the template moved and scaled: a guess lands where the template's landmark is.
    const CharacterLandmark* chin = findLandmark(f.doc, QStringLiteral("chin"));
    ASSERT_NE(chin, nullptr);
    const auto expected = characterLandmark(*f.panel.rig(), "chin");
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(chin->position[std::size_t(k)], expected[std::size_t(k)], 1.0);  // 1 cm
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.doc.state().character.landmarks.size(), 5);
}

TEST(CharacterPanel, AClickOnTheCharacterPlacesTheSelectedLandmarkOnItsSurface) {
    PanelFixture f;
    ASSERT_TRUE(f.panel.loadCharacterMesh(f.meshPath));
    LandmarkViewport* view = f.panel.characterView();
    view->resize(400, 400);
    view->frameAll();
    f.panel.selectLandmark(QStringLiteral("nose_tip"));
    ASSERT_TRUE(view->pickable());
    const auto target = characterLandmark(*f.panel.rig(), "nose_tip");
    const auto at = view->project(glm::vec3(float(target[0]), float(target[1]), float(target[2])));
    ASSERT_TRUE(at.has_value());
    QSignalSpy picked(view, &LandmarkViewport::surfacePicked);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at->toPoint());
    ASSERT_EQ(picked.count(), 1);
    const CharacterLandmark* nose = findLandmark(f.doc, QStringLiteral("nose_tip"));
    ASSERT_NE(nose, nullptr);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(nose->position[std::size_t(k)], target[std::size_t(k)], 0.5);  // within half a pixel's reach
    EXPECT_EQ(f.doc.undoStack()->text(f.doc.undoStack()->count() - 1), QStringLiteral("Place Landmark nose_tip"));
    // The selection moved on to the next landmark still missing.
    EXPECT_NE(f.panel.selectedLandmark(), QStringLiteral("nose_tip"));
    // A click beside the head hits nothing and places nothing.
    const int steps = f.doc.undoStack()->count();
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
    EXPECT_EQ(f.doc.undoStack()->count(), steps);
}

TEST(CharacterPanel, FitRunsOnTheJobRunnerAndProducesABinding) {
    PanelFixture f;
    ASSERT_TRUE(f.panel.loadCharacterMesh(f.meshPath));
    f.placeSeeds();
    ASSERT_TRUE(f.panel.guessRemaining());
    ASSERT_TRUE(processUntil([&] { return !f.panel.isBusy(); }));
    ASSERT_TRUE(f.panel.canFit());
    QSignalSpy progress(f.panel.job(), &CoreJob::progressChanged);
    QSignalSpy finished(f.panel.job(), &CoreJob::finished);
    ASSERT_TRUE(f.panel.startFit());
    EXPECT_TRUE(f.panel.isBusy());
    EXPECT_FALSE(f.panel.canFit());  // one fit at a time
    ASSERT_TRUE(processUntil([&] { return !f.panel.isBusy(); }, 120000));
    ASSERT_EQ(finished.count(), 1) << f.panel.lastError().toStdString();
    EXPECT_GE(progress.count(), 1);
    const auto binding = f.panel.binding();
    ASSERT_NE(binding, nullptr);
    EXPECT_EQ(binding->targetVertexCount(), testHead().mesh.vertexCount());
    EXPECT_EQ(binding->report.targetResidual.size(), testHead().mesh.vertexCount());
    EXPECT_FALSE(binding->report.regions.empty());
    EXPECT_EQ(f.panel.reportView()->table()->rowCount(), int(binding->report.regions.size()));
    EXPECT_LT(binding->report.landmarkRms, 0.05 * binding->report.headSize);
    EXPECT_EQ(f.panel.characterView()->displayMode(), Viewport::DisplayMode::Scalars);  // the residual heat map

    // Use Character: an undo step that makes the binding the active one.
    QSignalSpy active(&f.panel, &CharacterPanel::activeBindingChanged);
    f.panel.setUseCharacter(true);
    EXPECT_EQ(f.panel.activeBinding(), binding);
    ASSERT_EQ(active.count(), 1);
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.panel.activeBinding(), nullptr);

    // The rest pose comes through the transfer unchanged.
    std::vector<float> out(binding->targetVertexCount() * 3);
    binding->transferFrame(binding->sourceRest.data(), out.data());
    double worst = 0;
    for (std::size_t i = 0; i < out.size(); ++i)
        worst = std::max(worst, double(std::abs(out[i] - binding->target.positions[i])));
    EXPECT_LT(worst, 1e-3);

    // Export with the character in use writes its topology: the rest pose comes out as the target.
    QTemporaryDir exportDir;
    auto rest = std::make_shared<parley::VertexSequence>(3, binding->sourceVertexCount(), 30.0);
    for (std::size_t t = 0; t < 3; ++t)
        std::copy(binding->sourceRest.begin(), binding->sourceRest.end(), rest->frame(t));
    ExportDialog dialog(&f.doc, rest, std::make_shared<const parley::Mesh>(testHead().mesh));
    dialog.setCharacter(binding);
    ExportSettings settings;
    settings.format = QStringLiteral("npy");
    settings.path = exportDir.filePath(QStringLiteral("character.npy"));
    dialog.setSettings(settings);
    dialog.startExport();
    ASSERT_TRUE(processUntil([&] { return !dialog.isExporting(); }));
    const parley::NpyArray written = parley::readNpy(settings.path.toStdString());
    ASSERT_EQ(written.shape, (std::vector<std::size_t>{3, binding->targetVertexCount() * 3}));
    EXPECT_NEAR(written.data[5], binding->target.positions[5], 1e-3);

    // Cancelled straight away: the previous binding stays.
    ASSERT_TRUE(f.panel.startFit());
    QSignalSpy cancelled(f.panel.job(), &CoreJob::cancelled);
    f.panel.cancelFit();
    ASSERT_TRUE(processUntil([&] { return !f.panel.isBusy(); }, 120000));
    EXPECT_EQ(cancelled.count(), 1);
    EXPECT_EQ(f.panel.binding(), binding);

    // A landmark off the mesh fails the fit: a dialog names the character, the binding stays.
    f.panel.placeLandmark(QStringLiteral("nose_tip"), {900, 900, 900});
    QSignalSpy failed(f.panel.job(), &CoreJob::failed);
    ASSERT_TRUE(f.panel.startFit());
    ASSERT_TRUE(processUntil([&] { return !f.panel.isBusy(); }, 120000));
    ASSERT_EQ(failed.count(), 1);
    EXPECT_TRUE(f.panel.lastError().contains(QStringLiteral("character.obj"))) << f.panel.lastError().toStdString();
    EXPECT_EQ(f.panel.binding(), binding);
    closeMessageBoxes();
}

TEST(CharacterPanel, ABadMeshIsRefusedWithADialogAndChangesNothing) {
    PanelFixture f;
    ASSERT_TRUE(f.panel.loadCharacterMesh(f.meshPath));
    f.panel.placeLandmark(QStringLiteral("nose_tip"), {1, 2, 3});
    const ProjectState before = f.doc.state();
    const QString bad = f.dir.filePath(QStringLiteral("broken.obj"));
    {
        QFile file(bad);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("this is not a mesh\nv 1 2\nf 1 2 9\n");
    }
    EXPECT_FALSE(f.panel.loadCharacterMesh(bad));
    EXPECT_TRUE(f.doc.state() == before);
    EXPECT_TRUE(f.panel.lastError().contains(QStringLiteral("broken.obj"))) << f.panel.lastError().toStdString();
    bool dialog = false;
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible())
            dialog = box->text().contains(QStringLiteral("broken.obj"));
    EXPECT_TRUE(dialog);
    closeMessageBoxes();
    EXPECT_FALSE(f.panel.loadCharacterMesh(f.dir.filePath(QStringLiteral("missing.fbx"))));
    EXPECT_TRUE(f.panel.lastError().contains(QStringLiteral("missing.fbx")));
    closeMessageBoxes();
    EXPECT_EQ(f.panel.characterMesh()->vertexCount(), testHead().mesh.vertexCount());
}
