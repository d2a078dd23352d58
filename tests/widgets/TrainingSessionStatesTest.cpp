// TrainingSession's pause/resume state machine on the GUI's one job runner (CoreJob, issue 16):
// pause stops the run with a checkpoint, resume continues from it (the steps go on, they do not
// start again), and cancel then stops it for good, each state in turn and nothing after Idle.
#include <QSignalSpy>
#include <filesystem>
#include <gtest/gtest.h>

#include "../model/TinyCorpus.h"
#include "QtTestEnvironment.h"
#include "training/TrainingSession.h"

using namespace parley::widgets;
using parley::widgets::testing::processUntil;
using State = TrainingSession::State;

TEST(TrainingSession, PauseThenResumeThenCancel) {
    parley::model::TrainOptions o;
    o.dataDir = parley::test::writeTinyCorpus(parley::test::tempDir("states-corpus"));
    o.runDir = parley::test::tempDir("states-run");
    std::filesystem::remove_all(o.runDir);
    o.config = "tiny";
    o.epochs = 200;
    o.threads = 1;
    TrainingSession session;
    std::vector<State> states;
    long lastStep = 0;
    QObject::connect(&session, &TrainingSession::stateChanged, [&](State s) { states.push_back(s); });
    QObject::connect(&session, &TrainingSession::lossPoints,
                     [&](const QVector<parley::model::LossPoint>& p) { lastStep = p.back().step; });
    QSignalSpy failures(&session, &TrainingSession::failed);

    session.start(o);
    ASSERT_TRUE(processUntil([&] { return lastStep >= 5; }, 60000));
    session.pause();
    EXPECT_EQ(session.state(), State::Pausing);
    ASSERT_TRUE(processUntil([&] { return session.state() == State::Paused; }, 60000));
    const long pausedAt = lastStep;
    ASSERT_FALSE(session.latestCheckpoint().isEmpty());
    EXPECT_TRUE(std::filesystem::exists(session.latestCheckpoint().toStdString()));

    session.resume();
    EXPECT_EQ(session.state(), State::Running);
    EXPECT_TRUE(session.options().resume);
    long firstAfterResume = -1;
    auto first =
        QObject::connect(&session, &TrainingSession::lossPoints, [&](const QVector<parley::model::LossPoint>& p) {
            if (firstAfterResume < 0) firstAfterResume = p.front().step;
        });
    ASSERT_TRUE(processUntil([&] { return lastStep >= pausedAt + 5; }, 60000));
    QObject::disconnect(first);
    EXPECT_EQ(firstAfterResume, pausedAt + 1) << "the resumed run did not continue from the pause";

    session.cancel();
    EXPECT_EQ(session.state(), State::Cancelling);
    ASSERT_TRUE(session.wait(60000));
    EXPECT_EQ(session.state(), State::Idle);
    EXPECT_EQ(failures.count(), 0) << (failures.isEmpty() ? std::string()
                                                          : failures.first().at(0).toString().toStdString());
    const std::vector<State> expected{State::Running, State::Pausing,    State::Paused,
                                      State::Running, State::Cancelling, State::Idle};
    EXPECT_EQ(states, expected);
    // Cancelled runs also keep their checkpoint; nothing runs any more.
    EXPECT_FALSE(session.latestCheckpoint().isEmpty());
    const long stoppedAt = lastStep;
    processUntil([] { return false; }, 300);
    EXPECT_EQ(lastStep, stoppedAt);
}
