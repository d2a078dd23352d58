// The style library lists the loaded model's training set: the train split of the dataset its
// checkpoint names, as a group of its own that survives opening another dataset; when that
// folder is gone it lists nothing and says where it looked.
#include <QFileInfo>
#include <QPixmap>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "library/LibraryPanel.h"
#include "parley/model/Animator.h"
#include "parley/model/Trainer.h"
#include "parley/synth/CorpusGenerator.h"

using namespace parley::widgets;
using parley::widgets::testing::processUntil;

namespace {
// 3 speakers x 2 sentences: Speaker01 trains, Speaker02 validates, Speaker03 tests.
QString tinyCorpus(const QTemporaryDir& dir) {
    parley::synth::CorpusOptions o;
    o.outDir = dir.filePath(QStringLiteral("corpus")).toStdString();
    o.speakers = 3;
    o.sentences = 2;
    o.workers = 2;
    parley::synth::generateCorpus(o);
    return QString::fromStdString(o.outDir);
}
}  // namespace

TEST(LibraryTrainingSet, ListsTheTrainSplitAsItsOwnGroup) {
    QTemporaryDir dir;
    const QString corpus = tinyCorpus(dir);
    LibraryPanel panel;
    QSignalSpy shown(&panel, &LibraryPanel::trainingSetShown);
    panel.showTrainingSet(QStringLiteral("tiny"), corpus);
    ASSERT_TRUE(processUntil([&] { return shown.count() == 1; }, 60000)) << panel.statusText().toStdString();
    const QString group = QStringLiteral("Training set of tiny");
    EXPECT_EQ(panel.trainingSetGroup(), group);
    EXPECT_EQ(shown.at(0).at(1).toInt(), 2);
    StyleLibraryModel* model = panel.model();
    ASSERT_EQ(model->rowCount(), 2);
    for (int r = 0; r < model->rowCount(); ++r) {
        const QModelIndex i = model->index(r);
        EXPECT_EQ(i.data(StyleLibraryModel::GroupRole).toString(), group);
        EXPECT_TRUE(i.data(Qt::DisplayRole).toString().startsWith(QStringLiteral("Speaker01")))
            << i.data().toString().toStdString();
        EXPECT_GT(i.data(StyleLibraryModel::DurationRole).toDouble(), 0.2);
        EXPECT_FALSE(i.data(Qt::DecorationRole).value<QPixmap>().isNull());
        EXPECT_FALSE(model->clip(r).sparkline.isEmpty());
        EXPECT_TRUE(model->clip(r).id.startsWith(QStringLiteral("training:")));
    }
    EXPECT_TRUE(panel.statusText().contains(corpus));

    // Opening the whole dataset replaces the other clips but keeps the training set. A folder
    // asked for while another is read supersedes it: only the newer one is opened (or fails).
    QSignalSpy opened(&panel, &LibraryPanel::datasetOpened);
    QSignalSpy failures(&panel, &LibraryPanel::failed);
    panel.openDataset(dir.filePath(QStringLiteral("nowhere")));
    panel.openDataset(corpus);
    ASSERT_TRUE(processUntil([&] { return opened.count() == 1; }, 60000));
    EXPECT_EQ(opened.at(0).at(0).toString(), corpus);
    EXPECT_EQ(model->rowCount(), 6 + 2);
    processUntil([] { return false; }, 300);  // nothing more arrives from the first folder
    EXPECT_EQ(opened.count(), 1);
    EXPECT_EQ(failures.count(), 0);

    // Another model without a dataset removes the group.
    panel.showTrainingSet(QStringLiteral("other"), QString());
    EXPECT_EQ(model->rowCount(), 6);
    EXPECT_TRUE(panel.trainingSetGroup().isEmpty());
}

TEST(LibraryTrainingSet, MissingFolderListsNothingAndSaysWhere) {
    QTemporaryDir dir;
    const QString gone = dir.filePath(QStringLiteral("moved-away"));
    LibraryPanel panel;
    QSignalSpy missing(&panel, &LibraryPanel::trainingSetMissing);
    panel.showTrainingSet(QStringLiteral("default"), gone);
    EXPECT_EQ(missing.count(), 1);
    EXPECT_EQ(panel.model()->rowCount(), 0);
    EXPECT_TRUE(panel.trainingSetGroup().isEmpty());
    // The folder is on the machine the model was trained on: not in the message, only in its tooltip.
    EXPECT_FALSE(panel.statusText().contains(gone)) << panel.statusText().toStdString();
    EXPECT_TRUE(panel.statusText().contains(QStringLiteral("not on this machine"))) << panel.statusText().toStdString();
    EXPECT_TRUE(panel.statusToolTip().contains(gone)) << panel.statusToolTip().toStdString();
    // ... and points at the way to get a corpus: the Generate… button, which asks the window for it.
    EXPECT_TRUE(panel.statusText().contains(QStringLiteral("Generate…"))) << panel.statusText().toStdString();
    QSignalSpy generate(&panel, &LibraryPanel::generateCorpusRequested);
    QPushButton* button = nullptr;
    for (auto* b : panel.findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Generate…")) button = b;
    ASSERT_NE(button, nullptr);
    button->click();
    EXPECT_EQ(generate.count(), 1);
}

TEST(LibraryTrainingSet, CheckpointNamesTheDatasetItWasTrainedOn) {
    QTemporaryDir dir;
    const QString corpus = tinyCorpus(dir);
    parley::model::TrainOptions o;
    o.dataDir = corpus.toStdString();
    o.runDir = dir.filePath(QStringLiteral("run")).toStdString();
    o.config = "tiny";
    o.maxSteps = 1;
    o.threads = 1;
    const std::string checkpoint = parley::model::train(o, {}, {});
    const parley::model::Animator animator(checkpoint);
    EXPECT_EQ(QFileInfo(QString::fromStdString(animator.info().datasetDir)).canonicalFilePath(),
              QFileInfo(corpus).canonicalFilePath());

    // As the main window does on modelChanged.
    LibraryPanel panel;
    QSignalSpy shown(&panel, &LibraryPanel::trainingSetShown);
    panel.showTrainingSet(QFileInfo(QString::fromStdString(animator.info().path)).completeBaseName(),
                          QString::fromStdString(animator.info().datasetDir));
    ASSERT_TRUE(processUntil([&] { return shown.count() == 1; }, 60000)) << panel.statusText().toStdString();
    EXPECT_EQ(panel.trainingSetGroup(), QStringLiteral("Training set of checkpoint"));
    EXPECT_EQ(panel.model()->rowCount(), 2);
}
