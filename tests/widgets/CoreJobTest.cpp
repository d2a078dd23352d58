// The GUI's one job runner: the work's result is delivered on the GUI thread before finished();
// Cancelled becomes cancelled(), any other exception failed(message); progress is throttled but
// the last report always arrives; a second start while running is refused.
#include <QSignalSpy>
#include <QThread>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "common/CoreJob.h"
#include "parley/base/Error.h"

using namespace parley::widgets;
using parley::widgets::testing::processUntil;

TEST(CoreJob, DeliversTheResultOnTheGuiThreadThenFinishes) {
    CoreJob job;
    QSignalSpy finished(&job, &CoreJob::finished);
    QSignalSpy progress(&job, &CoreJob::progressChanged);
    int result = 0;
    QThread* deliveredOn = nullptr;
    ASSERT_TRUE(job.start([&](const parley::Progress& p) -> CoreJob::Delivery {
        for (int i = 0; i <= 1000; ++i) p.report(i / 1000.0, "step");
        const int value = 42;
        return [&, value] {
            result = value;
            deliveredOn = QThread::currentThread();
        };
    }));
    EXPECT_TRUE(job.isRunning());
    EXPECT_FALSE(job.start([](const parley::Progress&) { return CoreJob::Delivery{}; }));   // one at a time
    ASSERT_TRUE(processUntil([&] { return !job.isRunning(); }));
    EXPECT_EQ(finished.count(), 1);
    EXPECT_EQ(result, 42);
    EXPECT_EQ(deliveredOn, QThread::currentThread());
    ASSERT_GE(progress.count(), 1);
    EXPECT_LT(progress.count(), 100);   // throttled
    EXPECT_DOUBLE_EQ(progress.last().at(0).toDouble(), 1.0);
}

TEST(CoreJob, CancelAndFailureAreTheirOwnOutcomes) {
    CoreJob job;
    QSignalSpy cancelled(&job, &CoreJob::cancelled);
    QSignalSpy failed(&job, &CoreJob::failed);
    QSignalSpy finished(&job, &CoreJob::finished);
    bool delivered = false;
    ASSERT_TRUE(job.start([&](const parley::Progress& p) -> CoreJob::Delivery {
        while (true) {
            p.checkCancelled();
            QThread::msleep(2);
        }
        return [&] { delivered = true; };
    }));
    job.cancel();
    ASSERT_TRUE(processUntil([&] { return !job.isRunning(); }));
    EXPECT_EQ(cancelled.count(), 1);
    EXPECT_EQ(finished.count(), 0);
    EXPECT_FALSE(delivered);

    ASSERT_TRUE(job.start([](const parley::Progress&) -> CoreJob::Delivery { throw parley::Error("head.fbx", "fit diverged"); }));
    ASSERT_TRUE(job.wait(10000));
    ASSERT_EQ(failed.count(), 1);
    EXPECT_EQ(failed.at(0).at(0).toString(), QStringLiteral("head.fbx: fit diverged"));
    EXPECT_EQ(finished.count(), 0);
}
