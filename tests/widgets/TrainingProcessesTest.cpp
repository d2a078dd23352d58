// The training monitor's local multi-process runs (issue 12): "Processes" 2 starts two ranks of
// the real parley-cli on the tiny corpus; both ranks' throughput shows in the table, the losses in
// the chart, pause stops the ranks with a checkpoint and resume continues it to the end. A rank
// that dies ends the run with the launcher's words for it in the status line.
#include <signal.h>

#include <QChartView>
#include <QLineSeries>
#include <QSignalSpy>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "../model/TinyCorpus.h"
#include "QtTestEnvironment.h"
#include "training/RankThroughputTable.h"
#include "training/TrainingMonitor.h"
#include "training/TrainingSession.h"

using namespace parley::widgets;
using parley::widgets::testing::processUntil;
using State = TrainingSession::State;

namespace {

int totalLossPoints(TrainingMonitor& monitor) {
    for (auto* view : monitor.findChildren<QChartView*>())
        for (QAbstractSeries* s : view->chart()->series())
            if (s->name() == QStringLiteral("total")) return int(static_cast<QLineSeries*>(s)->count());
    return -1;
}

std::string freshDir(const std::string& name) {
    const std::string dir = parley::test::tempDir(name);
    std::filesystem::remove_all(dir);
    return dir;
}

bool hasThroughput(const RankThroughputTable* t, int rank) {
    bool ok = false;
    return t->text(rank, RankThroughputTable::StepsPerSecond).toDouble(&ok) > 0 && ok;
}

}  // namespace

TEST(TrainingMonitorProcesses, TwoRanksShowTheirThroughputLossesAndPauseResumeToTheEnd) {
    TrainingMonitor monitor;
    monitor.setDatasetFolder(
        QString::fromStdString(parley::test::writeTinyCorpus(parley::test::tempDir("procs-corpus"))));
    // A folder of its own: the default one is shared with whatever else runs these tests now.
    monitor.setRunFolder(QString::fromStdString(freshDir("procs-run")));
    monitor.setPreset(QStringLiteral("tiny"));
    monitor.setEpochs(20);
    monitor.setProcesses(2);
    TrainingSession* session = monitor.session();
    session->setCliProgram(QStringLiteral(PARLEY_CLI_PATH));
    QSignalSpy failures(session, &TrainingSession::failed);
    QSignalSpy checkpoints(session, &TrainingSession::checkpointWritten);
    long lastStep = 0, firstAfterResume = -1;
    bool resumed = false;
    QObject::connect(session, &TrainingSession::lossPoints, [&](const QVector<parley::model::LossPoint>& p) {
        if (resumed && firstAfterResume < 0) firstAfterResume = p.front().step;
        lastStep = p.back().step;
    });
    monitor.show();
    monitor.startTraining();
    ASSERT_EQ(session->processes(), 2);
    const RankThroughputTable* table = monitor.rankTable();
    ASSERT_TRUE(processUntil(
        [&] { return (hasThroughput(table, 0) && hasThroughput(table, 1)) || !session->isActive(); }, 90000))
        << monitor.statusText().toStdString();
    ASSERT_TRUE(session->isActive()) << monitor.statusText().toStdString();
    EXPECT_EQ(table->rowCount(), 2);
    for (int rank : {0, 1}) {
        EXPECT_GT(table->text(rank, RankThroughputTable::Process).toLongLong(), 0) << rank;
        EXPECT_GT(table->text(rank, RankThroughputTable::SamplesPerSecond).toDouble(), 0) << rank;
    }
    EXPECT_GT(totalLossPoints(monitor), 0);

    session->pause();
    ASSERT_TRUE(processUntil([&] { return session->state() == State::Paused || !session->isActive(); }, 60000));
    ASSERT_EQ(session->state(), State::Paused) << monitor.statusText().toStdString();
    ASSERT_GE(checkpoints.count(), 1) << "pausing the ranks wrote no checkpoint";
    const long pausedAt = lastStep;
    resumed = true;
    session->resume();
    ASSERT_TRUE(processUntil([&] { return !session->isActive(); }, 120000));
    EXPECT_EQ(session->state(), State::Finished) << monitor.statusText().toStdString();
    EXPECT_EQ(failures.count(), 0) << (failures.isEmpty() ? std::string()
                                                          : failures.first().at(0).toString().toStdString());
    EXPECT_EQ(firstAfterResume, pausedAt + 1) << "the resumed ranks did not continue from the pause";
    EXPECT_GT(lastStep, pausedAt);
    EXPECT_TRUE(std::filesystem::exists(session->latestCheckpoint().toStdString()))
        << session->latestCheckpoint().toStdString();
    EXPECT_TRUE(monitor.statusText().startsWith(QStringLiteral("Finished."))) << monitor.statusText().toStdString();
    EXPECT_EQ(totalLossPoints(monitor), int(lastStep));
    // Rank 0 logged every rank's pace too.
    std::ifstream log(session->options().runDir + "/log.jsonl");
    std::string line;
    bool ranksRecord = false;
    while (std::getline(log, line)) ranksRecord = ranksRecord || line.find("\"type\":\"ranks\"") != std::string::npos;
    EXPECT_TRUE(ranksRecord);
}

TEST(TrainingMonitorProcesses, ARankThatDiesIsNamedInTheStatus) {
    TrainingMonitor monitor;
    monitor.setDatasetFolder(
        QString::fromStdString(parley::test::writeTinyCorpus(parley::test::tempDir("procs-fail-corpus"))));
    monitor.setRunFolder(QString::fromStdString(freshDir("procs-fail-run")));
    monitor.setPreset(QStringLiteral("tiny"));
    monitor.setEpochs(2000);
    monitor.setProcesses(2);
    TrainingSession* session = monitor.session();
    session->setCliProgram(QStringLiteral(PARLEY_CLI_PATH));
    QSignalSpy failures(session, &TrainingSession::failed);
    QSignalSpy steps(session, &TrainingSession::lossPoints);
    qint64 rank1 = 0;
    QObject::connect(session, &TrainingSession::rankStarted, [&](int rank, qint64 pid) {
        if (rank == 1) rank1 = pid;
    });
    monitor.startTraining();
    ASSERT_TRUE(processUntil([&] { return (rank1 > 0 && steps.count() > 0) || !session->isActive(); }, 90000))
        << monitor.statusText().toStdString();
    ASSERT_GT(rank1, 0);
    ASSERT_EQ(::kill(pid_t(rank1), SIGKILL), 0);
    ASSERT_TRUE(processUntil([&] { return !session->isActive(); }, 60000));
    EXPECT_EQ(session->state(), State::Failed);
    ASSERT_EQ(failures.count(), 1);
    const QString expected = QStringLiteral("rank 1 (pid %1) was killed by signal 9").arg(rank1);
    EXPECT_TRUE(failures.first().at(0).toString().contains(expected))
        << failures.first().at(0).toString().toStdString();
    EXPECT_TRUE(monitor.statusText().startsWith(QStringLiteral("Failed: "))) << monitor.statusText().toStdString();
    EXPECT_TRUE(monitor.statusText().contains(expected)) << monitor.statusText().toStdString();
}

// Without a parley-cli the monitor says where it looked instead of failing obscurely.
TEST(TrainingMonitorProcesses, AMissingCliIsNamed) {
    TrainingSession session;
    session.setProcesses(2);
    session.setCliProgram(QStringLiteral("/nonexistent/parley-cli"));
    QSignalSpy failures(&session, &TrainingSession::failed);
    parley::model::TrainOptions o;
    o.dataDir = parley::test::tempDir("procs-nocli-corpus");
    o.runDir = parley::test::tempDir("procs-nocli-run");
    session.start(o);
    ASSERT_TRUE(processUntil([&] { return !session.isActive() && failures.count() > 0; }, 30000));
    EXPECT_EQ(session.state(), State::Failed);
    EXPECT_TRUE(failures.first().at(0).toString().contains(QStringLiteral("/nonexistent/parley-cli")))
        << failures.first().at(0).toString().toStdString();

    // None given: the one beside the application, which a test binary does not have.
    TrainingSession beside;
    beside.setProcesses(2);
    QSignalSpy notFound(&beside, &TrainingSession::failed);
    beside.start(o);
    ASSERT_EQ(notFound.count(), 1);
    EXPECT_TRUE(
        notFound.first().at(0).toString().contains(QStringLiteral("parley-cli was not found beside the application")))
        << notFound.first().at(0).toString().toStdString();
    EXPECT_EQ(beside.state(), State::Failed);
}
