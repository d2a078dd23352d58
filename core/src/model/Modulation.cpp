#include "model/Modulation.h"

namespace parley::model {

TimeStats timeStats(const torch::Tensor& z, double eps) {
    auto mean = z.mean(2);
    auto var = (z - mean.unsqueeze(2)).pow(2).mean(2);
    return {mean, torch::rsqrt(var + eps)};
}

torch::Tensor applyModulation(const torch::Tensor& z, const TimeStats& stats, const torch::Tensor& sigma,
                              const torch::Tensor& mu, Modulation form) {
    if (form == Modulation::Reference) return referenceModulation(z, sigma, mu);
    auto normalised = (z - stats.mean.unsqueeze(2)) * stats.invStd.unsqueeze(2);
    return sigma.unsqueeze(2) * normalised + mu.unsqueeze(2);
}

torch::Tensor adaptiveInstanceNorm(const torch::Tensor& z, const torch::Tensor& sigma, const torch::Tensor& mu,
                                   double eps) {
    return applyModulation(z, timeStats(z, eps), sigma, mu, Modulation::AdaIN);
}

torch::Tensor referenceModulation(const torch::Tensor& z, const torch::Tensor& sigma, const torch::Tensor& mu) {
    return z * sigma.unsqueeze(2) + mu.unsqueeze(2);
}

}  // namespace parley::model
