// Training-time augmentation in the model area: the "augment" config key (absent and off by
// default), the VTLP-warped mel filterbank, augmented copies of the training clips (seeded,
// speed-perturbed motion in step with the audio, validation never augmented), and a training
// run with augmentation that is reproducible and resumes exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "TinyCorpus.h"
#include "TrainedModel.h"
#include "model/AugmentationConfig.h"
#include "model/Checkpoint.h"
#include "model/FaceModel.h"
#include "model/MelSpectrogram.h"
#include "model/ModelConfig.h"
#include "model/TrainingSet.h"
#include "parley/base/AudioEffects.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/base/VertexSequence.h"
#include "parley/model/Trainer.h"

using namespace parley;
using namespace parley::model;

namespace {

AugmentationSettings everyEffect(int copies) {
    AugmentationSettings s = AugmentationSettings::preset("real-voices");
    s.copies = copies;
    s.gainProbability = s.noiseProbability = s.reverbProbability = s.speedProbability = s.vtlpProbability = 1.0;
    s.telephoneProbability = 0.5;
    return s;
}

}  // namespace

TEST(AugmentConfig, OffByDefaultAndAbsentFromTheJson) {
    for (const char* name : {"paper", "paper-hubert", "default", "tiny"}) {
        const ModelConfig c = ModelConfig::fromPreset(name);
        EXPECT_FALSE(c.augment.enabled()) << name;
        EXPECT_FALSE(c.toJson().contains("augment")) << name;
    }
    ModelConfig c = ModelConfig::fromJson({{"preset", "tiny"}, {"augment", "real-voices"}});
    EXPECT_EQ(c.augment.copies, 4);
    ASSERT_TRUE(c.toJson().contains("augment"));
    EXPECT_EQ(ModelConfig::fromJson(c.toJson()).toJson(), c.toJson());
    // Shorthand: a number is a probability, a range turns the effect on over it.
    const auto s = augmentationFromJson({{"copies", 2},
                                         {"speed", {0.95, 1.05}},
                                         {"telephone", 0.25},
                                         {"noise", {{"p", 0.5}, {"snr_db", {10, 20}}, {"kinds", {"pink"}}}}});
    EXPECT_EQ(s.copies, 2);
    EXPECT_EQ(s.speedProbability, 1.0);
    EXPECT_EQ(s.speed[0], 0.95);
    EXPECT_EQ(s.telephoneProbability, 0.25);
    EXPECT_EQ(s.noiseSnrDb[1], 20.0);
    ASSERT_EQ(s.noiseKinds.size(), 1u);
    EXPECT_EQ(s.noiseKinds[0], NoiseKind::Pink);
    EXPECT_EQ(s.gainProbability, 0.0);
    EXPECT_THROW(augmentationFromJson({{"copies", 2}, {"echo", 1}}), Error);
    EXPECT_THROW(augmentationFromJson({{"speed", {1.1, 0.9}}}), Error);
    EXPECT_THROW(augmentationFromJson({{"noise", {{"kinds", {"purple"}}}}}), Error);
    EXPECT_THROW(augmentationFromJson("loud"), Error);
}

TEST(Vtlp, WarpOneIsThePlainFilterbankAndOtherWarpsMoveTheFormants) {
    EXPECT_TRUE(torch::equal(MelSpectrogram(40, 16000, 1.0).filterbank(), MelSpectrogram(40).filterbank()));
    EXPECT_DOUBLE_EQ(MelSpectrogram::warpFrequency(1000, 1.1, 16000), 1100);
    EXPECT_DOUBLE_EQ(MelSpectrogram::warpFrequency(1000, 0.9, 16000), 900);
    EXPECT_NEAR(MelSpectrogram::warpFrequency(8000, 1.1, 16000), 8000, 1e-9);  // Nyquist stays
    EXPECT_NEAR(MelSpectrogram::warpFrequency(8000, 0.9, 16000), 8000, 1e-9);
    // A 1 kHz tone through the filterbank warped by 1.1 lands where a 1.1 kHz tone lands unwarped.
    auto t = torch::arange(16000, torch::kFloat32) / 16000.0;
    auto peak = [&](double hz, double warp) {
        return MelSpectrogram(80, 16000, warp)(torch::sin(2 * M_PI * hz * t))[0].mean(1).argmax().item<int64_t>();
    };
    EXPECT_EQ(peak(1000, 1.1), peak(1100, 1.0));
    EXPECT_EQ(peak(2000, 0.9), peak(1800, 1.0));
    EXPECT_NE(peak(2000, 1.1), peak(2000, 1.0));
}

TEST(AugmentedTrainingSet, CopiesAreSeededAndTheirMotionFollowsTheSpeed) {
    const std::string corpus = test::trainedModel().corpus;
    const Dataset data = Dataset::open(corpus);
    const ModelConfig config = ModelConfig::fromPreset("tiny");
    FaceModel model(config, int64_t(data.vertexCount()), "");
    const Normalisation norm = TrainingSet::statistics(data, Split::Train, {});
    AugmentationSettings augment = everyEffect(2);
    augment.seed = 3;
    const TrainingSet a(data, Split::Train, model->audioEncoder(), norm, {}, 4, augment);
    const TrainingSet b(data, Split::Train, model->audioEncoder(), norm, {}, 4, augment);
    augment.seed = 4;
    const TrainingSet other(data, Split::Train, model->audioEncoder(), norm, {}, 4, augment);
    const TrainingSet clean(data, Split::Train, model->audioEncoder(), norm, {}, 4);
    ASSERT_EQ(a.clips().size(), 4u);
    bool anyDifferent = false;
    for (std::size_t i = 0; i < a.clips().size(); ++i) {
        const PreparedClip& c = a.clips()[i];
        EXPECT_TRUE(clean.clips()[i].variants.empty());
        EXPECT_TRUE(torch::equal(c.input, clean.clips()[i].input));  // the clean clip stays clean
        ASSERT_EQ(c.variants.size(), 2u);
        for (std::size_t k = 0; k < 2; ++k) {
            const ClipVariant& v = c.variants[k];
            EXPECT_TRUE(torch::equal(v.input, b.clips()[i].variants[k].input)) << v.recipe;
            EXPECT_EQ(v.speed, b.clips()[i].variants[k].speed);
            anyDifferent = anyDifferent || !torch::equal(v.input, other.clips()[i].variants[k].input);
            // Speed perturbation: the motion has round(T / f) frames and the input (50 Hz mel
            // frames) covers the same duration.
            // The copy's motion, made per crop, is speedPerturbMotion of the clean motion.
            const auto motion = v.motion(c.vertices, 0, v.frames);
            EXPECT_EQ(motion.size(0), v.frames);
            VertexSequence clip(std::size_t(c.frames), std::size_t(c.vertices.size(1) / 3), data.fps());
            const auto flat = c.vertices.contiguous();
            std::copy(flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel(), clip.data.begin());
            const VertexSequence moved = speedPerturbMotion(clip, v.speed);
            ASSERT_EQ(int64_t(moved.frames), v.frames);
            const auto expected =
                torch::from_blob(const_cast<float*>(moved.data.data()), {v.frames, c.vertices.size(1)});
            EXPECT_TRUE(torch::allclose(motion, expected, 1e-5, 1e-5)) << v.recipe;
            EXPECT_TRUE(torch::allclose(v.motion(c.vertices, 3, 5), expected.narrow(0, 3, 5), 1e-5, 1e-5));
            EXPECT_NE(v.frames, c.frames) << v.recipe;  // every copy here is sped up or slowed down
            EXPECT_NEAR(double(v.input.size(1)) / 50.0, double(v.frames) / data.fps(), 0.03) << v.recipe;
            EXPECT_NE(v.recipe, "clean");
        }
    }
    EXPECT_TRUE(anyDifferent);
}

TEST(AugmentedTraining, ReproducibleAndResumesExactly) {
    const std::string corpus = test::trainedModel().corpus;
    const std::string dir = test::tempDir("augmented");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string config = dir + "/augmented.json";
    std::ofstream(config) << R"({"preset": "tiny", "augment": {"copies": 2, "gain": 0.5, "noise": 0.5,
                                 "reverb": 0.5, "telephone": 0.3, "speed": 0.5, "vtlp": 0.5,
                                 "colour": 0.5, "mask": 0.5}})";
    auto run = [&](const std::string& name, long steps, bool resume, unsigned seed = 5) {
        TrainOptions o;
        o.dataDir = corpus;
        o.runDir = dir + "/" + name;
        o.config = config;
        o.epochs = 100;
        o.maxSteps = steps;
        o.resume = resume;
        o.threads = 1;
        o.seed = seed;
        return train(o, {}, {});
    };
    const auto first = run("a", 10, false);
    const auto again = run("b", 10, false);
    run("c", 5, false);
    const auto resumed = run("c", 10, true);
    const auto otherSeed = run("d", 10, false, 6);
    CheckpointMeta ma;
    FaceModel x = loadModel(first, &ma), y = loadModel(again), z = loadModel(resumed), w = loadModel(otherSeed);
    EXPECT_EQ(ma.config.augment.copies, 2);
    EXPECT_EQ(ma.config.augment.seed, 5u);  // kept in the checkpoint for the resume
    auto px = x->named_parameters(), py = y->named_parameters(), pz = z->named_parameters(), pw = w->named_parameters();
    bool seedMatters = false;
    for (const auto& p : px) {
        EXPECT_TRUE(torch::equal(p.value(), py[p.key()])) << p.key();
        EXPECT_TRUE(torch::equal(p.value(), pz[p.key()])) << p.key();
        seedMatters = seedMatters || !torch::equal(p.value(), pw[p.key()]);
    }
    EXPECT_TRUE(seedMatters);
    // --augment names a preset for a new run.
    TrainOptions o;
    o.dataDir = corpus;
    o.runDir = dir + "/e";
    o.config = "tiny";
    o.augment = "loud";
    EXPECT_THROW(train(o, {}, {}), Error);
}
