// bf16 training (issue 17): the same run in bf16 reaches the fp32 run's losses within a stated
// tolerance on the tiny preset, its weights stay fp32 masters, and a bf16 run on a GPU device is
// refused by name rather than silently run in fp32.
#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

#include "TrainedModel.h"
#include "parley/base/Error.h"
#include "parley/model/Animator.h"
#include "parley/model/Trainer.h"

using namespace parley;
using namespace parley::model;

namespace {

struct RunResult {
    std::vector<double> losses;
    double validation = 0;
    std::string checkpoint;
};

RunResult run(hubert::Precision precision, const std::string& name) {
    TrainOptions o = test::tinyRun(name, 100, 3);
    o.maxSteps = 80;
    o.precision = precision;
    RunResult r;
    TrainEvents events;
    events.onLoss = [&](const LossPoint& p) { r.losses.push_back(p.reconstruction); };
    events.onValidation = [&](const ValidationPoint& p) { r.validation = p.loss; };
    r.checkpoint = train(o, events, {});
    return r;
}

double meanOfLast(const std::vector<double>& v, std::size_t n) {
    return std::accumulate(v.end() - std::ptrdiff_t(n), v.end(), 0.0) / double(n);
}

TEST(TrainingPrecision, Bf16ReachesTheFp32LossesWithinTenPercent) {
    const RunResult fp32 = run(hubert::Precision::Float32, "precision-fp32");
    const RunResult bf16 = run(hubert::Precision::BFloat16, "precision-bf16");
    ASSERT_EQ(fp32.losses.size(), 80u);
    ASSERT_EQ(bf16.losses.size(), 80u);
    // Both learn: the last ten steps well under the first ten.
    EXPECT_LT(meanOfLast(fp32.losses, 10),
              0.7 * std::accumulate(fp32.losses.begin(), fp32.losses.begin() + 10, 0.0) / 10);
    // bf16 really ran (its rounding changes every step after the first few) ...
    EXPECT_NE(bf16.losses, fp32.losses);
    // ... and with the same data order and seed it moves the losses, not where they end.
    EXPECT_NEAR(meanOfLast(bf16.losses, 10), meanOfLast(fp32.losses, 10), 0.10 * meanOfLast(fp32.losses, 10));
    EXPECT_NEAR(bf16.validation, fp32.validation, 0.10 * fp32.validation);
    // The checkpoint holds fp32 weights that animate in fp32 like any other.
    Animator animator(bf16.checkpoint);
    EXPECT_EQ(animator.info().steps, 80);
}

TEST(TrainingPrecision, Bf16OnAnotherDeviceThanTheCpuIsRefused) {
    TrainOptions o;
    o.dataDir = test::trainedModel().corpus;
    o.runDir = test::tempDir("precision-cuda") + "/run";
    o.config = "tiny";
    o.maxSteps = 1;
    o.precision = hubert::Precision::BFloat16;
    o.device = "cuda";
    // Without CUDA the device itself is refused; with it, bf16 on it is. Either names the problem.
    try {
        train(o, {}, {});
        FAIL() << "bf16 training ran on cuda";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_TRUE(what.find("cuda") != std::string::npos || what.find("CUDA") != std::string::npos) << what;
    }
}

}  // namespace
