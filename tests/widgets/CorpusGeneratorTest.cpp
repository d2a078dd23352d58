// The training monitor's "Generate…" dialog: a tiny corpus generated on the worker fills the
// dataset folder; cancel stops it without touching the field; a folder that cannot be written
// is named in a message box before anything runs.
#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "training/CorpusGeneratorDialog.h"
#include "training/CorpusJob.h"
#include "training/TrainingMonitor.h"

using namespace parley::widgets;
using parley::synth::CorpusOptions;
using parley::widgets::testing::processUntil;

namespace {
QMessageBox* visibleMessageBox() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible()) return box;
    return nullptr;
}

// Opens the monitor's generator set to write `speakers` x 2 sentences into DIR/corpus.
CorpusGeneratorDialog* smallCorpusDialog(TrainingMonitor& monitor, const QTemporaryDir& dir, int speakers) {
    CorpusGeneratorDialog* dialog = monitor.openCorpusGenerator();
    CorpusOptions o = dialog->options();
    o.outDir = dir.filePath(QStringLiteral("corpus")).toStdString();
    o.speakers = speakers;
    o.sentences = 2;
    dialog->setOptions(o);
    return dialog;
}
}  // namespace

TEST(CorpusGenerator, StartsWithTheDocumentedDefaults) {
    TrainingMonitor monitor;
    CorpusGeneratorDialog* dialog = monitor.openCorpusGenerator();
    const CorpusOptions o = dialog->options();
    EXPECT_EQ(o.speakers, 36);
    EXPECT_EQ(o.sentences, 20);
    EXPECT_EQ(o.seed, 1u);
    EXPECT_EQ(o.text, CorpusOptions::Text::Composed);
    EXPECT_EQ(o.languages, std::vector<std::string>{"en"});
    EXPECT_FALSE(o.outDir.empty());
    EXPECT_EQ(monitor.openCorpusGenerator(), dialog);  // one dialog per monitor

    CorpusOptions bank = o;
    bank.text = CorpusOptions::Text::Bank;
    bank.languages = {"de", "en"};
    dialog->setOptions(bank);
    EXPECT_EQ(dialog->options().languages, (std::vector<std::string>{"en", "de"}));  // English first
}

TEST(CorpusGenerator, GeneratesATinyCorpusAndFillsTheDatasetField) {
    QTemporaryDir dir;
    TrainingMonitor monitor;
    CorpusGeneratorDialog* dialog = smallCorpusDialog(monitor, dir, 1);
    const CorpusOptions o = dialog->options();
    QSignalSpy generated(dialog, &CorpusGeneratorDialog::corpusGenerated);
    QSignalSpy announced(&monitor, &TrainingMonitor::corpusGenerated);  // the main window lists it in the library
    QSignalSpy progress(dialog->job(), &CorpusJob::progressChanged);
    dialog->startGeneration();
    EXPECT_TRUE(dialog->job()->isRunning());
    ASSERT_TRUE(processUntil([&] { return !dialog->job()->isRunning(); }, 180000))
        << dialog->statusText().toStdString();
    ASSERT_EQ(generated.count(), 1) << dialog->lastError().toStdString();
    const QString folder = QString::fromStdString(o.outDir);
    EXPECT_EQ(generated.at(0).at(0).toString(), folder);
    EXPECT_TRUE(QFileInfo::exists(folder + QStringLiteral("/parley-corpus.json")));
    EXPECT_TRUE(QFileInfo::exists(folder + QStringLiteral("/wav/Speaker01_sentence02.wav")));
    EXPECT_EQ(monitor.datasetFolder(), folder);
    ASSERT_EQ(announced.count(), 1);
    EXPECT_EQ(announced.at(0).at(0).toString(), folder);
    EXPECT_TRUE(monitor.statusText().contains(folder));
    EXPECT_GE(progress.count(), 1);
    EXPECT_FALSE(dialog->isVisible());  // done: it closes
    EXPECT_TRUE(dialog->lastError().isEmpty());
}

TEST(CorpusGenerator, CancelStopsWithoutFillingTheField) {
    QTemporaryDir dir;
    TrainingMonitor monitor;
    monitor.setDatasetFolder(QStringLiteral("/data/before"));
    CorpusGeneratorDialog* dialog = smallCorpusDialog(monitor, dir, 2);
    QSignalSpy generated(dialog, &CorpusGeneratorDialog::corpusGenerated);
    QSignalSpy cancelled(dialog->job(), &CorpusJob::cancelled);
    dialog->startGeneration();
    ASSERT_TRUE(dialog->job()->isRunning());
    dialog->reject();  // Escape / the Cancel button while running: cancels, stays open
    EXPECT_TRUE(dialog->isVisible());
    ASSERT_TRUE(processUntil([&] { return !dialog->job()->isRunning(); }, 120000));
    EXPECT_EQ(cancelled.count(), 1);
    EXPECT_EQ(generated.count(), 0);
    EXPECT_EQ(monitor.datasetFolder(), QStringLiteral("/data/before"));
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("corpus/parley-corpus.json"))));
    EXPECT_TRUE(dialog->statusText().contains(QStringLiteral("Cancelled"))) << dialog->statusText().toStdString();
    EXPECT_TRUE(dialog->isVisible());
    dialog->reject();  // idle now: closes
    EXPECT_FALSE(dialog->isVisible());
}

TEST(CorpusGenerator, UnwritableFolderIsNamedInAMessageBox) {
    QTemporaryDir dir;
    QFile blocker(dir.filePath(QStringLiteral("a-file")));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const QString folder = dir.filePath(QStringLiteral("a-file/corpus"));  // under a regular file: cannot exist
    TrainingMonitor monitor;
    CorpusGeneratorDialog* dialog = monitor.openCorpusGenerator();
    CorpusOptions o = dialog->options();
    o.outDir = folder.toStdString();
    o.speakers = 1;
    o.sentences = 1;
    dialog->setOptions(o);
    dialog->startGeneration();
    EXPECT_FALSE(dialog->job()->isRunning());
    EXPECT_TRUE(dialog->lastError().contains(folder)) << dialog->lastError().toStdString();
    QMessageBox* box = visibleMessageBox();
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(box->text().contains(folder)) << box->text().toStdString();
    box->close();
    EXPECT_TRUE(monitor.datasetFolder().isEmpty());
}
