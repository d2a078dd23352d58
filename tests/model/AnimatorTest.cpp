// The public, torch-free model API: training, checkpoints, styles, windowing, errors.
#include <gtest/gtest.h>

#include <fstream>
#include <numeric>

#include "TinyCorpus.h"
#include "TrainedModel.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/model/Animator.h"
#include "parley/model/Evaluation.h"
#include "parley/model/Trainer.h"

using namespace parley;
using parley::test::trainedModel;

namespace {

AudioClip tones(double seconds, unsigned seed) {
    const Mesh m = test::gridMesh();
    auto c = test::makeClip(m, 8, seconds, seed, 0.02, 1.0);
    AudioClip a;
    a.mono16k = c.audio;
    a.original = c.audio;
    a.originalRate = 16000;
    a.channels = 1;
    return a;
}

double maxAbsDiff(const VertexSequence& a, const VertexSequence& b) {
    EXPECT_EQ(a.data.size(), b.data.size());
    double d = 0;
    for (std::size_t i = 0; i < std::min(a.data.size(), b.data.size()); ++i)
        d = std::max(d, double(std::abs(a.data[i] - b.data[i])));
    return d;
}

double motionRange(const VertexSequence& s) {
    double lo = 1e9, hi = -1e9;
    for (float v : s.data) lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
    return hi - lo;
}

VertexSequence loadClip(const std::string& corpus, const std::string& subject, int k) {
    const Dataset d = Dataset::open(corpus);
    for (const auto& c : d.clips())
        if (c.subject == subject && c.sentence == "sentence0" + std::to_string(k)) return d.loadVertices(c);
    throw Error("no clip");
}

}  // namespace

TEST(Training, TinyPresetLossFalls) {
    const auto& m = trainedModel();
    ASSERT_GE(m.losses.size(), 50u);
    const double first = std::accumulate(m.losses.begin(), m.losses.begin() + 5, 0.0) / 5;
    const double last = std::accumulate(m.losses.end() - 5, m.losses.end(), 0.0) / 5;
    EXPECT_LT(last, 0.7 * first) << "first " << first << " last " << last;
    // The log has one loss line per step and validation lines.
    std::ifstream log(m.run + "/log.jsonl");
    std::string line;
    int losses = 0, vals = 0;
    while (std::getline(log, line)) {
        losses += line.find("\"type\":\"loss\"") != std::string::npos;
        vals += line.find("\"type\":\"val\"") != std::string::npos;
    }
    EXPECT_EQ(losses, 60);
    EXPECT_GE(vals, 3);
}

TEST(Animator, CheckpointCarriesEverythingToAnimate) {
    const auto& m = trainedModel();
    model::Animator a(m.checkpoint);
    EXPECT_EQ(a.info().vertexCount, 64u);
    EXPECT_EQ(a.info().channels, 16u);
    EXPECT_EQ(a.info().steps, 60);
    EXPECT_EQ(a.defaultTemplate().vertexCount(), 64u);
    EXPECT_EQ(a.neutralStyle().sigma.size(), 16u);
    const auto seq = a.animate(tones(2.0, 7), a.neutralStyle(), a.defaultTemplate());
    EXPECT_EQ(seq.frames, 60u);
    EXPECT_EQ(seq.vertices, 64u);
    EXPECT_GT(motionRange(seq), 0.0);
}

TEST(Animator, ExportRoundTripGivesIdenticalOutputs) {
    const auto& m = trainedModel();
    const std::string copy = test::tempDir("export") + "/copy.parleymodel";
    const std::string half = test::tempDir("export") + "/half.parleymodel";
    model::exportCheckpoint(m.checkpoint, copy, false);
    model::exportCheckpoint(m.checkpoint, half, true);
    model::Animator a(m.checkpoint), b(copy), h(half);
    const auto audio = tones(3.0, 3);
    const auto ra = a.animate(audio, a.neutralStyle(), a.defaultTemplate());
    EXPECT_EQ(maxAbsDiff(ra, b.animate(audio, b.neutralStyle(), b.defaultTemplate())), 0.0);
    // fp16 storage: close, not identical.
    EXPECT_LT(maxAbsDiff(ra, h.animate(audio, h.neutralStyle(), h.defaultTemplate())), 0.02 * motionRange(ra) + 1e-4);
    EXPECT_LT(std::filesystem::file_size(half), std::filesystem::file_size(m.checkpoint));
}

TEST(Animator, CheckpointsKeepTheTemplateFacesThroughExport) {
    // Integer tensors (faces) are read after float ones (positions); a checkpoint reader that
    // reused one tensor handle read them back as zeros.
    const auto& m = trainedModel();
    const Mesh grid = test::gridMesh();
    const std::string copy = test::tempDir("faces") + "/copy.parleymodel";
    model::exportCheckpoint(m.checkpoint, copy, true);
    model::Animator a(m.checkpoint), b(copy);
    for (const model::Animator* x : {&a, &b}) {
        EXPECT_EQ(x->defaultTemplate().faceStart, grid.faceStart);
        EXPECT_EQ(x->defaultTemplate().faceVertices, grid.faceVertices);
    }
    // --template replaces the stored face; another vertex count is refused, naming the file.
    Mesh shifted = test::gridMesh(8, 0.05f);
    const std::string meshPath = test::tempDir("faces") + "/shifted.obj";
    writeMesh(meshPath, shifted);
    const std::string replaced = test::tempDir("faces") + "/replaced.parleymodel";
    model::exportCheckpoint(m.checkpoint, replaced, false, meshPath);
    model::Animator c(replaced);
    ASSERT_EQ(c.defaultTemplate().positions.size(), shifted.positions.size());
    EXPECT_NEAR(c.defaultTemplate().positions[2], shifted.positions[2], 1e-6);
    const std::string small = test::tempDir("faces") + "/small.obj";
    writeMesh(small, test::gridMesh(4));
    try {
        model::exportCheckpoint(m.checkpoint, test::tempDir("faces") + "/bad.parleymodel", false, small);
        FAIL() << "a template with another vertex count was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("small.obj"), std::string::npos) << e.what();
    }
}

TEST(Animator, MixingWithWeightsOneZeroEqualsTheFirstStyle) {
    const auto& m = trainedModel();
    model::Animator a(m.checkpoint);
    const auto s1 = a.styleOf(loadClip(m.corpus, "S1", 1));
    const auto s2 = a.styleOf(loadClip(m.corpus, "S3", 2));
    const auto mixed = model::Animator::mix({{s1, 1.f}, {s2, 0.f}});
    const auto features = a.encodeAudio(tones(2.0, 9));
    const auto r1 = a.decode(features, s1, a.defaultTemplate());
    EXPECT_EQ(maxAbsDiff(r1, a.decode(features, mixed, a.defaultTemplate())), 0.0);
    // Equal weights are the mean; a different style gives a different animation.
    const auto half = model::Animator::mix({{s1, 2.f}, {s2, 2.f}});
    for (std::size_t c = 0; c < s1.sigma.size(); ++c) EXPECT_NEAR(half.mu[c], 0.5f * (s1.mu[c] + s2.mu[c]), 1e-6);
    EXPECT_GT(maxAbsDiff(r1, a.decode(features, s2, a.defaultTemplate())), 0.0);
}

TEST(Animator, WindowedMatchesWholeOnAMediumClip) {
    const auto& m = trainedModel();
    model::Animator a(m.checkpoint);
    const auto audio = tones(20.0, 11);  // 600 frames
    const auto whole = a.animate(audio, a.neutralStyle(), a.defaultTemplate());
    a.setWindowFrames(64);
    const auto windowed = a.animate(audio, a.neutralStyle(), a.defaultTemplate());
    ASSERT_EQ(windowed.frames, 600u);
    EXPECT_LT(maxAbsDiff(whole, windowed), 1e-4 * motionRange(whole) + 1e-6);
}

TEST(Animator, GainsScaleTheMotionFeatures) {
    const auto& m = trainedModel();
    model::Animator a(m.checkpoint);
    const auto f = a.encodeAudio(tones(2.0, 5));
    const auto base = a.decode(f, a.neutralStyle(), a.defaultTemplate());
    const auto same = a.decode(f, a.neutralStyle(), a.defaultTemplate(), model::ElementGains(16, 1.f));
    EXPECT_EQ(maxAbsDiff(base, same), 0.0);
    const auto still = a.decode(f, a.neutralStyle(), a.defaultTemplate(), model::ElementGains(16, 0.f));
    // Zero gains: the template itself.
    for (std::size_t t = 0; t < still.frames; ++t)
        for (std::size_t k = 0; k < 3 * still.vertices; ++k)
            ASSERT_NEAR(still.frame(t)[k], a.defaultTemplate().positions[k], 1e-5);
    EXPECT_THROW(a.decode(f, a.neutralStyle(), a.defaultTemplate(), model::ElementGains(3, 1.f)), Error);
    EXPECT_EQ(a.elementMagnitudes().size(), 16u * 64u);
}

TEST(AnimatorErrors, VertexCountMismatchNamesBothCounts) {
    const auto& m = trainedModel();
    model::Animator a(m.checkpoint);
    const Mesh other = test::gridMesh(9);
    try {
        a.checkTopology(other);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("64"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("81"), std::string::npos) << e.what();
    }
    EXPECT_THROW(a.animate(tones(1.0, 1), a.neutralStyle(), other), Error);
}

TEST(AnimatorErrors, TooShortStyleClip) {
    const auto& m = trainedModel();
    model::Animator a(m.checkpoint);
    VertexSequence shortClip(5, 64, 30.0);
    try {
        a.styleOf(shortClip);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(a.styleOf(VertexSequence(8, 64, 30.0)));
}

TEST(AnimatorErrors, MissingAndCorruptCheckpoints) {
    const auto dir = test::tempDir("corrupt");
    EXPECT_THROW(model::Animator(dir + "/nothing.parleymodel"), Error);
    {
        std::ofstream f(dir + "/garbage.parleymodel", std::ios::binary);
        f << "this is not a checkpoint at all";
    }
    try {
        model::Animator a(dir + "/garbage.parleymodel");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("garbage.parleymodel"), std::string::npos) << e.what();
    }
    // A truncated real checkpoint.
    const auto& m = trainedModel();
    std::ifstream in(m.checkpoint, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    {
        std::ofstream f(dir + "/truncated.parleymodel", std::ios::binary);
        f.write(bytes.data(), long(bytes.size() / 2));
    }
    EXPECT_THROW(model::Animator(dir + "/truncated.parleymodel"), Error);
}

TEST(Training, ResumeWithoutCheckpointAndBadOptionsFail) {
    model::TrainOptions o;
    o.dataDir = trainedModel().corpus;
    o.runDir = test::tempDir("empty-run");
    std::filesystem::remove_all(o.runDir);
    o.resume = true;
    EXPECT_THROW(model::train(o, {}, {}), Error);
    o.resume = false;
    o.styleReference = "nobody";
    EXPECT_THROW(model::train(o, {}, {}), Error);
    o.styleReference = "target";
    o.config = "no-such-preset";
    EXPECT_THROW(model::train(o, {}, {}), Error);
}

TEST(Evaluation, TableHasModelAndBothBaselines) {
    const auto& m = trainedModel();
    model::EvalOptions o;
    o.dataDir = m.corpus;
    o.models = {m.checkpoint};
    o.split = Split::Test;
    o.threads = 1;
    const auto r = model::evaluate(o);
    ASSERT_EQ(r.rows.size(), 3u);
    EXPECT_EQ(r.rows[1].name, "static template");
    EXPECT_GT(r.rows[0].metrics.frames, 0u);
    EXPECT_GT(r.rows[1].metrics.lipMean, 0.0);
    // Even a 60-step tiny model beats doing nothing on the lips.
    EXPECT_LT(r.rows[0].metrics.lipMean, r.rows[1].metrics.lipMean);
    EXPECT_NE(model::formatEvalTable(r, true).find("| static template |"), std::string::npos);
}
