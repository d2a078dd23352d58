// The lip contact term: its value on known errors, its motion form against the vertex form, the
// contact frames of phone spans and of sped-up copies, and a training run that uses the corpus'
// phone timings (and one that has none and says so).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TinyCorpus.h"
#include "model/FaceModel.h"
#include "model/LipContact.h"
#include "model/Loss.h"
#include "model/TrainingSet.h"
#include "parley/base/Error.h"
#include "parley/model/Trainer.h"

using namespace parley;
using namespace parley::model;

namespace {

ModelConfig tinyConfig() {
    ModelConfig c = ModelConfig::fromPreset("tiny");
    c.beta = 0;
    return c;
}

std::vector<float> ones(const torch::Tensor& mask) {
    const auto m = mask.contiguous();
    return {m.data_ptr<float>(), m.data_ptr<float>() + m.numel()};
}

}  // namespace

TEST(LipContact, CountsThePairsErrorAtContactFramesOnly) {
    // 4 vertices, one pair (upper 1, lower 0); B 1, T 2.
    const LipContact contact(2.0, {{1, 0}}, 4);
    auto prediction = torch::zeros({1, 2, 12}), target = torch::zeros({1, 2, 12});
    prediction[0][0][3] = 1.f;  // frame 0: the upper lip 1 above the target in x
    prediction[0][1][4] = 3.f;  // frame 1: 3 off in y, but not a contact frame
    const auto error = contact.offsets(prediction) - contact.offsets(target);
    const auto mask = torch::tensor({{1.f, 0.f}});
    // weight 2 * (4 vertices / 1 pair) * 1^2 / (1 x 2 frames)
    EXPECT_NEAR(contact.term(error, mask).item<double>(), 4.0, 1e-6);
    EXPECT_EQ(contact.term(error, torch::zeros({1, 2})).item<double>(), 0.0);
    // Both lips moved together: no change in their offset, nothing to pay.
    prediction[0][0][0] = 1.f;
    EXPECT_EQ(contact.term(contact.offsets(prediction) - contact.offsets(target), mask).item<double>(), 0.0);
}

TEST(LipContact, RefusesPairsThatNameNoLips) {
    try {
        LipContact(1.0, {{2, 9}}, 5);
        FAIL() << "out of range accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("[2, 9] is out of range for 5 vertices"), std::string::npos) << e.what();
    }
    EXPECT_THROW(LipContact(1.0, {{3, 3}}, 5), Error);
    EXPECT_THROW(LipContact(1.0, {}, 5), Error);
    ModelConfig c = tinyConfig();
    c.lipContactPairs = {{4, 4}};
    EXPECT_THROW(c.validate(), Error);
    c.lipContactPairs = {{4, 5}};
    c.lipContact = -1;
    EXPECT_THROW(c.validate(), Error);
}

TEST(LipContact, ConfigRoundTripsAndOldCheckpointsHaveItOff) {
    ModelConfig c = tinyConfig();
    c.lipContact = 0.5;
    c.lipContactPairs = {{10, 3}, {11, 4}};
    const ModelConfig back = ModelConfig::fromJson(c.toJson());
    EXPECT_EQ(back.lipContact, 0.5);
    EXPECT_EQ(back.lipContactPairs, c.lipContactPairs);
    // A checkpoint's config from before the key (it has lr_note) trained without the term.
    auto old = c.toJson();
    old.erase("lip_contact");
    old["preset"] = "default";
    EXPECT_EQ(ModelConfig::fromJson(old).lipContact, 0.0);
}

// Training's form (no vertices made) equals the vertex form, value and gradients.
TEST(LipContact, TheMotionFormEqualsTheVertexForm) {
    ModelConfig c = tinyConfig();
    torch::manual_seed(11);
    FaceModel model(c, 200);
    const LipContact contact(3.0, {{10, 20}, {11, 21}, {150, 7}}, 200);
    auto templ = torch::randn({2, 600});
    auto target = templ.unsqueeze(1) + 0.1 * torch::randn({2, 9, 600});
    auto z = (0.3 * torch::randn({2, 16, 9})).requires_grad_();
    auto mask = (torch::rand({2, 9}) > 0.5).to(torch::kFloat32);
    mask[0][0] = 1.f;
    const Loss vertex = trainingLoss(*model, model->toVertices(z, templ), target, &contact, mask);
    const Loss motion = trainingLossOfMotion(*model, z, templ, target, &contact, mask);
    ASSERT_GT(vertex.contact.item<double>(), 0.0);
    EXPECT_NEAR(motion.contact.item<double>(), vertex.contact.item<double>(), 1e-4 * vertex.contact.item<double>());
    EXPECT_NEAR(motion.total.item<double>(), vertex.total.item<double>(), 1e-4 * vertex.total.item<double>());
    EXPECT_NEAR(vertex.total.item<double>(), (vertex.reconstruction + vertex.contact).item<double>(), 1e-6);
    const auto gv = torch::autograd::grad({vertex.contact}, {model->embedding(), z});
    const auto gm = torch::autograd::grad({motion.contact}, {model->embedding(), z});
    for (int k = 0; k < 2; ++k) {
        const double scale = gv[k].abs().max().item<double>();
        ASSERT_GT(scale, 0.0);
        EXPECT_LT((gm[k] - gv[k]).abs().max().item<double>(), 1e-4 * scale) << (k == 0 ? "W" : "z");
    }
    // Without a mask the loss is the reconstruction alone.
    const Loss plain = trainingLossOfMotion(*model, z, templ, target);
    EXPECT_EQ(plain.contact.item<double>(), 0.0);
    EXPECT_NEAR(plain.total.item<double>(), motion.reconstruction.item<double>(), 1e-6);
}

TEST(LipContact, ProceduralHeadPairsAreItsLipRows) {
    const auto pairs = proceduralHeadLipPairs();
    ASSERT_GE(pairs.size(), 5u);
    for (const auto& p : pairs) EXPECT_NE(p[0], p[1]);
}

TEST(ContactFrames, FramesInsideTheSpansAndShortSpansAtTheirMiddle) {
    // 30 fps: [0.1, 0.2) holds frames 3, 4, 5 (frame 6 is at 0.2); [0.41, 0.42) no frame time, so
    // the nearest to its middle (12.4 -> 12).
    const auto mask = contactFrames({{0.1, 0.2}, {0.41, 0.42}, {0.95, 2.0}}, 30, 30.0);
    std::vector<float> expected(30, 0.f);
    for (int t : {3, 4, 5, 12, 29}) expected[std::size_t(t)] = 1.f;  // [0.95, 2.0): frame 29 on, clipped
    EXPECT_EQ(ones(mask), expected);
    EXPECT_EQ(contactFrames({}, 4, 30.0).sum().item<float>(), 0.f);
}

TEST(ContactFrames, ASpedUpCopyKeepsItsContactFrames) {
    auto clean = torch::zeros({40});
    clean.narrow(0, 10, 5).fill_(1.f);  // frames 10-14
    ClipVariant v;
    v.speed = 1.25;  // copy frame t shows clean time 1.25 t
    const auto copy = v.contact(clean, 0, 32);
    // round(1.25 t) in 10..14: t = 8 (10), 9 (11.25), 10 (12.5 -> 13), 11 (13.75 -> 14)
    std::vector<float> expected(32, 0.f);
    for (int t = 8; t <= 11; ++t) expected[std::size_t(t)] = 1.f;
    EXPECT_EQ(ones(copy), expected);
    v.speed = 1.0;
    EXPECT_TRUE(torch::equal(v.contact(clean, 5, 10), clean.narrow(0, 5, 10)));
}

namespace {

// The tiny corpus with a parley-corpus.json of phone timings: an "m" over 0.05-0.95 s of every
// clip, so every crop holds contact frames.
void writePhoneTimings(const std::string& corpus) {
    nlohmann::json clips = nlohmann::json::array();
    for (int s = 1; s <= 2; ++s)
        for (int k = 1; k <= 4; ++k) {
            char sentence[32];
            std::snprintf(sentence, sizeof sentence, "sentence%02d", k);
            clips.push_back({{"subject", "S" + std::to_string(s)},
                             {"sentence", sentence},
                             {"phonemes",
                              {{{"phoneme", "_"}, {"startSample", 0}, {"endSample", 800}},
                               {{"phoneme", "m"}, {"startSample", 800}, {"endSample", 15200}}}}});
        }
    std::ofstream(std::filesystem::path(corpus) / "parley-corpus.json")
        << nlohmann::json{{"sampleRate", 16000}, {"clips", clips}}.dump();
}

std::vector<nlohmann::json> logRecords(const std::string& runDir, const std::string& type) {
    std::ifstream in(std::filesystem::path(runDir) / "log.jsonl");
    std::vector<nlohmann::json> out;
    for (std::string line; std::getline(in, line);) {
        const auto j = nlohmann::json::parse(line);
        if (j.value("type", "") == type) out.push_back(j);
    }
    return out;
}

}  // namespace

TEST(LipContactTraining, UsesTheCorpusTimingsAndSaysWhenThereAreNone) {
    const std::string dir = test::tempDir("lip-contact");
    const std::string corpus = test::writeTinyCorpus(dir + "/corpus", 2, 4, 1.2);
    writePhoneTimings(corpus);
    // The grid's mouth: row 1 (upper) over row 0 (lower), which opens with the loudness.
    nlohmann::json pairs = nlohmann::json::array();
    for (int x = 0; x < 8; ++x) pairs.push_back({8 + x, x});
    const std::string config = dir + "/contact.json";
    std::ofstream(config) << nlohmann::json{{"preset", "tiny"}, {"lip_contact", 1.0}, {"lip_contact_pairs", pairs}};
    auto run = [&](const std::string& name, std::vector<std::string>* warnings) {
        TrainOptions o;
        o.dataDir = corpus;
        o.runDir = dir + "/" + name;
        o.config = config;
        o.epochs = 100;
        o.maxSteps = 6;
        o.threads = 1;
        TrainEvents ev;
        ev.onWarning = [warnings](const std::string& w) { warnings->push_back(w); };
        train(o, ev, {});
        return o.runDir;
    };
    std::vector<std::string> warnings;
    const auto with = run("with", &warnings);
    const auto losses = logRecords(with, "loss");
    ASSERT_EQ(losses.size(), 6u);
    for (const auto& l : losses) {
        ASSERT_TRUE(l.contains("contact")) << l.dump();
        EXPECT_GT(l["contact"].get<double>(), 0.0);
        EXPECT_NEAR(l["total"].get<double>(),
                    l["rec"].get<double>() + l["l1"].get<double>() + l["contact"].get<double>(),
                    1e-6 * l["total"].get<double>());
    }
    for (const auto& w : warnings) EXPECT_EQ(w.find("lip contact"), std::string::npos) << w;

    std::filesystem::remove(std::filesystem::path(corpus) / "parley-corpus.json");
    warnings.clear();
    const auto without = run("without", &warnings);
    for (const auto& l : logRecords(without, "loss")) EXPECT_FALSE(l.contains("contact")) << l.dump();
    const auto notes = logRecords(without, "note");
    bool noted = false;
    for (const auto& n : notes) noted = noted || n["message"].get<std::string>().find("lip contact term off") == 0;
    EXPECT_TRUE(noted);
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings.back().find("parley-corpus.json"), std::string::npos) << warnings.back();
}

TEST(LipContactTraining, PairsOutOfRangeAreRefusedAgainstTheConfigBeforeAnyClipIsRead) {
    const std::string dir = test::tempDir("lip-contact-range");
    const std::string corpus = test::writeTinyCorpus(dir + "/corpus", 2, 4, 1.2);
    writePhoneTimings(corpus);
    const std::string config = dir + "/contact.json";
    std::ofstream(config) << nlohmann::json{
        {"preset", "tiny"}, {"lip_contact", 1.0}, {"lip_contact_pairs", {{1, 999999}}}};
    TrainOptions o;
    o.dataDir = corpus;
    o.runDir = dir + "/run";
    o.config = config;
    o.maxSteps = 2;
    o.threads = 1;
    std::vector<std::string> stages;
    const Progress progress([&](double, const std::string& m) { stages.push_back(m); }, nullptr);
    try {
        train(o, {}, progress);
        FAIL() << "out-of-range pairs accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.find(config), 0u) << message;
        EXPECT_NE(message.find("[1, 999999] is out of range"), std::string::npos) << message;
        EXPECT_NE(message.find(corpus), std::string::npos) << message;
    }
    EXPECT_TRUE(stages.empty()) << "reported '" << stages.front() << "' before refusing";
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(o.runDir) / "config.json"));
}
