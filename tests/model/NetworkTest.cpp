// The network's internals: the modulation math, the loss, shapes, the style guard, the mel
// front end, windowing weights, the config, and exact resume.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "TinyCorpus.h"
#include "TrainedModel.h"
#include "model/Checkpoint.h"
#include "model/FaceModel.h"
#include "model/Loss.h"
#include "model/MelSpectrogram.h"
#include "model/ModelConfig.h"
#include "model/Modulation.h"
#include "model/Windowing.h"
#include "parley/base/Error.h"
#include "parley/model/Trainer.h"

using namespace parley;
using namespace parley::model;

TEST(Modulation, AdaINOnAHandMadeTensor) {
    // One clip, two channels, four frames.
    auto z = torch::tensor({1.f, 2.f, 3.f, 4.f, 10.f, 10.f, 10.f, 14.f}).view({1, 2, 4});
    auto sigma = torch::tensor({2.f, 0.5f}).view({1, 2});
    auto mu = torch::tensor({1.f, -1.f}).view({1, 2});
    const double eps = 1e-5;
    auto out = adaptiveInstanceNorm(z, sigma, mu, eps);
    // Channel 0: mean 2.5, variance 1.25 (over time, biased).
    for (int t = 0; t < 4; ++t)
        EXPECT_NEAR(out[0][0][t].item<float>(), 2.0 * ((t + 1) - 2.5) / std::sqrt(1.25 + eps) + 1.0, 1e-5);
    // Channel 1: mean 11, variance 3.
    const float ch1[] = {10, 10, 10, 14};
    for (int t = 0; t < 4; ++t)
        EXPECT_NEAR(out[0][1][t].item<float>(), 0.5 * (ch1[t] - 11.0) / std::sqrt(3.0 + eps) - 1.0, 1e-5);
    // The result's statistics over time are the style's.
    EXPECT_NEAR(out[0][0].mean().item<float>(), 1.0, 1e-5);
    EXPECT_NEAR(out[0][0].std(false).item<float>(), 2.0, 1e-4);
    // The reference implementation's form: Z * sigma + mu, no per-clip normalisation.
    auto ref = referenceModulation(z, sigma, mu);
    EXPECT_FLOAT_EQ(ref[0][0][3].item<float>(), 4 * 2 + 1);
    EXPECT_FLOAT_EQ(ref[0][1][0].item<float>(), 10 * 0.5f - 1);
}

namespace {
ModelConfig tinyConfig() { return ModelConfig::fromPreset("tiny"); }
}  // namespace

TEST(Network, ShapesForAnyLengthAndStyleClipOfAnotherLength) {
    torch::manual_seed(1);
    FaceModel model(tinyConfig(), 30);
    model->eval();
    torch::NoGradGuard guard;
    for (int64_t T : {1, 13, 50}) {
        auto samples = torch::randn({int64_t(T / 30.0 * 16000) + 1}) * 0.1;
        auto input = model->audioEncoder().prepare(samples).unsqueeze(0).repeat({2, 1, 1});
        auto style = torch::randn({2, 37, 90});
        auto templ = torch::randn({2, 90});
        auto out = model->forward(input, T, style, templ);
        EXPECT_EQ(out.sizes(), (std::vector<int64_t>{2, T, 90}));
    }
    auto [sigma, mu] = model->style(torch::randn({1, 8, 90}), torch::randn({1, 90}));
    EXPECT_EQ(sigma.sizes(), (std::vector<int64_t>{1, 16}));
    EXPECT_THROW(model->style(torch::randn({1, 7, 90}), torch::randn({1, 90})), Error);
}

TEST(Network, OutputIsTemplatePlusAlphaWTransposeZ) {
    torch::manual_seed(2);
    FaceModel model(tinyConfig(), 10);
    torch::NoGradGuard guard;
    auto z = torch::randn({1, 16, 5});
    auto templ = torch::randn({1, 30});
    auto v = model->toVertices(z, templ);
    auto expected = templ.unsqueeze(1) + 0.1 * torch::matmul(z.transpose(1, 2), model->embedding());
    EXPECT_TRUE(torch::allclose(v, expected));
    EXPECT_EQ(model->embedding().sizes(), (std::vector<int64_t>{16, 30}));
}

TEST(Network, TemplateGradDecidesWhetherTheTemplateEmbeddingTrainsW) {
    for (bool templateGrad : {true, false}) {
        ModelConfig c = tinyConfig();
        c.templateGrad = templateGrad;
        torch::manual_seed(4);
        FaceModel model(c, 10);
        auto z = torch::randn({1, 16, 6}).requires_grad_();  // so the result has a graph either way
        auto templ = torch::randn({1, 30});
        auto sigma = torch::ones({1, 16}), mu = torch::zeros({1, 16});
        auto fused = model->fuse(z, timeStats(z, c.adainEps), sigma, mu, templ);
        // The forward value is the same either way: W x template added to every frame.
        auto expected = applyModulation(z, timeStats(z, c.adainEps), sigma, mu, c.modulation) +
                        torch::matmul(templ, model->embedding().t()).unsqueeze(2);
        EXPECT_TRUE(torch::allclose(fused, expected, 1e-5, 1e-6));
        auto g = torch::autograd::grad({fused.sum()}, {model->embedding()}, {}, false, false, /*allow_unused=*/true)[0];
        if (templateGrad) EXPECT_TRUE(g.defined() && g.abs().max().item<float>() > 0.f);
        else EXPECT_TRUE(!g.defined() || g.abs().max().item<float>() == 0.f);
    }
    // Configs written before the key existed trained with the gradient; new presets say so.
    nlohmann::json old = ModelConfig::fromPreset("default").toJson();
    old.erase("template_grad");
    EXPECT_TRUE(ModelConfig::fromJson(old).templateGrad);
    EXPECT_TRUE(ModelConfig::fromPreset("paper").templateGrad);
    EXPECT_FALSE(ModelConfig::fromPreset("default").templateGrad);
}

TEST(Loss, L1GradientOnlyWhenBetaPositive) {
    for (double beta : {0.0, 1e-2}) {
        ModelConfig c = tinyConfig();
        c.beta = beta;
        torch::manual_seed(3);
        FaceModel model(c, 10);
        auto target = torch::randn({1, 4, 30});
        auto pred = model->toVertices(torch::randn({1, 16, 4}), torch::zeros({1, 30}));
        // Gradient of the whole loss minus that of the reconstruction alone = the L1 part.
        auto loss = trainingLoss(*model, pred, target);
        auto gTotal = torch::autograd::grad({loss.total}, {model->embedding()}, {}, true)[0];
        auto gRec = torch::autograd::grad({loss.reconstruction}, {model->embedding()})[0];
        auto l1Part = gTotal - gRec;
        if (beta > 0) {
            EXPECT_TRUE(torch::allclose(l1Part, beta * model->embedding().sign(), 1e-4, 1e-6));
            EXPECT_GT(loss.l1.item<double>(), 0.0);
        } else {
            EXPECT_EQ(l1Part.abs().max().item<float>(), 0.f);
            EXPECT_EQ(loss.l1.item<double>(), 0.0);
        }
    }
}

// Training's loss from Z_pred (no vertices made) is the vertex-space loss, value and gradients,
// on motion of the size training sees (offsets a tenth of the positions, absolute positions).
TEST(Loss, TheMotionFormEqualsTheVertexLossAndItsGradients) {
    ModelConfig c = tinyConfig();
    c.beta = 1e-3;
    torch::manual_seed(6);
    FaceModel model(c, 200);
    auto templ = torch::randn({3, 600});
    auto target = templ.unsqueeze(1) + 0.1 * torch::randn({3, 9, 600});
    auto z = (0.3 * torch::randn({3, 16, 9})).requires_grad_();
    const Loss vertex = trainingLoss(*model, model->toVertices(z, templ), target);
    const Loss motion = trainingLossOfMotion(*model, z, templ, target);
    EXPECT_NEAR(motion.reconstruction.item<double>(), vertex.reconstruction.item<double>(),
                1e-4 * vertex.reconstruction.item<double>());
    EXPECT_NEAR(motion.total.item<double>(), vertex.total.item<double>(), 1e-4 * vertex.total.item<double>());
    const auto gv = torch::autograd::grad({vertex.total}, {model->embedding(), z});
    const auto gm = torch::autograd::grad({motion.total}, {model->embedding(), z});
    for (int k = 0; k < 2; ++k) {
        const double scale = gv[k].abs().max().item<double>();
        ASSERT_GT(scale, 0.0);
        EXPECT_LT((gm[k] - gv[k]).abs().max().item<double>(), 1e-4 * scale) << (k == 0 ? "W" : "z");
    }
}

// The style branch removes the clip's mean (or the template) after embedding it: the same
// statistics as removing it from the vertices first.
TEST(Network, StyleRemovesTheReferenceAsIfInVertexSpace) {
    for (StyleMean mean : {StyleMean::Clip, StyleMean::Template}) {
        ModelConfig c = tinyConfig();
        c.styleMean = mean;
        torch::manual_seed(7);
        FaceModel model(c, 30);
        model->eval();
        torch::NoGradGuard guard;
        auto clips = torch::randn({2, 12, 90}) + 3.0;
        auto templ = torch::randn({2, 90});
        auto [sigma, mu] = model->style(clips, templ);
        auto reference = mean == StyleMean::Clip ? clips.mean(1, true) : templ.unsqueeze(1);
        // Paper Eq. 1 as written, the reference removed from the vertices first: what is left has
        // a zero mean and a zero template, so either setting removes nothing more.
        auto [s2, m2] = model->style(clips - reference, torch::zeros({2, 90}));
        EXPECT_TRUE(torch::allclose(sigma, s2, 1e-4, 1e-5));
        EXPECT_TRUE(torch::allclose(mu, m2, 1e-4, 1e-5));
    }
}

TEST(MelSpectrogram, FiftyHertzFramesAndAPeakAtTheTone) {
    MelSpectrogram mel(40);
    auto t = torch::arange(16000, torch::kFloat32) / 16000.0;
    auto tone = torch::sin(2 * M_PI * 1000.0 * t);
    auto m = mel(tone);
    EXPECT_EQ(m.sizes(), (std::vector<int64_t>{1, 40, 51}));  // 1 + 16000 / 320
    // The loudest band contains 1 kHz: its filter has its largest weight near FFT bin 25 (40 Hz bins).
    const auto band = m[0].select(1, 25).argmax().item<int64_t>();
    EXPECT_GT(mel.filterbank()[25][band].item<float>(), 0.3f);
    EXPECT_THROW(ModelConfig::fromJson(nlohmann::json{{"encoder", "wav2vec"}}), Error);
}

TEST(MelSpectrogram, UtteranceNormalisationIgnoresLevelAndSilence) {
    MelSpectrogram mel(40);
    // Broadband sound whose spectrum changes over time, well above the log floor in every bin.
    torch::manual_seed(9);
    auto t = torch::arange(16000, torch::kFloat32) / 16000.0;
    auto sound = torch::randn({16000}) * 0.3 * (1.2 + torch::sin(2 * M_PI * 3.0 * t)) +
                 torch::sin(2 * M_PI * 440.0 * t) * (1.0 + torch::cos(2 * M_PI * 2.0 * t));
    auto withSilence = torch::cat({torch::zeros({8000}), sound * 0.1});
    const auto loud = utteranceNormalised(mel(sound * 0.8)[0]);
    const auto quiet = utteranceNormalised(mel(withSilence)[0]);
    // 18 dB quieter and half a second of silence before it: the sound's frames come out the same.
    // (The frames at the seam differ: their window holds both.)
    const auto frames = loud.size(1);
    auto a = loud.narrow(1, 2, frames - 4), b = quiet.narrow(1, 25 + 2, frames - 4);
    EXPECT_LT((a - b).abs().max().item<float>(), 0.15);  // against a 4.2 shift without it
    // Without it the level shows: log(0.1^2 / 0.8^2) = -4.2 in every bin.
    auto rawA = mel(sound * 0.8)[0].narrow(1, 2, frames - 4), rawB = mel(withSilence)[0].narrow(1, 27, frames - 4);
    EXPECT_NEAR((rawB - rawA).mean().item<float>(), std::log(0.01 / 0.64), 0.05);
    // The speech frames' mean is zero in every bin; the silence sits far below it.
    EXPECT_LT(quiet.narrow(1, 27, frames - 4).mean(1).abs().max().item<float>(), 0.3);  // seam frames count too
    EXPECT_LT(quiet.narrow(1, 0, 20).mean().item<float>(), -5.f);
    nlohmann::json j = ModelConfig::fromPreset("tiny").toJson();
    j["mel_normalisation"] = "cepstral";
    EXPECT_THROW(ModelConfig::fromJson(j), Error);
}

TEST(Windowing, WeightsSumToOneEverywhere) {
    WindowPlan plan(1000, 100, 10, 8);
    ASSERT_GT(plan.windows().size(), 1u);
    std::vector<double> sum(1000, 0.0);
    for (std::size_t w = 0; w < plan.windows().size(); ++w)
        for (int64_t i = plan.windows()[w].begin; i < plan.windows()[w].end; ++i)
            sum[std::size_t(i)] += plan.weight(w, i - plan.windows()[w].begin);
    for (double s : sum) ASSERT_NEAR(s, 1.0, 1e-6);
    EXPECT_EQ(plan.windows().back().end, 1000);
}

TEST(Config, PresetsRoundTripThroughJson) {
    for (const char* name : {"paper", "paper-hubert", "default", "tiny"}) {
        const ModelConfig c = ModelConfig::fromPreset(name);
        const ModelConfig back = ModelConfig::fromJson(c.toJson());
        EXPECT_EQ(back.toJson(), c.toJson()) << name;
    }
    const ModelConfig paper = ModelConfig::fromPreset("paper");
    EXPECT_EQ(paper.channels, 256);
    EXPECT_EQ(paper.styleChannels, 512);
    EXPECT_EQ(paper.decoderBlocks, 8);
    EXPECT_DOUBLE_EQ(paper.lr, 1e-4);
    EXPECT_DOUBLE_EQ(paper.beta, 1e-4);
    EXPECT_EQ(paper.batch, 8);
    EXPECT_EQ(paper.encoder, "mel");  // runs without downloaded weights
    // paper-hubert: the same sizes and schedule with the paper's audio encoder.
    const ModelConfig full = ModelConfig::fromPreset("paper-hubert");
    EXPECT_EQ(full.encoder, "hubert");
    EXPECT_EQ(full.preset, "paper-hubert");
    EXPECT_EQ(full.channels, paper.channels);
    EXPECT_EQ(full.epochs, paper.epochs);
    EXPECT_EQ(ModelConfig::resolve("paper-hubert").encoder, "hubert");
    EXPECT_EQ(ModelConfig::fromJson(nlohmann::json{{"preset", "paper-hubert"}, {"epochs", 3}}).encoder, "hubert");
    EXPECT_TRUE(configUsesHubert("paper-hubert"));
    EXPECT_FALSE(configUsesHubert("paper"));
    const std::string file = test::tempDir("uses-hubert") + "/c.json";
    std::ofstream(file) << R"({"preset": "paper-hubert", "epochs": 3})";  // encoder from the preset
    EXPECT_TRUE(configUsesHubert(file));
    EXPECT_THROW(configUsesHubert(file + ".missing"), Error);
    EXPECT_THROW(ModelConfig::fromJson(nlohmann::json{{"chanels", 3}}), Error);
    EXPECT_THROW(ModelConfig::fromPreset("huge"), Error);
}

TEST(Checkpoint, VertexCountAndFingerprint) {
    const auto& m = test::trainedModel();
    CheckpointMeta meta;
    FaceModel model = loadModel(m.checkpoint, &meta);
    EXPECT_EQ(meta.vertexCount, 64);
    EXPECT_EQ(meta.topology, topologyFingerprint(test::gridMesh()));
    EXPECT_NE(meta.topology, topologyFingerprint(test::gridMesh(9)));
    EXPECT_EQ(meta.config.preset, "tiny");
}

TEST(Training, ResumeIsExact) {
    // 2k steps straight vs k steps, stop, resume, k more: identical weights and buffers.
    const std::string corpus = test::trainedModel().corpus;
    auto run = [&](const std::string& dir, long steps, bool resume) {
        TrainOptions o;
        o.dataDir = corpus;
        o.runDir = dir;
        o.config = "tiny";
        o.epochs = 100;
        o.maxSteps = steps;
        o.resume = resume;
        o.threads = 1;
        o.seed = 5;
        o.styleReference = "same-speaker";  // exercises the RNG beyond the crops
        return train(o, {}, {});
    };
    const std::string a = test::tempDir("resume-a"), b = test::tempDir("resume-b");
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
    const auto straight = run(a, 14, false);  // crosses an epoch boundary (6 steps per epoch)
    run(b, 7, false);
    const auto resumed = run(b, 14, true);
    CheckpointMeta ma, mb;
    FaceModel x = loadModel(straight, &ma), y = loadModel(resumed, &mb);
    EXPECT_EQ(ma.step, 14);
    EXPECT_EQ(mb.step, 14);
    EXPECT_EQ(ma.epoch, mb.epoch);
    auto px = x->named_parameters(), py = y->named_parameters();
    for (const auto& p : px) EXPECT_TRUE(torch::equal(p.value(), py[p.key()])) << p.key();
    auto bx = x->named_buffers(), by = y->named_buffers();
    for (const auto& p : bx) EXPECT_TRUE(torch::equal(p.value(), by[p.key()])) << p.key();
}

TEST(Training, ProximalL1ZeroesTheEntriesTheMotionDoesNotNeed) {
    // The tiny corpus' grid moves only some vertices; the same short run with the L1 through
    // Adam (the paper) and as a proximal step. Strength 0.5 so that a 30-step run shows it.
    auto run = [](const std::string& name, double proximal) {
        const auto config = nlohmann::json{{"preset", "tiny"}, {"l1_proximal", proximal}, {"epochs", 5}};
        return loadModel(train(test::tinyRunWithConfig(name, config.dump(), 3), {}, {}));
    };
    const FaceModel paper = run("l1-adam", 0.0), proximal = run("l1-prox", 0.5);
    const auto zeros = [](const FaceModel& m) { return (m->embedding() == 0).sum().item<int64_t>(); };
    EXPECT_EQ(zeros(paper), 0);  // Adam's steps never land on zero
    EXPECT_GT(zeros(proximal), proximal->embedding().numel() / 10);
    EXPECT_EQ(proximal->config().l1Proximal, 0.5);
    EXPECT_THROW(ModelConfig::fromJson(nlohmann::json{{"preset", "tiny"}, {"l1_proximal", -1}}), Error);
}

TEST(Training, CosineScheduleAndRecalibratedBatchNorm) {
    const std::string dir = test::tempDir("cosine");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string config = dir + "/cosine.json";
    std::ofstream(config) << R"({"preset": "tiny", "lr_schedule": "cosine", "lr_final": 0.1, "epochs": 3})";
    TrainOptions o;
    o.dataDir = test::trainedModel().corpus;
    o.runDir = dir + "/run";
    o.config = config;
    o.threads = 1;
    const auto checkpoint = train(o, {}, {});
    std::vector<double> lrs;
    std::ifstream log(o.runDir + "/log.jsonl");
    for (std::string line; std::getline(log, line);) {
        const auto j = nlohmann::json::parse(line);
        if (j["type"] == "loss") lrs.push_back(j["lr"].get<double>());
    }
    ASSERT_EQ(lrs.size(), 18u);  // 6 steps per epoch
    EXPECT_DOUBLE_EQ(lrs.front(), 3e-3);
    for (std::size_t i = 1; i < lrs.size(); ++i) EXPECT_LT(lrs[i], lrs[i - 1]);
    EXPECT_NEAR(lrs.back(), 3e-3 * (0.1 + 0.9 * 0.5 * (1 + std::cos(M_PI * 17 / 18))), 1e-9);
    // BatchNorm statistics were re-estimated over the 6 fixed calibration batches, not left
    // as the running average of the 18 training steps.
    FaceModel model = loadModel(checkpoint);
    int norms = 0;
    for (const auto& b : model->named_buffers())
        if (b.key().find("num_batches_tracked") != std::string::npos) {
            EXPECT_EQ(b.value().item<int64_t>(), 6) << b.key();
            ++norms;
        }
    EXPECT_GT(norms, 0);
}

TEST(HubertEncoder, FrozenWarmUpThenFineTuned) {
    // The small random-weight HuBERT fixture of the hubert area (Hugging Face layout).
    ModelConfig c = tinyConfig();
    c.encoder = "hubert";
    torch::manual_seed(4);
    FaceModel model(c, 10, std::string(PARLEY_TEST_DATA_DIR) + "/hubert/base_like");
    auto& enc = model->audioEncoder();
    EXPECT_DOUBLE_EQ(enc.inputRate(), 16000.0);
    auto input = enc.prepare(torch::randn({16000}) * 0.1).unsqueeze(0);  // (1, 1, S)
    auto templ = torch::zeros({1, 30});
    auto style = torch::randn({1, 12, 30});
    auto hubertGrads = [&](bool frozen) {
        enc.setFrozen(frozen);
        model->zero_grad();
        auto out = model->forward(input, 30, style, templ);
        EXPECT_EQ(out.sizes(), (std::vector<int64_t>{1, 30, 30}));
        out.pow(2).sum().backward();
        double sum = 0;
        for (const auto& p : enc.named_parameters())
            if (p.value().grad().defined()) sum += p.value().grad().abs().sum().item<double>();
        // The projection after the encoder always learns.
        EXPECT_TRUE(model->embedding().grad().defined());
        return sum;
    };
    EXPECT_EQ(hubertGrads(true), 0.0);
    EXPECT_GT(hubertGrads(false), 0.0);
}

TEST(HubertEncoder, MissingWeightsSayWhatToDownload) {
    ModelConfig c = tinyConfig();
    c.encoder = "hubert";
    EXPECT_THROW(FaceModel(c, 10, "/nonexistent/hubert-weights"), Error);
}

TEST(HubertEncoder, PaperHubertTrainingFailsBeforeReadingDataWithoutWeights) {
    const std::string dir = test::tempDir("paper-hubert");
    TrainOptions o;
    o.dataDir = dir + "/no-such-dataset";  // never opened: the weights are checked first
    o.runDir = dir + "/run";
    o.config = "paper-hubert";
    o.hubertWeights = dir + "/no-such-weights";
    try {
        train(o, {}, {});
        FAIL() << "training started without HuBERT weights";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-weights"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("hubert-large-ll60k"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(o.runDir));
}
