// The metrics against small cases worked out by hand (the arithmetic is in the comments).
#include "parley/base/Metrics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "parley/base/Error.h"

using namespace parley;

namespace {

using Point = std::array<float, 3>;

// A sequence from per-frame vertex lists.
VertexSequence seq(const std::vector<std::vector<Point>>& frames) {
    VertexSequence s(frames.size(), frames.empty() ? 0 : frames[0].size(), 30.0);
    for (std::size_t t = 0; t < frames.size(); ++t)
        for (std::size_t v = 0; v < frames[t].size(); ++v)
            for (int k = 0; k < 3; ++k) s.frame(t)[3 * v + k] = frames[t][v][std::size_t(k)];
    return s;
}

// One vertex moving along x.
VertexSequence line(const std::vector<float>& xs) {
    std::vector<std::vector<Point>> frames;
    for (float x : xs) frames.push_back({Point{x, 0, 0}});
    return seq(frames);
}

const Point O{0, 0, 0};

}  // namespace

// a = [0, 1], b = [9, 9, 0, 1] along x, cost c(i,j) = |a_i - b_j|:
//   c row 0 (a=0): 9 9 0 1        c row 1 (a=1): 8 8 1 0
// Correct recursion, D(0,0) = c(0,0), first row and column accumulate:
//   D row 0: 9 18 18 19
//   D row 1: D(1,0) = 9+8 = 17; D(1,1) = 8 + min(18, 17, 9) = 17;
//            D(1,2) = 1 + min(18, 17, 18) = 18; D(1,3) = 0 + min(19, 18, 18) = 18  -> 18
// The reference implementation's table keeps row 0 at zero: D(1,0) = 8, D(1,1) = 8 + 0 = 8,
// D(1,2) = 1 + 0 = 1, D(1,3) = 0 + min(0, 1, 0) = 0 -> 0: it would skip b's two wrong frames for free.
TEST(Metrics, FrameDtwUsesTheCorrectRecursion) {
    const auto a = line({0, 1}), b = line({9, 9, 0, 1});
    EXPECT_DOUBLE_EQ(frameDtw(a, b, {}), 18.0);
    EXPECT_DOUBLE_EQ(frameDtw(b, a, {}), 18.0);  // these steps make DTW symmetric
    EXPECT_DOUBLE_EQ(frameDtw(a, a, {}), 0.0);
}

// a = [0, 2], b = [1, 1, 1]: every cost is 1. Correct: row 0 = 1 2 3, D(1,0) = 2,
// D(1,1) = 1 + min(2, 2, 1) = 2, D(1,2) = 1 + min(3, 2, 2) = 3 -> 3 (a path of 3 pairs costs 3).
// Row 0 at zero would give D(1,2) = 1 + min(0, ., 0) = 1.
TEST(Metrics, FrameDtwCountsEveryPairOnThePath) {
    EXPECT_DOUBLE_EQ(frameDtw(line({0, 2}), line({1, 1, 1}), {}), 3.0);
    // a = [0, 1, 3], b = [1, 2, 3]: c row 0 = 1 2 3, row 1 = 0 1 2, row 2 = 2 1 0.
    // D row 0: 1 3 6; row 1: 1, 1 + min(3, 1, 1) = 2, 2 + min(6, 2, 3) = 4;
    // row 2: 3, 1 + min(2, 3, 1) = 2, 0 + min(4, 2, 2) = 2 -> 2 (e.g. (0,0) (1,0) (2,1) (2,2): 1+0+1+0).
    // Row 0 at zero: row 1 = 0 1 2, row 2 = 2, 1, 1 -> 1.
    EXPECT_DOUBLE_EQ(frameDtw(line({0, 1, 3}), line({1, 2, 3}), {}), 2.0);
}

// Two vertices; the face region decides which enter the frame cost (mean over the region).
// a: frame 0 v0=(0,0,0) v1=(0,0,0); b: frame 0 v0=(3,4,0) (d=5), v1=(0,0,1) (d=1).
// face {} (all): (5+1)/2 = 3; face {1}: 1; face {0}: 5.
TEST(Metrics, FrameDtwCostIsTheMeanOverTheFaceRegion) {
    const auto a = seq({{O, O}}), b = seq({{Point{3, 4, 0}, Point{0, 0, 1}}});
    EXPECT_DOUBLE_EQ(frameDtw(a, b, {}), 3.0);
    EXPECT_DOUBLE_EQ(frameDtw(a, b, {1}), 1.0);
    EXPECT_DOUBLE_EQ(frameDtw(a, b, {0}), 5.0);
    EXPECT_THROW(frameDtw(a, b, {2}), Error);
    EXPECT_THROW(frameDtw(a, seq({{O}}), {}), Error);
    EXPECT_THROW(frameDtw(a, VertexSequence(0, 2, 30.0), {}), Error);
}

// Three vertices: lips {0, 1}, upper face {2}, face = all; the template is the origin.
// Sequence A (the prediction has a third frame that must be ignored: truncation to gt's 2):
//   gt   f0: all 0                    f1: v2 = (0,0,2)
//   pred f0: v0=(3,4,0) v1=0 v2=(1,0,0)   f1: v0=(0,0,1) v1=(0,2,0) v2=(0,0,2)   f2: v0=(100,0,0)
//   distances f0: 5 0 1    f1: 1 2 0
//   lip max 5, 2; lip mean 2.5, 1.5; upper 1, 0; face 2, 1; LVE (max squared lip) 25, 4.
//   FDD (upper v2): gt |v-t|^2 over time = 0, 4 -> std 2; pred = 1, 4 -> std 1.5; gt - pred = 0.5.
//   F-DTW: c(0,0) = 2, c(1,1) = 1, c(0,1) = (5 + 0 + sqrt 5)/3, c(1,0) = (1 + 2 + 2)/3 = 5/3;
//     D(0,1) = 2 + 2.41.. , D(1,0) = 3.66.., D(1,1) = 1 + min(4.41, 3.66, 2) = 3.
// Sequence B (one frame): gt all 0; pred v1 = (0,6,8) (d=10), others 0.
//   lip max 10, lip mean 5, upper 0, face 10/3, LVE 100, FDD 0 (a single frame has no spread),
//   F-DTW = c(0,0) = 10/3.
// Over 3 frames: lip max (5+2+10)/3 = 17/3; lip mean (2.5+1.5+5)/3 = 3; upper (1+0+0)/3 = 1/3;
// face (2+1+10/3)/3 = 19/9; LVE (25+4+100)/3 = 43. Over 2 sequences: FDD (0.5+0)/2 = 0.25,
// F-DTW (3 + 10/3)/2 = 19/6.
TEST(Metrics, AccumulatorMatchesTheHandComputation) {
    MetricAccumulator acc({{0, 1}, {2}, {}});
    const std::vector<float> templ(9, 0.f);
    const auto gtA = seq({{O, O, O}, {O, O, Point{0, 0, 2}}});
    const auto predA = seq({{Point{3, 4, 0}, O, Point{1, 0, 0}},
                            {Point{0, 0, 1}, Point{0, 2, 0}, Point{0, 0, 2}},
                            {Point{100, 0, 0}, O, O}});
    acc.add(predA, gtA, templ);
    const MetricRow one = acc.result();
    EXPECT_EQ(one.frames, 2u);
    EXPECT_DOUBLE_EQ(one.lipMax, 3.5);
    EXPECT_DOUBLE_EQ(one.fdtw, 3.0);
    EXPECT_DOUBLE_EQ(one.fdd, 0.5);

    acc.add(seq({{O, Point{0, 6, 8}, O}}), seq({{O, O, O}}), templ);
    const MetricRow r = acc.result();
    EXPECT_EQ(r.frames, 3u);
    EXPECT_EQ(r.sequences, 2u);
    EXPECT_DOUBLE_EQ(r.lipMax, 17.0 / 3);
    EXPECT_DOUBLE_EQ(r.lipMean, 3.0);
    EXPECT_DOUBLE_EQ(r.upperMean, 1.0 / 3);
    EXPECT_DOUBLE_EQ(r.faceMean, 19.0 / 9);
    EXPECT_DOUBLE_EQ(r.lve, 43.0);
    EXPECT_DOUBLE_EQ(r.fdd, 0.25);
    EXPECT_DOUBLE_EQ(r.fdtw, 19.0 / 6);
}

// FDD measures motion relative to the template. Upper = {0}, one vertex, template (1,0,0):
//   gt positions x = 1, 3, 1, 3 -> |v - t|^2 = 0, 4, 0, 4 -> mean 2, std 2
//   pred x = 1, 2, 1, 2         -> 0, 1, 0, 1 -> mean 0.5, std 0.5      FDD = 2 - 0.5 = 1.5
// Moving the template to the origin changes it: gt 1, 9, 1, 9 -> std 4; pred 1, 4, 1, 4 -> 1.5;
// FDD = 2.5. The lip metrics are unaffected (lips = {0}: distances 0, 1, 0, 1).
TEST(Metrics, FddIsTheUpperFaceMotionSpreadOfGroundTruthMinusPrediction) {
    const auto gt = line({1, 3, 1, 3}), pred = line({1, 2, 1, 2});
    MetricAccumulator shifted({{0}, {0}, {}});
    shifted.add(pred, gt, {1, 0, 0});
    EXPECT_DOUBLE_EQ(shifted.result().fdd, 1.5);
    EXPECT_DOUBLE_EQ(shifted.result().lipMean, 0.5);
    EXPECT_DOUBLE_EQ(shifted.result().lve, 0.5);
    MetricAccumulator origin({{0}, {0}, {}});
    origin.add(pred, gt, {0, 0, 0});
    EXPECT_DOUBLE_EQ(origin.result().fdd, 2.5);
    // A prediction that moves more than the truth gives a negative FDD (the convention keeps the sign).
    MetricAccumulator swapped({{0}, {0}, {}});
    swapped.add(gt, pred, {1, 0, 0});
    EXPECT_DOUBLE_EQ(swapped.result().fdd, -1.5);
}

TEST(Metrics, FaceRegionRestrictsTheFaceMean) {
    // distances 5 (v0), 0 (v1), 1 (v2); face {1, 2} -> 0.5, all -> 2.
    const auto gt = seq({{O, O, O}}), pred = seq({{Point{3, 4, 0}, O, Point{1, 0, 0}}});
    MetricAccumulator part({{0}, {2}, {1, 2}});
    part.add(pred, gt, std::vector<float>(9, 0.f));
    EXPECT_DOUBLE_EQ(part.result().faceMean, 0.5);
    EXPECT_DOUBLE_EQ(part.result().fdtw, 0.5);
}

TEST(Metrics, RejectsInconsistentInput) {
    const auto gt = seq({{O, O, O}}), pred = seq({{O, O, O}});
    const std::vector<float> templ(9, 0.f);
    EXPECT_THROW(MetricAccumulator({{0}, {3}, {}}).add(pred, gt, templ), Error);      // index out of range
    EXPECT_THROW(MetricAccumulator({{}, {1}, {}}).add(pred, gt, templ), Error);       // no lips
    EXPECT_THROW(MetricAccumulator({{0}, {1}, {}}).add(pred, gt, {0, 0, 0}), Error);  // template size
    EXPECT_THROW(MetricAccumulator({{0}, {1}, {}}).add(pred, seq({{O, O}}), templ), Error);
    EXPECT_THROW(MetricAccumulator({{0}, {1}, {}}).add(VertexSequence(0, 3, 30.0), gt, templ), Error);
    const MetricRow empty = MetricAccumulator({{0}, {1}, {}}).result();
    EXPECT_EQ(empty.frames, 0u);
    EXPECT_EQ(empty.lipMax, 0.0);
}
