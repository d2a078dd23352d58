// Fine-tuning after the warm-up needs gradients through the whole encoder, down to the first conv.
#include <gtest/gtest.h>

#include "HubertFixtures.h"
#include "hubert/HubertModel.h"

using namespace parley::hubert;
using parley::test::fixtureInput;
using parley::test::hubertData;

namespace {

double gradNorm(const torch::Tensor& p) { return p.grad().defined() ? p.grad().norm().item<double>() : 0.0; }

TEST(HubertTraining, LastLayerLossReachesTheFirstConvAndThePositionalConv) {
    for (const char* name : {"base_like", "large_like"}) {
        auto model = loadHubert(hubertData(name)).module;
        model->train();
        const auto params = model->named_parameters();
        const auto out = model->forward(fixtureInput().unsqueeze(0)).back();
        out.pow(2).mean().backward();
        EXPECT_GT(gradNorm(params["feature_extractor.conv_layers.0.conv.weight"]), 0.0) << name;
        EXPECT_GT(gradNorm(params["encoder.pos_conv_embed.conv.weight_g"]), 0.0) << name;
        EXPECT_GT(gradNorm(params["encoder.pos_conv_embed.conv.weight_v"]), 0.0) << name;
        EXPECT_GT(gradNorm(params["encoder.layers.0.attention.q_proj.weight"]), 0.0) << name;
    }
}

TEST(HubertTraining, Float32GradientsMatchAFloat64Run) {
    // float64 takes libtorch's reference kernels; fp32 the optimised ones. They must agree, or
    // fine-tuning follows wrong gradients (the fused fp32 gelu backward of libtorch 1.13 does not).
    for (const char* name : {"base_like", "large_like"}) {
        auto f32 = loadHubert(hubertData(name)).module;
        auto f64 = loadHubert(hubertData(name)).module;
        f64->to(torch::kFloat64);
        const auto wave = fixtureInput().unsqueeze(0);
        f32->forward(wave).back().pow(2).mean().backward();
        f64->forward(wave.to(torch::kFloat64)).back().pow(2).mean().backward();
        const auto p32 = f32->named_parameters();
        const auto p64 = f64->named_parameters();
        for (const auto& item : p32) {
            if (item.key().find("k_proj.bias") != std::string::npos) continue;  // its gradient is exactly 0
            const auto reference = p64[item.key()].grad();
            if (!item.value().grad().defined()) {  // e.g. a pre-norm model's unused final layer norm
                EXPECT_FALSE(reference.defined()) << item.key();
                continue;
            }
            const double scale = reference.abs().max().item<double>();
            const double err = (item.value().grad().to(torch::kFloat64) - reference).abs().max().item<double>();
            EXPECT_LT(err, 1e-3 * scale + 1e-9) << name << " " << item.key();
        }
    }
}

TEST(HubertTraining, FrozenModelGetsNoGradientsAndOneStepChangesTheOutput) {
    auto model = loadHubert(hubertData("base_like")).module;
    model->eval();  // no dropout: outputs comparable across the step
    const auto wave = fixtureInput().unsqueeze(0);
    model->setTrainable(false);
    auto frozen = model->forward(wave).back();
    EXPECT_FALSE(frozen.requires_grad());

    model->setTrainable(true);
    torch::optim::SGD sgd(model->parameters(), torch::optim::SGDOptions(1e-3));
    const auto before = model->forward(wave).back();
    const auto loss = before.pow(2).mean();
    loss.backward();
    sgd.step();
    torch::NoGradGuard noGrad;
    const auto after = model->forward(wave).back();
    EXPECT_LT(after.pow(2).mean().item<double>(), loss.item<double>());
}

TEST(HubertTraining, DropoutIsActiveOnlyInTrainMode) {
    auto model = loadHubert(hubertData("base_like")).module;
    const auto wave = fixtureInput().unsqueeze(0);
    torch::NoGradGuard noGrad;
    model->eval();
    EXPECT_TRUE(torch::equal(model->forward(wave).back(), model->forward(wave).back()));
    model->train();
    torch::manual_seed(1);
    const auto a = model->forward(wave).back();
    const auto b = model->forward(wave).back();
    EXPECT_FALSE(torch::equal(a, b));
}

}  // namespace
