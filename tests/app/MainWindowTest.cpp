// The main window's own feedback (issue 16's walkthrough): Play says Pause while playing, Side by
// Side without a reference says how to get one, and Help has the manual and the shortcuts. The
// window is built as the app builds it, on the offscreen platform, with its embedded default.
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <gtest/gtest.h>

#include "MainWindow.h"
#include "QtTestEnvironment.h"
#include "library/LibraryPanel.h"
#include "parley/synth/CorpusGenerator.h"
#include "timeline/AudioPlayer.h"
#include "training/TrainingMonitor.h"

using parley::widgets::testing::processUntil;

namespace {

const auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new parley::widgets::testing::QtTestEnvironment);

QAction* actionNamed(QWidget& window, const QString& text) {
    for (QAction* a : window.findChildren<QAction*>()) {
        QString t = a->text();
        t.remove(QLatin1Char('&'));
        if (t == text) return a;
    }
    return nullptr;
}

template <typename T>
T* topLevelTitled(const QString& title) {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* t = qobject_cast<T*>(w); t && t->isVisible() && t->windowTitle() == title) return t;
    return nullptr;
}

TEST(MainWindowFeedback, PlayReadsPauseWhilePlayingAndPlayAgainWhenStopped) {
    parley::gui::MainWindow window;
    window.newDefaultProject({});
    QAction* play = actionNamed(window, QStringLiteral("Play / Pause"));
    ASSERT_NE(play, nullptr);
    EXPECT_EQ(play->iconText(), QStringLiteral("Play"));
    window.player()->setForceSilent(true);  // no sound card here: the player's own clock runs
    ASSERT_TRUE(processUntil([&] { return window.player()->duration() > 0; }, 30000)) << "the sample line loads";
    play->trigger();
    EXPECT_TRUE(processUntil([&] { return play->iconText() == QStringLiteral("Pause"); }, 20000))
        << play->iconText().toStdString();
    play->trigger();
    EXPECT_TRUE(processUntil([&] { return play->iconText() == QStringLiteral("Play"); }, 5000));
}

TEST(MainWindowFeedback, SideBySideWithoutAReferenceSaysHowToGetOne) {
    parley::gui::MainWindow window;
    window.newDefaultProject({});
    QAction* side = actionNamed(window, QStringLiteral("Side by Side with Reference"));
    ASSERT_NE(side, nullptr);
    side->trigger();
    EXPECT_FALSE(side->isChecked());  // nothing to show beside the prediction: it does not stay on
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("needs a reference clip")))
        << window.statusBar()->currentMessage().toStdString();
}

TEST(MainWindowFeedback, HelpOpensTheManualAndListsTheShortcutsFromTheMenus) {
    parley::gui::MainWindow window;
    QAction* manual = actionNamed(window, QStringLiteral("Parley Manual"));
    QAction* shortcuts = actionNamed(window, QStringLiteral("Keyboard Shortcuts"));
    ASSERT_NE(manual, nullptr);
    ASSERT_NE(shortcuts, nullptr);

    manual->trigger();
    auto* dialog = topLevelTitled<QDialog>(QStringLiteral("Parley Manual"));
    ASSERT_NE(dialog, nullptr) << window.statusBar()->currentMessage().toStdString();
    const auto* text = dialog->findChild<QTextBrowser*>();
    ASSERT_NE(text, nullptr);
    EXPECT_TRUE(text->toPlainText().contains(QStringLiteral("Style library and mixer"))) << "docs/gui.md, rendered";
    dialog->close();

    shortcuts->trigger();
    auto* box = topLevelTitled<QMessageBox>(QStringLiteral("Keyboard Shortcuts"));
    ASSERT_NE(box, nullptr);
    // Read from the menus: the undo shortcut and the viewport's W for wireframe are listed.
    EXPECT_TRUE(box->text().contains(QKeySequence(QKeySequence::Undo).toString(QKeySequence::NativeText)));
    EXPECT_TRUE(box->text().contains(QStringLiteral("<b>W</b>"))) << box->text().toStdString();
    box->close();
}

// The training monitor's dataset field follows the library: the folder opened before the monitor
// is made, and each one opened after.
TEST(MainWindowFeedback, TheTrainingMonitorTakesTheDatasetTheLibraryOpened) {
    QTemporaryDir dir;
    auto corpus = [&dir](const char* name) {
        parley::synth::CorpusOptions o;
        o.outDir = dir.filePath(QString::fromLatin1(name)).toStdString();
        o.speakers = 3;
        o.sentences = 1;
        o.workers = 2;
        parley::synth::generateCorpus(o);
        return QString::fromStdString(o.outDir);
    };
    const QString first = corpus("first"), second = corpus("second");
    parley::gui::MainWindow window;
    QSignalSpy opened(window.library(), &parley::widgets::LibraryPanel::datasetOpened);
    window.library()->openDataset(first);
    ASSERT_TRUE(processUntil([&] { return opened.count() == 1; }));
    EXPECT_EQ(window.trainingMonitor()->datasetFolder(), first);
    window.library()->openDataset(second);
    ASSERT_TRUE(processUntil([&] { return opened.count() == 2; }));
    EXPECT_EQ(window.trainingMonitor()->datasetFolder(), second);
}

}  // namespace
