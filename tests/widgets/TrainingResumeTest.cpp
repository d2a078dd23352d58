// Pause and Resume in the training monitor's session (issue 16): the resumed run reads its clips
// again before its first step, and the progress must stay where the pause left it (it fell from
// 76% to 10% "loading clips"); a new run still starts from zero.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "../model/TinyCorpus.h"
#include "QtTestEnvironment.h"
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
    QObject::connect(&session, &TrainingSession::progressChanged, [&](double f, const QString&, double) { fractions.append(f); });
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
