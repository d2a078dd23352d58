// Pause, Resume and closing in the training monitor (issue 16): the resumed run reads its clips
// again before its first step, and the progress must stay where the pause left it (it fell from
// 76% to 10% "loading clips"); a new run still starts from zero.
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTimer>
#include <gtest/gtest.h>

#include "../model/TinyCorpus.h"
#include "MessageBoxes.h"
#include "QtTestEnvironment.h"
#include "training/TrainingMonitor.h"
#include "training/TrainingSession.h"

using namespace parley::widgets;
using parley::widgets::testing::processUntil;

TEST(TrainingSession, ResumeKeepsTheProgressWhereThePauseLeftIt) {
    parley::model::TrainOptions o;
    o.dataDir = parley::test::writeTinyCorpus(parley::test::tempDir("resume-corpus"));
    o.runDir = parley::test::tempDir("resume-run");
    std::filesystem::remove_all(o.runDir);
    o.config = "tiny";
    o.epochs = 60;
    o.threads = 1;
    TrainingSession session;
    QVector<double> fractions;
    QObject::connect(&session, &TrainingSession::progressChanged,
                     [&](double f, const QString&, double) { fractions.append(f); });
    session.start(o);
    ASSERT_TRUE(processUntil([&] { return !fractions.isEmpty() && fractions.last() > 0.3; }, 120000));
    session.pause();
    ASSERT_TRUE(processUntil([&] { return session.state() == TrainingSession::State::Paused; }, 60000));
    const double atPause = fractions.last();
    fractions.clear();
    session.resume();
    ASSERT_TRUE(processUntil([&] { return !fractions.isEmpty() && fractions.last() > atPause + 0.05; }, 120000));
    for (double f : fractions) EXPECT_GE(f, atPause - 1e-9) << "the progress fell back on resume";
    session.cancel();
    ASSERT_TRUE(session.wait(60000));
    processUntil([&] { return !session.isActive(); });

    // A new run after that one starts from the beginning again.
    fractions.clear();
    std::filesystem::remove_all(o.runDir);
    o.runDir = parley::test::tempDir("resume-run-2");
    session.start(o);
    ASSERT_TRUE(processUntil([&] { return !fractions.isEmpty(); }, 60000));
    EXPECT_LT(fractions.first(), 0.2);
    session.cancel();
    session.wait(60000);
}

// Closing the monitor while it trains (issue 16): the run pauses while the question is open
// (it used to train on), No continues it, Yes stops it and the window closes once the checkpoint
// is written, without blocking the window meanwhile.
TEST(TrainingMonitorClose, PausesWhileAskingNoContinuesYesStopsAndCloses) {
    using parley::widgets::testing::shownMessageBox;
    TrainingMonitor monitor;
    monitor.setDatasetFolder(
        QString::fromStdString(parley::test::writeTinyCorpus(parley::test::tempDir("close-corpus"))));
    monitor.setPreset(QStringLiteral("tiny"));
    monitor.setEpochs(200);
    monitor.show();
    monitor.startTraining();
    TrainingSession* session = monitor.session();
    QSignalSpy failures(session, &TrainingSession::failed);
    QSignalSpy steps(session, &TrainingSession::lossPoints);
    // Past the clip loading: a pause then writes a checkpoint.
    ASSERT_TRUE(processUntil([&] { return steps.count() > 0; }, 60000));
    std::vector<TrainingSession::State> whileAsking;
    auto answer = [&](QMessageBox::StandardButton button) {
        QTimer::singleShot(0, [&, button] {
            processUntil([&] { return shownMessageBox() != nullptr; }, 10000);
            // Wait for the run to reach its pause while the question is shown.
            processUntil([&] { return session->state() == TrainingSession::State::Paused; }, 60000);
            whileAsking.push_back(session->state());
            if (QMessageBox* box = shownMessageBox()) box->button(button)->click();
        });
        monitor.close();
    };
    answer(QMessageBox::No);
    ASSERT_EQ(whileAsking.size(), 1u);
    EXPECT_EQ(whileAsking[0], TrainingSession::State::Paused);
    EXPECT_TRUE(processUntil([&] { return session->state() == TrainingSession::State::Running; }, 60000));
    EXPECT_TRUE(monitor.isVisible());
    steps.clear();
    ASSERT_TRUE(processUntil([&] { return steps.count() > 0; }, 60000));
    QSignalSpy closed(&monitor, &TrainingMonitor::closedAfterStopping);
    answer(QMessageBox::Yes);
    EXPECT_TRUE(processUntil([&] { return closed.count() == 1; }, 60000));
    EXPECT_EQ(failures.count(), 0) << (failures.isEmpty() ? std::string()
                                                          : failures.first().at(0).toString().toStdString());
    EXPECT_FALSE(monitor.isVisible()) << monitor.statusText().toStdString();
    EXPECT_EQ(session->state(), TrainingSession::State::Idle);
    EXPECT_FALSE(session->latestCheckpoint().isEmpty());
}
