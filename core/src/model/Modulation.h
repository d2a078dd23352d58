#pragma once
// Fusing audio features with a style (the composite nature).
//  AdaIN (paper Eq. 2): sigma_pred * (Z - mu_t(Z)) / sqrt(var_t(Z) + eps) + mu_pred, statistics of
//  Z over time per channel and per clip.
//  Reference implementation: Z * sigma_pred + mu_pred on the (already batch-normalised) Z.
#include <torch/torch.h>

#include "model/ModelConfig.h"

namespace parley::model {

// z: (B, C, T); sigma, mu: (B, C).
torch::Tensor adaptiveInstanceNorm(const torch::Tensor& z, const torch::Tensor& sigma, const torch::Tensor& mu,
                                   double eps);
torch::Tensor referenceModulation(const torch::Tensor& z, const torch::Tensor& sigma, const torch::Tensor& mu);

// Per-clip statistics of Z over time, (B, C) each; split out so long clips can be decoded in
// windows with the whole clip's statistics.
struct TimeStats {
    torch::Tensor mean, invStd;
};
TimeStats timeStats(const torch::Tensor& z, double eps);
torch::Tensor applyModulation(const torch::Tensor& z, const TimeStats& stats, const torch::Tensor& sigma,
                              const torch::Tensor& mu, Modulation form);

}  // namespace parley::model
