#pragma once
// Paths of the torchaudio-made fixtures (tools/make_hubert_fixtures.py) and comparison helpers.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "parley/base/Npy.h"

namespace parley::test {

inline std::string hubertData(const std::string& name) { return std::string(PARLEY_TEST_DATA_DIR) + "/hubert/" + name; }

inline torch::Tensor loadNpyTensor(const std::string& path) {
    auto a = parley::readNpy(path);
    std::vector<int64_t> shape(a.shape.begin(), a.shape.end());
    return torch::from_blob(a.data.data(), shape, torch::kFloat32).clone();
}

inline torch::Tensor fixtureInput() { return loadNpyTensor(hubertData("input.npy")); }

inline double maxAbsDiff(const torch::Tensor& a, const torch::Tensor& b) {
    EXPECT_EQ(a.sizes(), b.sizes());
    if (a.sizes() != b.sizes()) return 1e30;
    return (a.to(torch::kFloat32) - b.to(torch::kFloat32)).abs().max().item<double>();
}

}  // namespace parley::test
