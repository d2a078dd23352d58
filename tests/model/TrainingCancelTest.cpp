// train()'s one cancel contract (Trainer.h): a cancel always throws parley::Cancelled, whether it
// comes while clips load (no checkpoint) or between steps (after the checkpoint is written, which
// a resume then continues from).
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "TrainedModel.h"
#include "parley/base/Error.h"
#include "parley/model/Trainer.h"

using namespace parley;
using namespace parley::model;

namespace {

using test::tinyRun;

TEST(TrainingCancel, ACancelBetweenStepsThrowsAfterWritingTheCheckpoint) {
    const TrainOptions o = tinyRun("cancel-steps");
    std::atomic<bool> cancel{false};
    std::string reported;
    TrainEvents events;
    long stoppedAt = -1;
    events.onLoss = [&](const LossPoint& p) {
        stoppedAt = p.step;
        if (p.step == 3) cancel = true;
    };
    events.onCheckpoint = [&](const std::string& path) { reported = path; };
    EXPECT_THROW(train(o, events, Progress({}, &cancel)), Cancelled);
    ASSERT_TRUE(std::filesystem::exists(runCheckpointPath(o.runDir)));
    EXPECT_EQ(reported, runCheckpointPath(o.runDir));
    EXPECT_EQ(stoppedAt, 3);  // the step in progress ends, no further one starts

    // The resume starts at the next step and, uncancelled, returns normally.
    TrainOptions resume = o;
    resume.resume = true;
    resume.maxSteps = stoppedAt + 2;
    long firstResumed = -1;
    TrainEvents more;
    more.onLoss = [&](const LossPoint& p) {
        if (firstResumed < 0) firstResumed = p.step;
    };
    EXPECT_EQ(train(resume, more, {}), runCheckpointPath(o.runDir));
    EXPECT_EQ(firstResumed, stoppedAt + 1);
}

TEST(TrainingCancel, ACancelWhileClipsLoadThrowsWithoutACheckpoint) {
    const TrainOptions o = tinyRun("cancel-loading");
    std::atomic<bool> cancel{true};
    EXPECT_THROW(train(o, {}, Progress({}, &cancel)), Cancelled);
    EXPECT_FALSE(std::filesystem::exists(runCheckpointPath(o.runDir)));
}

}  // namespace
