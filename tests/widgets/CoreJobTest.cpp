// The GUI's one job runner: the work's result is delivered on the GUI thread before finished();
// Cancelled becomes cancelled(), any other exception failed(message); progress is throttled but
// the last report always arrives; a second start while running is refused. supersede() replaces
// a running job, abandon() forgets one, deliver() hands partial results over as the work goes.
#include <QSignalSpy>
#include <QStringList>
#include <QThread>
#include <atomic>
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
    EXPECT_FALSE(job.start([](const parley::Progress&) { return CoreJob::Delivery{}; }));  // one at a time
    ASSERT_TRUE(processUntil([&] { return !job.isRunning(); }));
    EXPECT_EQ(finished.count(), 1);
    EXPECT_EQ(result, 42);
    EXPECT_EQ(deliveredOn, QThread::currentThread());
    ASSERT_GE(progress.count(), 1);
    EXPECT_LT(progress.count(), 100);  // throttled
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

    ASSERT_TRUE(job.start(
        [](const parley::Progress&) -> CoreJob::Delivery { throw parley::Error("head.fbx", "fit diverged"); }));
    ASSERT_TRUE(job.wait(10000));
    ASSERT_EQ(failed.count(), 1);
    EXPECT_EQ(failed.at(0).at(0).toString(), QStringLiteral("head.fbx: fit diverged"));
    EXPECT_EQ(finished.count(), 0);
}

namespace {
// Work that runs until it is cancelled, then lets Cancelled out; `stopped` says it has.
CoreJob::Work untilCancelled(std::atomic<bool>& stopped, bool& finalDelivered) {
    return [&stopped, &finalDelivered](const parley::Progress& p) -> CoreJob::Delivery {
        while (!p.cancelled()) QThread::msleep(2);
        stopped = true;
        return [&finalDelivered] { finalDelivered = true; };
    };
}
}  // namespace

// Only the newest request counts (new audio while the old is encoding): the old job is cancelled
// and says nothing more, the new one starts once it has stopped, and the job reads as running
// throughout. What the old job deliver()ed on the way still arrives.
TEST(CoreJob, SupersedeCancelsTheRunningJobAndRunsTheNewOneAfterIt) {
    CoreJob job;
    QSignalSpy finished(&job, &CoreJob::finished);
    QSignalSpy cancelled(&job, &CoreJob::cancelled);
    QSignalSpy running(&job, &CoreJob::runningChanged);
    std::atomic<bool> firstStopped{false}, secondSawOld{false};
    bool firstFinal = false, partial = false;
    QStringList order;
    ASSERT_TRUE(job.start([&](const parley::Progress& p) -> CoreJob::Delivery {
        job.deliver([&] {
            partial = true;
            order << QStringLiteral("partial");
        });
        return untilCancelled(firstStopped, firstFinal)(p);
    }));
    int result = 0;
    job.supersede([&](const parley::Progress& p) -> CoreJob::Delivery {
        secondSawOld = firstStopped.load();  // never two threads at once
        p.checkCancelled();                  // the flag was reset for it
        return [&] {
            result = 7;
            order << QStringLiteral("second");
        };
    });
    EXPECT_TRUE(job.isRunning());
    ASSERT_TRUE(job.wait(10000));
    EXPECT_FALSE(job.isRunning());
    EXPECT_TRUE(secondSawOld);
    EXPECT_EQ(result, 7);
    EXPECT_TRUE(partial);
    EXPECT_FALSE(firstFinal);  // the superseded job's own result is dropped
    EXPECT_EQ(order, (QStringList{QStringLiteral("partial"), QStringLiteral("second")}));
    EXPECT_EQ(finished.count(), 1);
    EXPECT_EQ(cancelled.count(), 0);
    ASSERT_EQ(running.count(), 2);  // true once, false once
    EXPECT_TRUE(running.at(0).at(0).toBool());
    EXPECT_FALSE(running.at(1).at(0).toBool());
}

// Cancelling a job that waits for a superseded one to stop: it starts with the flag set, so it
// reports cancelled() rather than running to the end.
TEST(CoreJob, CancelReachesAJobWaitingToStart) {
    CoreJob job;
    QSignalSpy cancelled(&job, &CoreJob::cancelled);
    QSignalSpy finished(&job, &CoreJob::finished);
    std::atomic<bool> stopped{false};
    bool final = false;
    ASSERT_TRUE(job.start(untilCancelled(stopped, final)));
    job.supersede([](const parley::Progress& p) -> CoreJob::Delivery {
        p.checkCancelled();
        return {};
    });
    job.cancel();
    ASSERT_TRUE(job.wait(10000));
    EXPECT_EQ(cancelled.count(), 1);
    EXPECT_EQ(finished.count(), 0);
}

// A result nobody wants any more (the library's training set of a model no longer loaded): the
// job is not running from then on, reports nothing, and a new job can start at once.
TEST(CoreJob, AbandonForgetsTheJobAndAllowsANewOne) {
    CoreJob job;
    QSignalSpy finished(&job, &CoreJob::finished);
    QSignalSpy cancelled(&job, &CoreJob::cancelled);
    QSignalSpy progress(&job, &CoreJob::progressChanged);
    std::atomic<bool> stopped{false};
    bool final = false;
    ASSERT_TRUE(job.start([&](const parley::Progress& p) -> CoreJob::Delivery {
        auto rest = untilCancelled(stopped, final)(p);
        p.report(1.0, "old");  // after the abandon: must not arrive
        return rest;
    }));
    job.abandon();
    EXPECT_FALSE(job.isRunning());
    bool second = false;
    ASSERT_TRUE(job.start([&](const parley::Progress&) -> CoreJob::Delivery { return [&] { second = true; }; }));
    ASSERT_TRUE(job.wait(10000));
    EXPECT_TRUE(stopped);
    EXPECT_FALSE(final);
    EXPECT_TRUE(second);
    EXPECT_EQ(finished.count(), 1);  // the second job's
    EXPECT_EQ(cancelled.count(), 0);
    for (const auto& args : progress) EXPECT_NE(args.at(1).toString(), QStringLiteral("old"));
}

// Partial results arrive on the GUI thread while the work runs, in order, and before the outcome,
// also when the work then fails.
TEST(CoreJob, DeliverHandsPartialResultsOverInOrder) {
    CoreJob job;
    QStringList got;
    QThread* on = nullptr;
    QSignalSpy failed(&job, &CoreJob::failed);
    QObject::connect(&job, &CoreJob::failed, &job, [&] { got << QStringLiteral("failed"); });
    ASSERT_TRUE(job.start([&](const parley::Progress&) -> CoreJob::Delivery {
        for (int i = 0; i < 3; ++i)
            job.deliver([&, i] {
                got << QString::number(i);
                on = QThread::currentThread();
            });
        throw parley::Error("clip.wav", "unreadable");
    }));
    ASSERT_TRUE(job.wait(10000));
    EXPECT_EQ(got,
              (QStringList{QStringLiteral("0"), QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("failed")}));
    EXPECT_EQ(on, QThread::currentThread());
    EXPECT_EQ(failed.count(), 1);
}
